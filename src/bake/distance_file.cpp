// The byte layout is docs/techniques/sphere-trace.md's "File format" table.
#include "bake/distance_file.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "bake/bake_cache.hpp"
#include "bake/baked_file.hpp"
#include "core/data_kinds.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"

namespace parallax {
namespace {

using file_bytes::Writer;

// magic 8, version 4, width, height, slices 12, depth scale, max distance 8, material hash 8,
// payload checksum 8, header checksum 8.
constexpr BakedFileFormat kFormat = {"PLXDIST\n", "distance volume file", kDistanceFormatVersion,
                                     56, "parallax bake distance"};
constexpr int kMaxSide = 16384;

std::uint64_t voxel_count(int width, int height, int slices) {
    return std::uint64_t(width) * std::uint64_t(height) * std::uint64_t(slices);
}

}  // namespace

void write_distance_file(const std::filesystem::path& path, const DistanceVolume& volume,
                         std::uint64_t material_hash, bool overwrite) {
    if (volume.codes.size() != voxel_count(volume.width, volume.height, volume.slices)) {
        throw Error("cannot write distance volume file '" + path.string() +
                    "': the volume's codes do not match its shape");
    }
    Writer fields;
    fields.i32(volume.width);
    fields.i32(volume.height);
    fields.i32(volume.slices);
    fields.f32(volume.depth_scale);
    fields.f32(volume.max_distance);
    fields.u64(material_hash);
    write_baked_file(kFormat, path, fields, volume.codes, overwrite);
}

DistanceFile read_distance_file(const std::filesystem::path& path,
                                std::optional<std::uint64_t> expected_material_hash) {
    OpenedBakedFile opened = open_baked_file(kFormat, path);
    file_bytes::Reader reader = opened.fields();
    DistanceFile file;
    DistanceVolume& v = file.volume;
    v.width = reader.i32();
    v.height = reader.i32();
    v.slices = reader.i32();
    v.depth_scale = reader.f32();
    v.max_distance = reader.f32();
    file.material_hash = reader.u64();
    if (v.width < 1 || v.height < 1 || v.width > kMaxSide || v.height > kMaxSide || v.slices < 2 ||
        v.slices > 256 || !(v.depth_scale >= 0.0f) || !std::isfinite(v.depth_scale) ||
        !(v.max_distance > 0.0f) || !std::isfinite(v.max_distance)) {
        fail_baked_file(
            kFormat, path,
            fmt::format("has an invalid header: {} x {} x {} voxels, depth scale {:g}, "
                        "max distance {:g} (expected sides 1 to {}, 2 to 256 slices, "
                        "finite scales, a positive max distance)",
                        v.width, v.height, v.slices, v.depth_scale, v.max_distance, kMaxSide));
    }
    if (voxel_count(v.width, v.height, v.slices) > kMaxDistanceVoxels) {
        fail_baked_file(kFormat, path,
                        fmt::format("has {} x {} x {} voxels, more than this build reads ({} M)",
                                    v.width, v.height, v.slices, kMaxDistanceVoxels >> 20));
    }
    check_baked_material(kFormat, path, file.material_hash, expected_material_hash);
    v.codes = read_baked_payload(kFormat, path, opened, voxel_count(v.width, v.height, v.slices),
                                 fmt::format("{} x {} x {} voxels", v.width, v.height, v.slices));
    return file;
}

std::filesystem::path distance_cache_path(std::uint64_t material_hash, int width, int height,
                                          float depth_scale, int slices) {
    // Everything that changes the file's bytes, and the format version, so an upgraded build
    // bakes afresh.
    Writer key;
    key.u32(kDistanceFormatVersion);
    key.u64(material_hash);
    key.i32(width);
    key.i32(height);
    key.f32(depth_scale);
    key.i32(slices);
    return bake_cache_file(data_kind_info(DataKind::distance),
                           fnv1a64(key.bytes.data(), key.bytes.size()));
}

}  // namespace parallax
