// The max pyramid for tests that render any technique: the real bake, which is exact and takes
// milliseconds, so a maxmip render in a test is the product's own.
#pragma once

#include <memory>

#include "bake/max_pyramid.hpp"
#include "bake/max_pyramid_textures.hpp"
#include "core/scene.hpp"

namespace parallax::testing {

inline std::shared_ptr<const MaxPyramidTextures> max_pyramid_of(const Texture2D& material,
                                                                std::uint64_t material_hash = 0) {
    return std::make_shared<const MaxPyramidTextures>(
        make_max_pyramid_textures(bake_max_pyramid(material), material_hash));
}

inline void attach_max_pyramid(Scene& scene) {
    scene.baked[std::size_t(DataKind::maxmip)] = max_pyramid_of(scene.texture, scene.material.hash);
}

}  // namespace parallax::testing
