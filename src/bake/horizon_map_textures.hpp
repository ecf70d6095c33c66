// A horizon map laid out as the shared code reads it (shaders/data/horizon_map.glsl): the data
// kind `horizon`'s BakedTextures. One Texture2DArray of K / 4 layers at the material's size,
// linear within a layer, repeating; its texels are the codes / 255 rounded to half floats
// (uploaded as GL_RGBA16F, which holds them exactly, so both renderers blend the same values):
// 2 bytes per texel and azimuth on the GPU.
#pragma once

#include <cstdint>

#include "bake/horizon_map.hpp"
#include "core/baked_textures.hpp"
#include "core/texture.hpp"

namespace parallax {

struct HorizonMapTextures final : BakedTextures {
    std::uint64_t material_hash = 0;  // of the material it was baked from
    Texture2DArray angles;
    shader::HorizonMapParams params;

    DataKind kind() const override { return DataKind::horizon; }
    std::vector<BakedSlot> slots() const override;
    std::vector<BakedUniform> uniforms() const override;
    void attach(shader::BakedData& data) const override;
    nlohmann::json describe() const override;
};

HorizonMapTextures make_horizon_map_textures(const HorizonMap& map, std::uint64_t material_hash);

}  // namespace parallax
