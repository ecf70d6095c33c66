// A max pyramid laid out as the shared code reads it (shaders/data/max_pyramid.glsl): the data
// kind `maxmip`'s BakedTextures. One Texture2D whose mip levels are the pyramid's levels, read
// only by texelFetch, so its filters never apply; uploaded as GL_RGBA32F, so the corners are the
// material's heights bit for bit and the walk meets the very field the other techniques sample.
#pragma once

#include <cstdint>

#include "bake/max_pyramid.hpp"
#include "core/baked_textures.hpp"
#include "core/texture.hpp"

namespace parallax {

struct MaxPyramidTextures final : BakedTextures {
    std::uint64_t material_hash = 0;  // of the material it was baked from
    // Level k is max(1, P >> k) x max(1, Q >> k), P and Q the powers of two at or above the
    // material's size (GL's mip sizes), top_level + 1 levels; texels outside the pyramid's nodes
    // are 0 and never read.
    Texture2D pyramid;
    shader::MaxPyramidParams params;

    DataKind kind() const override { return DataKind::maxmip; }
    std::vector<BakedSlot> slots() const override;
    std::vector<BakedUniform> uniforms() const override;
    void attach(shader::BakedData& data) const override;
    nlohmann::json describe() const override;
};

MaxPyramidTextures make_max_pyramid_textures(const MaxPyramid& pyramid,
                                             std::uint64_t material_hash);

}  // namespace parallax
