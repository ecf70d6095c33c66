#include "bake/vdm_source.hpp"

#include <cmath>

#include <fmt/format.h>

#include "bake/bake_cache.hpp"
#include "bake/vdm_file.hpp"
#include "core/error.hpp"
#include "core/progress_line.hpp"

namespace parallax {
namespace {

VdmLayout scene_layout(const Scene& scene, const VdmSourceOptions& options) {
    VdmLayout layout = options.bake.layout;
    layout.depth_scale = scene.description.depth_scale;
    return layout;
}

// The table's depth scale must be the scene's: the ray geometry, not just a factor, depends on
// it (a deeper shell hides more), so a table for another depth is wrong, not just scaled.
bool same_depth_scale(float a, float b) {
    return std::fabs(a - b) <= 1e-6f * std::max(1.0f, std::fabs(b));
}

}  // namespace

VdmCompressed bake_and_compress(const Scene& scene, const VdmSourceOptions& options,
                                VdmBakeStats* stats) {
    VdmBakeOptions bake = options.bake;
    bake.layout = scene_layout(scene, options);
    ProgressLine progress(fmt::format("baking VDM table of {} ({}² texels, {} directions x {} "
                                      "curvatures)",
                                      scene.material.name, bake.layout.size,
                                      bake.layout.polar_count * bake.layout.azimuth_count,
                                      bake.layout.curvature_count),
                          options.log);
    bake.progress = [&](double fraction) { progress.update(fraction); };
    VdmBakeStats bake_stats;
    const VdmRawTable raw = bake_vdm(scene.texture, bake, &bake_stats);
    VdmCompressed compressed = compress_vdm(raw, options.compress);
    progress.finish(fmt::format("{:.1f} M rays/s, {:.2f} MB compressed",
                                double(bake_stats.rays) / bake_stats.seconds * 1e-6,
                                double(compressed.stored_bytes()) / 1e6));
    if (stats != nullptr) {
        *stats = bake_stats;
    }
    return compressed;
}

std::shared_ptr<const VdmTextures> vdm_for_scene(const Scene& scene,
                                                 const VdmSourceOptions& options) {
    const std::uint64_t hash = scene.material.hash;
    const float depth_scale = scene.description.depth_scale;
    CachedBake how;
    how.read = [&](const std::filesystem::path& file) -> std::shared_ptr<BakedTextures> {
        const VdmCompressed table = read_vdm_file(file, hash);
        if (!same_depth_scale(table.layout.depth_scale, depth_scale)) {
            throw Error(
                fmt::format("--vdm-table: '{}' was baked for depth scale {:g}; the "
                            "scene's --depth-scale is {:g} (bake it again with that)",
                            file.string(), table.layout.depth_scale, depth_scale));
        }
        return std::make_shared<VdmTextures>(make_vdm_textures(table, hash));
    };
    how.bake = [&](const std::filesystem::path& file) -> std::shared_ptr<BakedTextures> {
        const VdmCompressed table = bake_and_compress(scene, options);
        write_vdm_file(file, table, hash, /*overwrite=*/true);
        return std::make_shared<VdmTextures>(make_vdm_textures(table, hash));
    };
    const std::filesystem::path cached =
        vdm_cache_path(hash, scene_layout(scene, options), options.compress);
    return std::static_pointer_cast<const VdmTextures>(
        load_or_bake(options.table_file, cached, how, options.log));
}

}  // namespace parallax
