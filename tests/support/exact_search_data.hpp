// The baked data of the exact searches (maxmip, cone, relaxed-cone) for a test's own field: the
// max pyramid (maxmip's nodes, and every one's cell corners) and both cone maps, from the real
// bakes (milliseconds on a test's field), with a BakedData pointing at them.
#pragma once

#include "bake/cone_map.hpp"
#include "bake/cone_map_textures.hpp"
#include "bake/max_pyramid.hpp"
#include "bake/max_pyramid_textures.hpp"
#include "bake/relaxed_cone_map.hpp"
#include "core/texture.hpp"

namespace parallax::testing {

struct ExactSearchData {
    MaxPyramidTextures pyramid;
    ConeMapTextures cones;
    ConeMapTextures relaxed;
    shader::BakedData baked{};
    ExactSearchData(const ExactSearchData&) = delete;  // baked points at the textures: in place
    explicit ExactSearchData(const Texture2D& material) {
        const MaxPyramid p = bake_max_pyramid(material);
        pyramid = make_max_pyramid_textures(p, 0);
        cones = make_cone_map_textures(bake_cone_map(p), 0);
        relaxed = make_cone_map_textures(bake_relaxed_cone_map(p), 0, DataKind::relaxed_cone);
        pyramid.attach(baked);
        cones.attach(baked);
        relaxed.attach(baked);
    }
};

}  // namespace parallax::testing
