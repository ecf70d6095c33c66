#include "bake/max_pyramid_source.hpp"

#include <fmt/format.h>

#include "bake/bake_cache.hpp"
#include "bake/max_pyramid_file.hpp"
#include "core/progress_line.hpp"

namespace parallax {

MaxPyramid bake_scene_max_pyramid(const Scene& scene, std::FILE* log, double* seconds) {
    const TextureLevel& level0 = scene.texture.levels.at(0);
    ProgressLine progress(fmt::format("baking max pyramid of {} ({} x {} cells)",
                                      scene.material.name, level0.width, level0.height),
                          log);
    MaxPyramid pyramid = bake_max_pyramid(scene.texture);
    if (seconds != nullptr) {
        *seconds = progress.seconds();
    }
    progress.finish(fmt::format("{} levels", pyramid.top_level + 1));
    return pyramid;
}

std::filesystem::path max_pyramid_cache_file(const Scene& scene) {
    const TextureLevel& level0 = scene.texture.levels.at(0);
    return max_pyramid_cache_path(scene.material.hash, level0.width, level0.height);
}

std::shared_ptr<const MaxPyramidTextures> max_pyramid_for_scene(
    const Scene& scene, const std::filesystem::path& table_file, std::FILE* log) {
    const std::uint64_t hash = scene.material.hash;
    CachedBake how;
    how.read = [&](const std::filesystem::path& file) -> std::shared_ptr<BakedTextures> {
        return std::make_shared<MaxPyramidTextures>(
            make_max_pyramid_textures(read_max_pyramid_file(file, hash).pyramid, hash));
    };
    how.bake = [&](const std::filesystem::path& file) -> std::shared_ptr<BakedTextures> {
        const MaxPyramid pyramid = bake_scene_max_pyramid(scene, log);
        write_max_pyramid_file(file, pyramid, hash, /*overwrite=*/true);
        return std::make_shared<MaxPyramidTextures>(make_max_pyramid_textures(pyramid, hash));
    };
    return std::static_pointer_cast<const MaxPyramidTextures>(
        load_or_bake(table_file, max_pyramid_cache_file(scene), how, log));
}

}  // namespace parallax
