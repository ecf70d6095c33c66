// A small distance volume for tests that render any technique: the real bake (exact and fast)
// with 8 slices instead of 32, so a sphere-trace render's accuracy is coarse but its bytes are
// the same every run.
#pragma once

#include <memory>

#include "bake/distance_bake.hpp"
#include "bake/distance_textures.hpp"
#include "core/scene.hpp"

namespace parallax::testing {

inline std::shared_ptr<const DistanceTextures> small_distance(const Texture2D& material,
                                                              std::uint64_t material_hash,
                                                              float depth_scale, int slices = 8) {
    DistanceBakeOptions options;
    options.slices = slices;
    return std::make_shared<const DistanceTextures>(make_distance_textures(
        bake_distance_volume(material, depth_scale, options), material_hash));
}

inline void attach_small_distance(Scene& scene) {
    scene.baked[std::size_t(DataKind::distance)] =
        small_distance(scene.texture, scene.material.hash, scene.description.depth_scale);
}

}  // namespace parallax::testing
