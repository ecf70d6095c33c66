// The cone map (and the relaxed one) for tests that render any technique: the real bake, which is
// exact and takes milliseconds on a test's small material, so a cone render in a test is the
// product's own.
#pragma once

#include <memory>

#include "bake/cone_map.hpp"
#include "bake/cone_map_textures.hpp"
#include "bake/max_pyramid.hpp"
#include "bake/relaxed_cone_map.hpp"
#include "core/scene.hpp"

namespace parallax::testing {

inline void attach_cone_map(Scene& scene) {
    scene.baked[std::size_t(DataKind::cone)] =
        std::make_shared<const ConeMapTextures>(make_cone_map_textures(
            bake_cone_map(bake_max_pyramid(scene.texture)), scene.material.hash));
}

inline void attach_relaxed_cone_map(Scene& scene) {
    scene.baked[std::size_t(DataKind::relaxed_cone)] = std::make_shared<const ConeMapTextures>(
        make_cone_map_textures(bake_relaxed_cone_map(bake_max_pyramid(scene.texture)),
                               scene.material.hash, DataKind::relaxed_cone));
}

}  // namespace parallax::testing
