// The shared GLSL/C++ technique code as C++ (DESIGN.md, "One source of truth per technique").
// This header gives the constants and types of shaders/ (limits.glsl, types.glsl) and the entry
// points C++ callers need; the functions themselves are compiled once, in shared_code.cpp.
#pragma once

#include "core/shared_types.hpp"
#include "core/techniques.hpp"

namespace parallax::shader {

// Runs technique `t`'s trace_<name> function from shaders/techniques/.
TraceResult trace(Technique t, sampler2D material, vec2 uv, vec3 view_ts, TechniqueParams p);

// shaders/common/footprint.glsl.
float footprint_lod(vec2 texture_size, vec2 duv_dx, vec2 duv_dy);

// shaders/common/lighting.glsl.
vec3 light_direction(LightParams light, vec3 point);
vec3 light_radiance(LightParams light, vec3 point);

// shaders/common/shading.glsl.
vec3 shade_blinn_phong(sampler2D material, vec2 uv, float lod, ShadingInputs s, INOUT(int) fetches);

}  // namespace parallax::shader
