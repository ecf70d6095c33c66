// Where a scene's max pyramid comes from: a pyramid file the user names (--maxmip-table), or the
// cache, baking on a miss (max_pyramid -> max_pyramid_file), through bake_cache.hpp's policy.
// The pyramid depends on the material only, not on the depth scale. The baker table
// (bakers.cpp) calls these.
#pragma once

#include <cstdio>
#include <filesystem>
#include <memory>

#include "bake/max_pyramid.hpp"
#include "bake/max_pyramid_textures.hpp"
#include "core/scene.hpp"

namespace parallax {

// Throws parallax::Error when the file cannot be read or was baked from another material.
std::shared_ptr<const MaxPyramidTextures> max_pyramid_for_scene(
    const Scene& scene, const std::filesystem::path& table_file, std::FILE* log);

// Bakes the pyramid of the scene's material, with a progress line on `log`.
MaxPyramid bake_scene_max_pyramid(const Scene& scene, std::FILE* log, double* seconds = nullptr);

std::filesystem::path max_pyramid_cache_file(const Scene& scene);

}  // namespace parallax
