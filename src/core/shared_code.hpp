// The shared GLSL/C++ technique code as C++ (DESIGN.md, "One source of truth per technique").
// This header gives the constants and types of shaders/ (limits.glsl, types.glsl) and the entry
// points C++ callers need; the functions themselves are compiled once, in shared_code.cpp.
#pragma once

#include "core/shared_types.hpp"
#include "core/techniques.hpp"

namespace parallax::shader {

// A VDM table as the shared code samples it (shaders/techniques/vdm.glsl; src/bake/vdm_textures
// builds one from a compressed table).
struct VdmSamplers {
    sampler2DArray weights;
    sampler2DArray functions;
    sampler2DArray silhouette;
    VdmParams params;
};

// What a technique reads besides the material and the view: the base surface's shape operator
// (xx, xy, yy in the tangent frame, 1/uv units; only vdm reads it) and baked tables.
struct TechniqueExtras {
    vec3 shape_ts{0.0f};
    const VdmSamplers* vdm = nullptr;  // required by vdm
};

// Runs technique `t`'s trace_<name> function from shaders/techniques/. Throws parallax::Error
// for truth (not shared code) and for vdm without extras.vdm.
TraceResult trace(Technique t, sampler2D material, vec2 uv, vec3 view_ts, TechniqueParams p,
                  const TechniqueExtras& extras = {});

// shaders/techniques/vdm.glsl.
bool vdm_in_shadow(sampler2DArray weights, sampler2DArray functions, sampler2DArray silhouette,
                   vec2 hit_uv, float hit_height, vec3 light_ts, vec3 shape_ts, TechniqueParams p,
                   VdmParams q, INOUT(int) fetches);
float normal_curvature(vec3 shape_ts, vec2 w);

// shaders/common/footprint.glsl.
float footprint_lod(vec2 texture_size, vec2 duv_dx, vec2 duv_dy);
float footprint_minor_axis(vec2 a, vec2 b);
vec2 search_step_uv(vec3 view_ts, TechniqueParams p, bool layered);
float pixel_height_lod(vec2 texture_size, vec2 duv_dx, vec2 duv_dy, vec3 view_ts, TechniqueParams p,
                       bool layered);

// shaders/common/lighting.glsl.
vec3 light_direction(LightParams light, vec3 point);
vec3 light_radiance(LightParams light, vec3 point);

// shaders/common/shading.glsl.
vec3 shade_blinn_phong(sampler2D material, vec2 uv, float lod, ShadingInputs s, INOUT(int) fetches);

}  // namespace parallax::shader
