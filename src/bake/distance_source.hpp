// Where a scene's distance volume comes from: a volume file the user names (--distance-table),
// or the cache, baking on a miss (distance_bake -> distance_file), through bake_cache.hpp's
// policy. The baker table (bakers.cpp) calls these.
#pragma once

#include <cstdio>
#include <filesystem>
#include <memory>

#include "bake/distance_bake.hpp"
#include "bake/distance_textures.hpp"
#include "core/scene.hpp"

namespace parallax {

// Throws parallax::Error when the file cannot be read, was baked from another material, or for
// another depth scale (naming --distance-table and what differs).
std::shared_ptr<const DistanceTextures> distance_for_scene(const Scene& scene,
                                                           const std::filesystem::path& table_file,
                                                           const DistanceBakeOptions& options,
                                                           std::FILE* log);

// Bakes the volume of the scene's material at its depth scale, with a progress line on `log`.
DistanceVolume bake_scene_distance(const Scene& scene, const DistanceBakeOptions& options,
                                   std::FILE* log, double* seconds = nullptr);

std::filesystem::path distance_cache_file(const Scene& scene, const DistanceBakeOptions& options);

}  // namespace parallax
