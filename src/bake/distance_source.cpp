#include "bake/distance_source.hpp"

#include <cmath>

#include <fmt/format.h>

#include "bake/bake_cache.hpp"
#include "bake/distance_file.hpp"
#include "core/error.hpp"
#include "core/progress_line.hpp"

namespace parallax {

DistanceVolume bake_scene_distance(const Scene& scene, const DistanceBakeOptions& options,
                                   std::FILE* log, double* seconds) {
    const TextureLevel& level0 = scene.texture.levels.at(0);
    ProgressLine progress(
        fmt::format("baking distance volume of {} ({} x {} x {} voxels)", scene.material.name,
                    level0.width, level0.height, options.slices),
        log);
    DistanceBakeOptions with_progress = options;
    with_progress.progress = [&](double fraction) { progress.update(fraction); };
    DistanceVolume volume =
        bake_distance_volume(scene.texture, scene.description.depth_scale, with_progress);
    if (seconds != nullptr) {
        *seconds = progress.seconds();
    }
    progress.finish(fmt::format("{:.2f} MB", double(volume.codes.size()) / 1e6));
    return volume;
}

std::filesystem::path distance_cache_file(const Scene& scene, const DistanceBakeOptions& options) {
    const TextureLevel& level0 = scene.texture.levels.at(0);
    return distance_cache_path(scene.material.hash, level0.width, level0.height,
                               scene.description.depth_scale, options.slices);
}

std::shared_ptr<const DistanceTextures> distance_for_scene(const Scene& scene,
                                                           const std::filesystem::path& table_file,
                                                           const DistanceBakeOptions& options,
                                                           std::FILE* log) {
    const std::uint64_t hash = scene.material.hash;
    const float depth_scale = scene.description.depth_scale;
    CachedBake how;
    how.read = [&](const std::filesystem::path& file) -> std::shared_ptr<BakedTextures> {
        const DistanceFile read = read_distance_file(file, hash);
        // The distance metric scales heights by the depth, so a volume for another depth is
        // wrong, not just scaled.
        if (std::fabs(read.volume.depth_scale - depth_scale) >
            1e-6f * std::max(1.0f, std::fabs(depth_scale))) {
            throw Error(
                fmt::format("--distance-table: '{}' was baked for depth scale {:g}; the "
                            "scene's --depth-scale is {:g} (bake it again with that)",
                            file.string(), read.volume.depth_scale, depth_scale));
        }
        return std::make_shared<DistanceTextures>(make_distance_textures(read.volume, hash));
    };
    how.bake = [&](const std::filesystem::path& file) -> std::shared_ptr<BakedTextures> {
        const DistanceVolume volume = bake_scene_distance(scene, options, log);
        write_distance_file(file, volume, hash, /*overwrite=*/true);
        return std::make_shared<DistanceTextures>(make_distance_textures(volume, hash));
    };
    return std::static_pointer_cast<const DistanceTextures>(
        load_or_bake(table_file, distance_cache_file(scene, options), how, log));
}

}  // namespace parallax
