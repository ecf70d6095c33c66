// A distance volume laid out as the shared code samples it (shaders/data/distance_volume.glsl):
// the data kind `distance`'s BakedTextures. The CPU renderer samples the Texture3D through
// shader::sampler3D, the GPU renderer uploads the same texels as GL_R8.
#pragma once

#include <cstdint>

#include "bake/distance_bake.hpp"
#include "core/baked_textures.hpp"
#include "core/texture.hpp"

namespace parallax {

struct DistanceTextures final : BakedTextures {
    int slices = 0;
    float depth_scale = 0.0f;
    std::uint64_t material_hash = 0;  // of the material it was baked from
    Texture3D volume;                 // width x height x slices, red = code / 255
    shader::DistanceParams params;

    DataKind kind() const override { return DataKind::distance; }
    std::vector<BakedSlot> slots() const override;
    std::vector<BakedUniform> uniforms() const override;
    void attach(shader::BakedData& data) const override;
    nlohmann::json describe() const override;
};

// What a trilinear sample may exceed the distance at its point by, in uv units, for a volume of
// this shape: half a voxel's diagonal (the distance is 1-Lipschitz, so the trilinear mix of the
// eight voxels around a point exceeds the distance there by at most sum_i w_i |p - c_i|, which is
// at most sqrt(sum over axes of t(1 - t) s^2) <= half the diagonal), plus what GPUs' filtering
// adds: 8-bit weights (2^-9 of the step between neighbours on each axis; neighbours differ by at
// most a voxel's side plus one quantization step), and a result rounded to the format's 1/255
// (units that filter R8 in 8-bit fixed point, as llvmpipe does, may round up by half of that).
float distance_sample_margin(int width, int height, int slices, float depth_scale,
                             float max_distance);

DistanceTextures make_distance_textures(const DistanceVolume& volume, std::uint64_t material_hash);

}  // namespace parallax
