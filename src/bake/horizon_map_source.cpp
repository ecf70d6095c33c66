#include "bake/horizon_map_source.hpp"

#include <fmt/format.h>

#include "bake/bake_cache.hpp"
#include "bake/horizon_map_file.hpp"
#include "core/progress_line.hpp"

namespace parallax {

HorizonMap bake_scene_horizon_map(const Scene& scene, const HorizonBakeOptions& options,
                                  std::FILE* log, double* seconds) {
    const TextureLevel& level0 = scene.texture.levels.at(0);
    ProgressLine progress(
        fmt::format("baking horizon map of {} ({} x {} texels, {} azimuths)", scene.material.name,
                    level0.width, level0.height, options.azimuths),
        log);
    HorizonMap map = bake_horizon_map(scene.texture, options.azimuths,
                                      [&](double fraction) { progress.update(fraction); });
    if (seconds != nullptr) {
        *seconds = progress.seconds();
    }
    progress.finish(fmt::format("{:.2f} MB", double(map.codes.size()) / 1e6));
    return map;
}

std::filesystem::path horizon_map_cache_file(const Scene& scene,
                                             const HorizonBakeOptions& options) {
    const TextureLevel& level0 = scene.texture.levels.at(0);
    return horizon_map_cache_path(scene.material.hash, level0.width, level0.height,
                                  options.azimuths);
}

std::shared_ptr<const HorizonMapTextures> horizon_map_for_scene(
    const Scene& scene, const std::filesystem::path& table_file, const HorizonBakeOptions& options,
    std::FILE* log) {
    const std::uint64_t hash = scene.material.hash;
    CachedBake how;
    how.read = [&](const std::filesystem::path& file) -> std::shared_ptr<BakedTextures> {
        return std::make_shared<HorizonMapTextures>(
            make_horizon_map_textures(read_horizon_map_file(file, hash).map, hash));
    };
    how.bake = [&](const std::filesystem::path& file) -> std::shared_ptr<BakedTextures> {
        const HorizonMap map = bake_scene_horizon_map(scene, options, log);
        write_horizon_map_file(file, map, hash, /*overwrite=*/true);
        return std::make_shared<HorizonMapTextures>(make_horizon_map_textures(map, hash));
    };
    return std::static_pointer_cast<const HorizonMapTextures>(
        load_or_bake(table_file, horizon_map_cache_file(scene, options), how, log));
}

}  // namespace parallax
