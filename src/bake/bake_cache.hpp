// The one cache of baked data (DESIGN.md, "Baked data"): a folder per data kind under the XDG
// cache directory, a file per key, and the policy every kind's source shares: a file the user
// names, else the cached file, else a bake written atomically into the cache; a cached file that
// cannot be read (truncated, another format version) is baked again and replaced.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>

#include "core/baked_textures.hpp"
#include "core/data_kinds.hpp"

namespace parallax {

// $XDG_CACHE_HOME/parallax/<kind>/<16 hex digits of key><extension> when XDG_CACHE_HOME is an
// absolute path, else $HOME/.cache/parallax/...; parallax::Error when neither is set. The key
// covers everything that changes the file's bytes (the material's hash, the kind's settings and
// its file format version), so a changed setting never reuses a stale file.
std::filesystem::path bake_cache_file(const DataKindInfo& kind, std::uint64_t key);

// The cache file of a kind whose data depends on the material alone (maxmip, cone): keyed by the
// kind's file format version, the material's hash and its size.
std::filesystem::path material_only_cache_file(DataKind kind, std::uint32_t format_version,
                                               std::uint64_t material_hash, int width, int height);

struct CachedBake {
    // Reads a table file; throws parallax::Error naming it when it cannot be read or does not
    // belong to the scene.
    std::function<std::shared_ptr<BakedTextures>(const std::filesystem::path&)> read;
    // Bakes the table and writes it (atomically) to the path given.
    std::function<std::shared_ptr<BakedTextures>(const std::filesystem::path&)> bake;
};

// The record of a cache file's bake (BakeCost): `cached` + ".cost", one line "<seconds>
// <threads>", written when the cache file is baked.
std::filesystem::path bake_cost_file(const std::filesystem::path& cached);

// `user_file` when not empty (its errors are the caller's), else the cache file `cached`, else
// a bake into it; notes on `log` (may be null) when a cached file is baked again. The result's
// cost is the bake's, timed now or read from its record; unknown for `user_file`.
std::shared_ptr<const BakedTextures> load_or_bake(const std::filesystem::path& user_file,
                                                  const std::filesystem::path& cached,
                                                  const CachedBake& how, std::FILE* log);

}  // namespace parallax
