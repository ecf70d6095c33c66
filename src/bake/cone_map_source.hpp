// Where a scene's cone map or relaxed cone map comes from (`kind`: DataKind::cone or
// DataKind::relaxed_cone): a file the user names (--cone-table, --relaxed-cone-table), or the
// cache, baking on a miss (max_pyramid -> cone_map or relaxed_cone_map -> cone_map_file),
// through bake_cache.hpp's policy. Like the max pyramid it depends on the material only, not on
// the depth scale (its ratios are cells per unit of height). The baker table (bakers.cpp) calls
// these.
#pragma once

#include <cstdio>
#include <filesystem>
#include <memory>

#include "bake/cone_map.hpp"
#include "bake/cone_map_textures.hpp"
#include "core/scene.hpp"

namespace parallax {

// Throws parallax::Error when the file cannot be read or was baked from another material.
std::shared_ptr<const ConeMapTextures> cone_map_for_scene(DataKind kind, const Scene& scene,
                                                          const std::filesystem::path& table_file,
                                                          std::FILE* log);

// Bakes the scene material's map of `kind`, with a progress bar on `log`.
ConeMap bake_scene_cone_map(DataKind kind, const Scene& scene, std::FILE* log,
                            double* seconds = nullptr);

std::filesystem::path cone_map_cache_file(DataKind kind, const Scene& scene);

}  // namespace parallax
