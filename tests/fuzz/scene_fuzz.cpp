// Fuzzes the scene file reader (src/core/scene): load_scene_file parses the JSON and
// scene_from_json reads its keys; validate then checks what was read, as render --scene does.
// build_scene is left out: it would open whatever material files the input names.
#include "core/scene.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static parallax::fuzz::InputFile file("scene.json");
    const std::filesystem::path& path = file.write(data, size);
    parallax::fuzz::ignoring_errors(
        [&] { parallax::validate(parallax::load_scene_file(path, parallax::SceneDescription{})); });
    return 0;
}
