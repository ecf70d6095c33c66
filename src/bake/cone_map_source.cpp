#include "bake/cone_map_source.hpp"

#include <fmt/format.h>

#include "bake/bake_cache.hpp"
#include "bake/cone_map_file.hpp"
#include "bake/max_pyramid.hpp"
#include "bake/relaxed_cone_map.hpp"
#include "core/progress_line.hpp"

namespace parallax {

ConeMap bake_scene_cone_map(DataKind kind, const Scene& scene, std::FILE* log, double* seconds) {
    const TextureLevel& level0 = scene.texture.levels.at(0);
    const bool relaxed = kind == DataKind::relaxed_cone;
    ProgressLine progress(
        fmt::format("baking {}cone map of {} ({} x {} cells)", relaxed ? "relaxed " : "",
                    scene.material.name, level0.width, level0.height),
        log);
    ConeBakeOptions options;
    options.progress = [&](double fraction) { progress.update(fraction); };
    const MaxPyramid pyramid = bake_max_pyramid(scene.texture);
    ConeMap map =
        relaxed ? bake_relaxed_cone_map(pyramid, options) : bake_cone_map(pyramid, options);
    if (seconds != nullptr) {
        *seconds = progress.seconds();
    }
    progress.finish(fmt::format("{:.2f} MB", double(kConeCellFileBytes * map.cells.size()) / 1e6));
    return map;
}

std::filesystem::path cone_map_cache_file(DataKind kind, const Scene& scene) {
    const TextureLevel& level0 = scene.texture.levels.at(0);
    return cone_map_cache_path(scene.material.hash, level0.width, level0.height, kind);
}

std::shared_ptr<const ConeMapTextures> cone_map_for_scene(DataKind kind, const Scene& scene,
                                                          const std::filesystem::path& table_file,
                                                          std::FILE* log) {
    const std::uint64_t hash = scene.material.hash;
    CachedBake how;
    how.read = [&](const std::filesystem::path& file) -> std::shared_ptr<BakedTextures> {
        return std::make_shared<ConeMapTextures>(
            make_cone_map_textures(read_cone_map_file(file, hash, kind).map, hash, kind));
    };
    how.bake = [&](const std::filesystem::path& file) -> std::shared_ptr<BakedTextures> {
        const ConeMap map = bake_scene_cone_map(kind, scene, log);
        write_cone_map_file(file, map, hash, /*overwrite=*/true, kind);
        return std::make_shared<ConeMapTextures>(make_cone_map_textures(map, hash, kind));
    };
    return std::static_pointer_cast<const ConeMapTextures>(
        load_or_bake(table_file, cone_map_cache_file(kind, scene), how, log));
}

}  // namespace parallax
