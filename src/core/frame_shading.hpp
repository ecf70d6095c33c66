// What every renderer shades a frame with besides the per-pixel inputs: the background of
// uncovered pixels and the frame-wide part of the shared shading's inputs.
#pragma once

#include "core/scene.hpp"

namespace parallax {

// Linear RGB of pixels the mesh does not cover.
inline constexpr float kBackground[3] = {0.018f, 0.020f, 0.026f};

// The frame-wide part of shading: the scene's Blinn-Phong constants, the technique's bump flag,
// full light visibility. Renderers fill in the per-pixel vectors.
shader::ShadingInputs frame_shading_inputs(const Scene& scene);

// Whether the shared fragment pipeline runs a shadow method: the scene asks for shadows and
// the technique has one in shared code, or the scene's method is the horizon map's.
bool runs_shared_shadows(const Scene& scene);

}  // namespace parallax
