// The shared GLSL/C++ technique code as C++ (DESIGN.md, "One source of truth per technique").
// This header gives the constants and types of shaders/ (limits.glsl, types.glsl) and the entry
// points C++ callers need; the functions themselves are compiled once, in shared_code.cpp.
#pragma once

#include "core/shared_types.hpp"
#include "core/techniques.hpp"

namespace parallax::shader {

// Runs technique `t`'s trace_<name> function from shaders/techniques/ (p.technique and
// p.layered are set from `t`; the caller sets p.shape_ts where the technique reads it). Throws
// parallax::Error for truth (not shared code). `baked` holds the data kinds `t` reads.
TraceResult trace(Technique t, sampler2D material, vec2 uv, vec3 view_ts, TechniqueParams p,
                  const BakedData& baked = {});

// shaders/common/fragment.glsl: the fragment pipeline, and the registry's dispatch it calls.
FragmentResult shade_fragment(sampler2D material, sampler2D normal_map, BakedData baked,
                              SurfacePoint f, TechniqueParams frame_params,
                              ShadingInputs frame_shading, LightParams light, bool shadows);
TraceResult trace_technique(sampler2D material, BakedData baked, vec2 uv, vec3 view_ts,
                            TechniqueParams p);
bool technique_in_shadow(sampler2D material, BakedData baked, TraceResult hit, vec3 light_ts,
                         TechniqueParams p, INOUT(int) fetches);

// shaders/common/view.glsl and height.glsl: uv space under a tiling that differs per axis
// (core/uv_tiling.hpp), and the height field's normal in it.
vec3 uv_space_direction(vec3 d, vec2 aspect);
vec3 true_normal(vec3 n, vec2 aspect);
vec3 height_field_normal(vec2 gradient, float depth_scale);

// shaders/common/curved_shell.glsl.
float normal_curvature(vec3 shape_ts, vec2 w);

// shaders/techniques/vdm.glsl.
bool vdm_in_shadow(sampler2D material, BakedData baked, TraceResult hit, vec3 light_ts,
                   TechniqueParams p, INOUT(int) fetches);

// shaders/common/light_march.glsl: the search techniques' shadow test.
bool height_march_in_shadow(sampler2D material, BakedData baked, TraceResult hit, vec3 light_ts,
                            TechniqueParams p, INOUT(int) fetches);

// shaders/common/soft_shadow.glsl: a disk light's soft shadows, for the techniques whose own
// method is the light march (TechniqueParams::soft_shadows).
float disk_share_below(float x);
float soft_shadow_hidden(sampler2D material, TraceResult hit, vec3 light_ts, float radius,
                         TechniqueParams p, INOUT(int) fetches);

// shaders/common/horizon_shadow.glsl: the horizon map's shadow method, for any technique.
float horizon_elevation(HorizonMap map, vec2 uv, vec3 toward, float depth_scale,
                        INOUT(int) fetches);
float horizon_shadow_hidden(HorizonMap map, TraceResult hit, vec3 light_ts, float radius,
                            TechniqueParams p, INOUT(int) fetches);

// shaders/techniques/sphere_trace.glsl: the volume's lower bound on the distance to the surface.
float distance_bound(DistanceVolume volume, vec2 uv, float height, float depth_scale,
                     INOUT(int) fetches);
bool sphere_trace_in_shadow(sampler2D material, BakedData baked, TraceResult hit, vec3 light_ts,
                            TechniqueParams p, INOUT(int) fetches);

// shaders/techniques/maxmip.glsl: the ray's first meeting with one cell's bilinear patch, and
// its shadow test.
float bilinear_patch_hit(vec4 corners, vec2 enter, vec2 dc, float z_enter, float dz, float curve,
                         float tau_end);
bool bilinear_patch_below(vec4 corners, vec2 enter, vec2 dc, float z_enter, float dz, float tau_end,
                          float epsilon);
bool maxmip_in_shadow(sampler2D material, BakedData baked, TraceResult hit, vec3 light_ts,
                      TechniqueParams p, INOUT(int) fetches);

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
vec3 shade_blinn_phong(sampler2D material, sampler2D normal_map, vec2 uv, float lod,
                       ShadingInputs s, INOUT(int) fetches);

}  // namespace parallax::shader
