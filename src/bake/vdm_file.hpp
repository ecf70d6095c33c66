// The VDM table file (docs/techniques/vdm_compression.md, "File format", gives the byte layout): a
// header with a magic, the format version, the layout, the compression, the hash of the material it
// was baked from and a checksum of the payload; then the quantized factors. Bakes are cached under
// $XDG_CACHE_HOME/parallax/vdm (or ~/.cache/parallax/vdm) by a key over all of that, so a
// render without a table file bakes once and reuses.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include "bake/vdm_compress.hpp"

namespace parallax {

inline constexpr std::uint32_t kVdmFormatVersion = 1;

// Writes atomically (a temporary file renamed into place); never overwrites `path` if it
// exists and `overwrite` is false (parallax::Error naming it).
void write_vdm_file(const std::filesystem::path& path, const VdmCompressed& table,
                    std::uint64_t material_hash, bool overwrite = false);

// Reads a table file. Throws parallax::Error naming the file and what is wrong: not a VDM file,
// another format version, truncated, checksum mismatch, or (with expected_material_hash) baked
// from another material. Never returns a partly read table.
VdmCompressed read_vdm_file(const std::filesystem::path& path,
                            std::optional<std::uint64_t> expected_material_hash = std::nullopt);

// The material hash a file records (reads the header only).
std::uint64_t vdm_file_material_hash(const std::filesystem::path& path);

// The cache file for this material, layout and compression (bake_cache_file: e.g.
// ~/.cache/parallax/vdm/<16 hex digits>.vdm); the key is FNV-1a 64 over the format version, the
// material hash, every layout field and every compression option. Creates nothing (the caller
// makes the folder); throws parallax::Error when there is no cache folder.
std::filesystem::path vdm_cache_path(std::uint64_t material_hash, const VdmLayout& layout,
                                     const VdmCompressOptions& options);

}  // namespace parallax
