// The horizon map file (docs/techniques/horizon.md, "File format", gives the byte layout): the
// frame of baked_file.hpp with the material's size and hash and the azimuth count as its fields,
// then the map's codes, one byte per texel and azimuth. Cached under
// $XDG_CACHE_HOME/parallax/horizon by the material's hash and size and the azimuth count.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include "bake/horizon_map.hpp"

namespace parallax {

inline constexpr std::uint32_t kHorizonMapFormatVersion = 1;

// Writes atomically; never overwrites `path` if it exists and `overwrite` is false.
void write_horizon_map_file(const std::filesystem::path& path, const HorizonMap& map,
                            std::uint64_t material_hash, bool overwrite = false);

struct HorizonMapFile {
    HorizonMap map;
    std::uint64_t material_hash = 0;
};

// Throws parallax::Error naming the file and what is wrong: not a horizon map file, another
// version, an invalid size or azimuth count, truncated or too long, a checksum mismatch, or (with
// expected_material_hash) baked from another material.
HorizonMapFile read_horizon_map_file(
    const std::filesystem::path& path,
    std::optional<std::uint64_t> expected_material_hash = std::nullopt);

// The cache file for this material, size and azimuth count (e.g.
// ~/.cache/parallax/horizon/<16 hex>.pxhorizon).
std::filesystem::path horizon_map_cache_path(std::uint64_t material_hash, int width, int height,
                                             int azimuths);

}  // namespace parallax
