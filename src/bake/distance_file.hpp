// The distance volume file (docs/techniques/sphere-trace.md, "File format", gives the byte
// layout): a header with a magic, the format version, the volume's shape, its depth scale and
// decode scale, the hash of the material it was baked from, the payload's and the header's
// checksums; then one byte per voxel. Cached under $XDG_CACHE_HOME/parallax/distance (or
// ~/.cache/parallax/distance) by a key over all that decides the bytes (bake_cache.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include "bake/distance_bake.hpp"

namespace parallax {

inline constexpr std::uint32_t kDistanceFormatVersion = 1;

// Writes atomically (a temporary file renamed into place); never overwrites `path` if it
// exists and `overwrite` is false (parallax::Error naming it).
void write_distance_file(const std::filesystem::path& path, const DistanceVolume& volume,
                         std::uint64_t material_hash, bool overwrite = false);

struct DistanceFile {
    DistanceVolume volume;
    std::uint64_t material_hash = 0;
};

// Throws parallax::Error naming the file and what is wrong: not a distance volume file, another
// format version, an invalid shape, truncated or longer than its shape, a checksum mismatch, or
// (with expected_material_hash) baked from another material. Never returns a partly read volume.
DistanceFile read_distance_file(const std::filesystem::path& path,
                                std::optional<std::uint64_t> expected_material_hash = std::nullopt);

// The cache file for this material, size, depth scale and slice count (e.g.
// ~/.cache/parallax/distance/<16 hex digits>.pxdist); creates nothing.
std::filesystem::path distance_cache_path(std::uint64_t material_hash, int width, int height,
                                          float depth_scale, int slices);

}  // namespace parallax
