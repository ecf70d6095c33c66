// A small VDM table baked for tests in milliseconds: 16² texels (or `size`), 4 polar x 8 azimuth
// samples, 4 curvatures, rank 4 (+4 for the silhouette map). Coarse, so tests that use it assert
// robustness and plumbing, not accuracy (the accuracy tests bake what they need).
#pragma once

#include <memory>

#include "bake/vdm_bake.hpp"
#include "bake/vdm_compress.hpp"
#include "bake/vdm_textures.hpp"
#include "core/scene.hpp"

namespace parallax::testing {

inline VdmLayout small_vdm_layout(float depth_scale, int size = 16) {
    VdmLayout layout;
    layout.size = size;
    layout.polar_count = 4;
    layout.azimuth_count = 8;
    layout.curvature_count = 4;
    layout.depth_scale = depth_scale;
    return layout;
}

inline std::shared_ptr<const VdmTextures> small_vdm(const Texture2D& material,
                                                    std::uint64_t material_hash, float depth_scale,
                                                    int rank = 4, int size = 16) {
    VdmBakeOptions bake;
    bake.layout = small_vdm_layout(depth_scale, size);
    VdmCompressOptions compress;
    compress.rank = rank;
    compress.silhouette_rank = 4;
    return std::make_shared<const VdmTextures>(
        make_vdm_textures(compress_vdm(bake_vdm(material, bake), compress), material_hash));
}

// The scene with a small table of its own material at its depth scale (0 is baked as 0.05:
// a table needs a shell).
inline void attach_small_vdm(Scene& scene) {
    const float depth =
        scene.description.depth_scale > 0.0f ? scene.description.depth_scale : 0.05f;
    scene.baked[std::size_t(DataKind::vdm)] =
        small_vdm(scene.texture, scene.material.hash, std::min(depth, 1.0f));
}

}  // namespace parallax::testing
