// The cone map file (docs/techniques/cone.md, "File format", gives the byte layout): the frame of
// baked_file.hpp with the material's size and hash as its fields, then per cell, row-major, its
// largest corner and its four quadrants' cone ratios as little-endian float32. Cached under
// $XDG_CACHE_HOME/parallax/cone by the material's hash and size. The relaxed cone map
// (relaxed_cone_map.hpp, kind relaxed_cone) has the same layout under its own magic, `PLXRCON\n`,
// and cache folder; `kind` picks which (DataKind::cone or DataKind::relaxed_cone).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include "bake/cone_map.hpp"
#include "core/data_kinds.hpp"

namespace parallax {

inline constexpr std::uint32_t kConeMapFormatVersion = 1;
// Per cell: its largest corner and four ratios, float32.
inline constexpr std::size_t kConeCellFileBytes = 20;

// Writes atomically; never overwrites `path` if it exists and `overwrite` is false.
void write_cone_map_file(const std::filesystem::path& path, const ConeMap& map,
                         std::uint64_t material_hash, bool overwrite = false,
                         DataKind kind = DataKind::cone);

struct ConeMapFile {
    ConeMap map;
    std::uint64_t material_hash = 0;
};

// Throws parallax::Error naming the file and what is wrong: not a cone map file, another
// version, an invalid size, truncated or too long, a checksum mismatch, a value that is not
// finite or a negative ratio, or (with expected_material_hash) baked from another material.
ConeMapFile read_cone_map_file(const std::filesystem::path& path,
                               std::optional<std::uint64_t> expected_material_hash = std::nullopt,
                               DataKind kind = DataKind::cone);

// The cache file for this material and size (e.g. ~/.cache/parallax/cone/<16 hex>.pxcone).
std::filesystem::path cone_map_cache_path(std::uint64_t material_hash, int width, int height,
                                          DataKind kind = DataKind::cone);

}  // namespace parallax
