#include "bake/bakers.hpp"

#include <fmt/format.h>

#include "bake/cone_map_file.hpp"
#include "bake/cone_map_source.hpp"
#include "bake/distance_file.hpp"
#include "bake/distance_source.hpp"
#include "bake/horizon_map_file.hpp"
#include "bake/horizon_map_source.hpp"
#include "bake/max_pyramid_file.hpp"
#include "bake/max_pyramid_source.hpp"
#include "bake/vdm_file.hpp"
#include "bake/vdm_source.hpp"
#include "core/error.hpp"

namespace parallax {
namespace {

VdmSourceOptions vdm_options(const BakeSettings& s) {
    VdmSourceOptions options;
    options.table_file = s.table_files[std::size_t(DataKind::vdm)];
    options.bake = s.vdm_bake;
    options.compress = s.vdm_compress;
    options.log = s.log;
    return options;
}

std::shared_ptr<const BakedTextures> vdm_source(const Scene& scene, const BakeSettings& s) {
    return vdm_for_scene(scene, vdm_options(s));
}

std::string vdm_bake_to_file(const Scene& scene, const BakeSettings& s,
                             const std::filesystem::path& file) {
    VdmBakeStats stats;
    const VdmCompressed table = bake_and_compress(scene, vdm_options(s), &stats);
    write_vdm_file(file, table, scene.material.hash, /*overwrite=*/true);
    return fmt::format(
        "vdm: {}, {}² texels x {} directions x {} curvatures, {} rays in {:.1f} s ({:.1f} M "
        "rays/s), rank {} + {}, {:.2f} MB",
        scene.material.name, table.layout.size,
        table.layout.polar_count * table.layout.azimuth_count, table.layout.curvature_count,
        stats.rays, stats.seconds, double(stats.rays) / stats.seconds * 1e-6, table.rank,
        table.silhouette_rank, double(table.stored_bytes()) / 1e6);
}

std::filesystem::path vdm_cache_file(const Scene& scene, const BakeSettings& s) {
    VdmLayout layout = s.vdm_bake.layout;
    layout.depth_scale = scene.description.depth_scale;
    return vdm_cache_path(scene.material.hash, layout, s.vdm_compress);
}

// The table is baked for the material at the scene's depth scale (the ray geometry depends on
// it), nothing else of the scene.
std::string material_and_depth(const Scene& scene) {
    return std::to_string(scene.material.hash) + "|" +
           std::to_string(scene.description.depth_scale);
}

std::shared_ptr<const BakedTextures> distance_source(const Scene& scene, const BakeSettings& s) {
    return distance_for_scene(scene, s.table_files[std::size_t(DataKind::distance)],
                              s.distance_bake, s.log);
}

std::string distance_bake_to_file(const Scene& scene, const BakeSettings& s,
                                  const std::filesystem::path& file) {
    double seconds = 0.0;
    const DistanceVolume volume = bake_scene_distance(scene, s.distance_bake, s.log, &seconds);
    write_distance_file(file, volume, scene.material.hash, /*overwrite=*/true);
    return fmt::format(
        "distance: {}, {} x {} x {} voxels in {:.2f} s, max distance {:.3g} uv, "
        "{:.2f} MB",
        scene.material.name, volume.width, volume.height, volume.slices, seconds,
        volume.max_distance, double(volume.codes.size()) / 1e6);
}

std::filesystem::path distance_cache(const Scene& scene, const BakeSettings& s) {
    return distance_cache_file(scene, s.distance_bake);
}

std::shared_ptr<const BakedTextures> max_pyramid_source(const Scene& scene, const BakeSettings& s) {
    return max_pyramid_for_scene(scene, s.table_files[std::size_t(DataKind::maxmip)], s.log);
}

// The pyramid is the material's alone: any depth scale reads the same one.
std::string material_only(const Scene& scene) {
    return std::to_string(scene.material.hash);
}

std::string max_pyramid_bake_to_file(const Scene& scene, const BakeSettings& s,
                                     const std::filesystem::path& file) {
    double seconds = 0.0;
    const MaxPyramid pyramid = bake_scene_max_pyramid(scene, s.log, &seconds);
    write_max_pyramid_file(file, pyramid, scene.material.hash, /*overwrite=*/true);
    return fmt::format("maxmip: {}, {} x {} cells, {} levels in {:.3f} s", scene.material.name,
                       pyramid.width, pyramid.height, pyramid.top_level + 1, seconds);
}

std::filesystem::path max_pyramid_cache(const Scene& scene, const BakeSettings& /*s*/) {
    return max_pyramid_cache_file(scene);
}

// Both cone maps (kind cone and relaxed_cone) share their file, cache and textures.
template <DataKind kKind>
std::shared_ptr<const BakedTextures> cone_map_source(const Scene& scene, const BakeSettings& s) {
    return cone_map_for_scene(kKind, scene, s.table_files[std::size_t(kKind)], s.log);
}

template <DataKind kKind>
std::string cone_map_bake_to_file(const Scene& scene, const BakeSettings& s,
                                  const std::filesystem::path& file) {
    double seconds = 0.0;
    const ConeMap map = bake_scene_cone_map(kKind, scene, s.log, &seconds);
    write_cone_map_file(file, map, scene.material.hash, /*overwrite=*/true, kKind);
    return fmt::format("{}: {}, {} x {} cells in {:.2f} s, {:.2f} MB", data_kind_info(kKind).name,
                       scene.material.name, map.width, map.height, seconds,
                       double(kConeCellFileBytes * map.cells.size()) / 1e6);
}

template <DataKind kKind>
std::filesystem::path cone_map_cache(const Scene& scene, const BakeSettings& /*s*/) {
    return cone_map_cache_file(kKind, scene);
}

std::shared_ptr<const BakedTextures> horizon_map_source(const Scene& scene, const BakeSettings& s) {
    return horizon_map_for_scene(scene, s.table_files[std::size_t(DataKind::horizon)],
                                 s.horizon_bake, s.log);
}

std::string horizon_map_bake_to_file(const Scene& scene, const BakeSettings& s,
                                     const std::filesystem::path& file) {
    double seconds = 0.0;
    const HorizonMap map = bake_scene_horizon_map(scene, s.horizon_bake, s.log, &seconds);
    write_horizon_map_file(file, map, scene.material.hash, /*overwrite=*/true);
    return fmt::format("horizon: {}, {} x {} texels x {} azimuths in {:.2f} s, {:.2f} MB",
                       scene.material.name, map.width, map.height, map.azimuths, seconds,
                       double(map.codes.size()) / 1e6);
}

std::filesystem::path horizon_map_cache(const Scene& scene, const BakeSettings& s) {
    return horizon_map_cache_file(scene, s.horizon_bake);
}

constexpr BakerInfo kBakers[] = {
    {DataKind::vdm, vdm_source, material_and_depth, vdm_bake_to_file, vdm_cache_file, false},
    {DataKind::distance, distance_source, material_and_depth, distance_bake_to_file, distance_cache,
     true},
    {DataKind::maxmip, max_pyramid_source, material_only, max_pyramid_bake_to_file,
     max_pyramid_cache, true},
    {DataKind::cone, cone_map_source<DataKind::cone>, material_only,
     cone_map_bake_to_file<DataKind::cone>, cone_map_cache<DataKind::cone>, true},
    {DataKind::relaxed_cone, cone_map_source<DataKind::relaxed_cone>, material_only,
     cone_map_bake_to_file<DataKind::relaxed_cone>, cone_map_cache<DataKind::relaxed_cone>, true},
    {DataKind::horizon, horizon_map_source, material_only, horizon_map_bake_to_file,
     horizon_map_cache, true},
};
static_assert(std::size(kBakers) == kDataKindCount, "one baker per DataKind");

}  // namespace

std::span<const BakerInfo> all_bakers() {
    return kBakers;
}

const BakerInfo& baker_info(DataKind kind) {
    const BakerInfo& info = kBakers[std::size_t(kind)];
    if (info.kind != kind) {
        throw Error("internal error: the baker table is not in DataKind order");
    }
    return info;
}

bool bakes_interactively(DataKinds kinds) {
    for (const BakerInfo& baker : kBakers) {
        if ((kinds & data_kind_bit(baker.kind)) != 0 && !baker.interactive) {
            return false;
        }
    }
    return true;
}

void BakedDataSource::attach(Scene& scene) {
    attach(scene, scene_data_kinds(scene.description));
}

void BakedDataSource::attach(Scene& scene, DataKinds kinds) {
    for (const BakerInfo& baker : kBakers) {
        const std::size_t k = std::size_t(baker.kind);
        if ((kinds & data_kind_bit(baker.kind)) == 0 || scene.baked[k]) {
            continue;
        }
        const std::string key = baker.scene_key(scene);
        if (!last_[k].second || last_[k].first != key) {
            last_[k].second.reset();  // free the old table before making the next
            last_[k] = {key, baker.for_scene(scene, settings_)};
        }
        scene.baked[k] = last_[k].second;
    }
}

}  // namespace parallax
