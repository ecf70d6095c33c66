// A compressed VDM table laid out as the shared code samples it (shaders/techniques/vdm.glsl
// documents the three array textures): the data kind `vdm`'s BakedTextures. The CPU renderer
// samples these through shader::sampler2DArray, the GPU renderer uploads the same texels.
#pragma once

#include <cstdint>

#include "bake/vdm_compress.hpp"
#include "core/baked_textures.hpp"
#include "core/texture.hpp"

namespace parallax {

// Depth fraction by which the light ray's hit may fall short of the seen point before VDM's
// shadow test calls it shadowed. The lookup at P'' interpolates rays from neighbouring texels,
// which meet blockers the exact ray would miss, so a small bias over-shadows. Measured against
// truth's shadow rays (tests/render/vdm_render_test.cpp, bricks 64², low light; pixels whose
// shadow differs, plane / sphere): bias 0.02: 5.2 % / 8.4 %; 0.05: 3.0 / 5.0; 0.1: 1.9 / 3.1;
// 0.15: 1.4 / 2.4; 0.2: 1.2 / 2.2 (truth shadows 4.5 % / 6.5 % of the pixels). 0.15 keeps
// most of the gain without dropping blockers shallower than 15 % of the shell.
inline constexpr float kVdmShadowBias = 0.15f;

struct VdmTextures final : BakedTextures {
    VdmLayout layout;
    int rank = 0;
    int silhouette_rank = 0;
    std::uint64_t material_hash = 0;  // of the material it was baked from
    Texture2DArray weights;           // size x size, rank/4 + silhouette_rank/4 layers, repeat
    Texture2DArray functions;         // azimuth x polar, (rank/4) * curvature_count layers
    Texture2DArray silhouette;        // azimuth x curvature, silhouette_rank/4 layers
    shader::VdmParams params;

    DataKind kind() const override { return DataKind::vdm; }
    std::vector<BakedSlot> slots() const override;
    std::vector<BakedUniform> uniforms() const override;
    void attach(shader::BakedData& data) const override;
    nlohmann::json describe() const override;
    // The shared code's view of this table (valid while it lives): BakedData::vdm.
    shader::VdmTable table() const;
};

// Throws parallax::Error when a rank is not a multiple of 4 or above 4 * MAX_VDM_GROUPS.
VdmTextures make_vdm_textures(const VdmCompressed& table, std::uint64_t material_hash);

}  // namespace parallax
