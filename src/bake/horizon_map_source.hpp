// Where a scene's horizon map comes from: a map file the user names (--horizon-table), or the
// cache, baking on a miss (horizon_map -> horizon_map_file), through bake_cache.hpp's policy.
// The map depends on the material and the azimuth count only, not on the depth scale. The baker
// table (bakers.cpp) calls these.
#pragma once

#include <cstdio>
#include <filesystem>
#include <memory>

#include "bake/horizon_map.hpp"
#include "bake/horizon_map_textures.hpp"
#include "core/scene.hpp"

namespace parallax {

// Throws parallax::Error when the file cannot be read or was baked from another material.
std::shared_ptr<const HorizonMapTextures> horizon_map_for_scene(
    const Scene& scene, const std::filesystem::path& table_file, const HorizonBakeOptions& options,
    std::FILE* log);

// Bakes the map of the scene's material, with a progress line on `log`.
HorizonMap bake_scene_horizon_map(const Scene& scene, const HorizonBakeOptions& options,
                                  std::FILE* log, double* seconds = nullptr);

std::filesystem::path horizon_map_cache_file(const Scene& scene, const HorizonBakeOptions& options);

}  // namespace parallax
