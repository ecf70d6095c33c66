// The CPU reference renderer: tile-parallel rasterization of the coarse mesh, then, per
// covered pixel, the shared fragment pipeline (shaders/common/fragment.glsl: the technique, its
// shadow method and the shading the GPU runs).
#pragma once

#include "core/frame.hpp"
#include "core/frame_shading.hpp"
#include "core/scene.hpp"

namespace parallax {

Frame render_cpu(const Scene& scene);
// The same into `frame`, reusing its buffers when the size is unchanged (benchmarks, viewers).
void render_cpu(const Scene& scene, Frame& frame);

}  // namespace parallax
