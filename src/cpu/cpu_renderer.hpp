// The CPU reference renderer: tile-parallel rasterization of the coarse mesh, then, per
// covered pixel, the shared technique code and the shared shading (the GLSL the GPU runs).
#pragma once

#include "core/frame.hpp"
#include "core/scene.hpp"

namespace parallax {

// Linear RGB of pixels the mesh does not cover.
inline constexpr float kBackground[3] = {0.018f, 0.020f, 0.026f};

// The frame-wide part of shading: the scene's Blinn-Phong constants, the technique's bump flag,
// full light visibility. Renderers fill in the per-pixel vectors.
shader::ShadingInputs frame_shading_inputs(const Scene& scene);

Frame render_cpu(const Scene& scene);
// The same into `frame`, reusing its buffers when the size is unchanged (benchmarks, viewers).
void render_cpu(const Scene& scene, Frame& frame);

}  // namespace parallax
