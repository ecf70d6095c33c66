// A cone map laid out as the shared code reads it (shaders/data/cone_map.glsl): the data kind
// `cone`'s BakedTextures. One W x 2H Texture2D read only by texelFetch, in half floats
// (GL_RGBA16F): each apex rounded up and each ratio down to a half, so that rounding only narrows
// a cone, and the CPU reads the very halves the GPU holds. The relaxed cone map (kind
// relaxed_cone) is laid out the same and attached as BakedData's relaxed_cone.
#pragma once

#include <cstdint>

#include "bake/cone_map.hpp"
#include "core/baked_textures.hpp"
#include "core/texture.hpp"

namespace parallax {

struct ConeMapTextures final : BakedTextures {
    DataKind data_kind = DataKind::cone;  // or DataKind::relaxed_cone
    std::uint64_t material_hash = 0;      // of the material it was baked from
    // Texel (i, j + qy H) = (m, r of quadrant 2 qy, r of quadrant 1 + 2 qy, 1) of cell (i, j),
    // rounded to halves as above:
    // rows 0 .. H - 1 for rays towards -y, H .. 2H - 1 towards +y; green towards -x, blue +x.
    Texture2D cones;

    DataKind kind() const override { return data_kind; }
    std::vector<BakedSlot> slots() const override;
    std::vector<BakedUniform> uniforms() const override;
    void attach(shader::BakedData& data) const override;
    nlohmann::json describe() const override;
};

ConeMapTextures make_cone_map_textures(const ConeMap& map, std::uint64_t material_hash,
                                       DataKind kind = DataKind::cone);

}  // namespace parallax
