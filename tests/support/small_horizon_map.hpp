// The horizon map for tests that render with --shadows horizon: the real bake at the default 8
// azimuths, exact for the bilinear field and quick on the small materials tests use.
#pragma once

#include <memory>

#include "bake/horizon_map.hpp"
#include "bake/horizon_map_textures.hpp"
#include "core/scene.hpp"

namespace parallax::testing {

inline void attach_horizon_map(Scene& scene, int azimuths = HorizonBakeOptions{}.azimuths) {
    scene.baked[std::size_t(DataKind::horizon)] = std::make_shared<const HorizonMapTextures>(
        make_horizon_map_textures(bake_horizon_map(scene.texture, azimuths), scene.material.hash));
}

}  // namespace parallax::testing
