// The max pyramid file (docs/techniques/maxmip.md, "File format", gives the byte layout): the
// frame of baked_file.hpp with the material's size and hash as its fields, then the pyramid as
// little-endian float32: level 0's four corners per cell, then levels 1 .. top_level's maxima,
// each row-major. Cached under $XDG_CACHE_HOME/parallax/maxmip by the material's hash and size.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include "bake/max_pyramid.hpp"

namespace parallax {

inline constexpr std::uint32_t kMaxPyramidFormatVersion = 1;

// Writes atomically; never overwrites `path` if it exists and `overwrite` is false.
void write_max_pyramid_file(const std::filesystem::path& path, const MaxPyramid& pyramid,
                            std::uint64_t material_hash, bool overwrite = false);

struct MaxPyramidFile {
    MaxPyramid pyramid;
    std::uint64_t material_hash = 0;
};

// Throws parallax::Error naming the file and what is wrong: not a max pyramid file, another
// version, an invalid size, truncated or too long, a checksum mismatch, a value that is not
// finite, or (with expected_material_hash) baked from another material.
MaxPyramidFile read_max_pyramid_file(
    const std::filesystem::path& path,
    std::optional<std::uint64_t> expected_material_hash = std::nullopt);

// The cache file for this material and size (e.g. ~/.cache/parallax/maxmip/<16 hex>.pxmaxmip).
std::filesystem::path max_pyramid_cache_path(std::uint64_t material_hash, int width, int height);

}  // namespace parallax
