// Fuzzes the image loaders (src/core/image_io): load_image, which takes a PNG or an OpenEXR file
// by its signature, and load_exr_channels, the AOV reader that takes any channel names.
#include "core/image_io.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static parallax::fuzz::InputFile file("image");
    const std::filesystem::path& path = file.write(data, size);
    parallax::fuzz::ignoring_errors([&] { parallax::load_image(path); });
    parallax::fuzz::ignoring_errors([&] {
        int width = 0;
        int height = 0;
        parallax::load_exr_channels(path, width, height);
    });
    return 0;
}
