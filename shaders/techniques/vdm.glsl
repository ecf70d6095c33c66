// `vdm`: view-dependent displacement mapping, Wang et al. 2003 (docs/techniques/vdm.md). No
// search: the hit is looked up in a baked table t(u, v, θ, φ, c) (src/bake/vdm_table.hpp), the
// fraction of the full depth offset at which the view ray meets the surface over a base bent to
// curvature c along the view's azimuth; uv' = uv + t * full_depth_offset(v, s). The table is
// stored factorized, t = sum_r W_r(u, v) E_r(θ, φ, c) (src/bake/vdm_compress.hpp), in the three
// array textures of its data kind (shaders/data/vdm_table.glsl, BakedData::vdm):
//   weights:    size x size, repeat; layer g holds W_4g .. W_4g+3 of t for g < groups, then the
//               max-polar map's weights
//   functions:  x = φ (azimuth_count texels, repeat), y = θ (polar_count texels, clamp: views
//               beyond max_polar reuse the last polar sample), layer g * curvature_count + i
//               holds E_4g .. E_4g+3 at curvature sample i
//   silhouette: x = φ (repeat), y = curvature sample (clamp), layer g: the max-polar map's
//               functions
// Bilinear W times bilinear-in-(φ, θ), linear-in-c E is the tensor-product interpolation of the
// truncated table. Whether the ray hits at all is not interpolated from the -1 entries (that
// would blend "no hit" with distances) but decided against the interpolated maximal view polar
// angle θ_max(u, v, φ, c): the silhouette moves smoothly between samples.

const float VDM_TWO_PI = 6.28318531f;

// The planar direction of v (unit), or +x where v is (almost) the normal and any will do.
vec2 azimuth_direction(vec3 v) {
    float len = length(vec2(v.x, v.y));
    return len > 1e-6f ? vec2(v.x, v.y) / len : vec2(1.0f, 0.0f);
}

// The fractional curvature sample of c, clamped to the table's range.
float vdm_curvature_index(float c, VdmParams q) {
    float half_count = float(q.curvature_count / 2);
    float index = c / q.max_curvature * half_count + (half_count - 1.0f);
    // Written so that a NaN lands on sample 0 (clamp leaves NaN undefined in GLSL).
    return index > 0.0f ? min(index, float(q.curvature_count - 1)) : 0.0f;
}

// t at (uv, θ, φ, curvature index ci): 3 fetches per group of 4 components.
float vdm_depth_fraction(VdmTable table, vec2 uv, float polar, float azimuth, float ci,
                         INOUT(int) fetches) {
    VdmParams q = table.params;
    vec2 direction = vec2(azimuth / VDM_TWO_PI + 0.5f / float(q.azimuth_count),
                          (polar / q.max_polar * float(q.polar_count - 1) + 0.5f) /
                              float(q.polar_count));
    int c0 = int(floor(ci));
    int c1 = min(c0 + 1, q.curvature_count - 1);
    float blend = ci - float(c0);
    float t = 0.0f;
    for (int g = 0; g < MAX_VDM_GROUPS; ++g) {
        if (g >= q.groups) {
            break;
        }
        vec4 w = textureLod(table.weights, vec3(uv, float(g)), 0.0f);
        vec4 e0 =
            textureLod(table.functions, vec3(direction, float(g * q.curvature_count + c0)), 0.0f);
        vec4 e1 =
            textureLod(table.functions, vec3(direction, float(g * q.curvature_count + c1)), 0.0f);
        t += dot(w, mix(e0, e1, blend));
        fetches += 3;
    }
    return t;
}

// θ_max at (uv, φ, curvature index ci), radians: 2 fetches per group.
float vdm_max_polar(VdmTable table, vec2 uv, float azimuth, float ci, INOUT(int) fetches) {
    VdmParams q = table.params;
    vec2 coordinate = vec2(azimuth / VDM_TWO_PI + 0.5f / float(q.azimuth_count),
                           (ci + 0.5f) / float(q.curvature_count));
    float angle = 0.0f;
    for (int g = 0; g < MAX_VDM_GROUPS; ++g) {
        if (g >= q.silhouette_groups) {
            break;
        }
        vec4 w = textureLod(table.weights, vec3(uv, float(q.groups + g)), 0.0f);
        vec4 e = textureLod(table.silhouette, vec3(coordinate, float(g)), 0.0f);
        angle += dot(w, e);
        fetches += 2;
    }
    return angle;
}

// The curvature comes from p.shape_ts (set per pixel by the fragment pipeline).
TraceResult trace_vdm(sampler2D material, BakedData baked, vec2 uv, vec3 view_ts,
                      TechniqueParams p) {
    int fetches = 0;
    vec3 v = safe_view(view_ts);
    float polar = acos(clamp(v.z, -1.0f, 1.0f));
    vec2 w = azimuth_direction(v);
    float azimuth = atan(w.y, w.x);  // w, not v.xy: atan(0, 0) is undefined in GLSL
    float ci = vdm_curvature_index(normal_curvature(p.shape_ts, w), baked.vdm.params);
    if (polar > vdm_max_polar(baked.vdm, uv, azimuth, ci, fetches)) {
        return no_hit_result(uv, fetches);
    }
    float t = max(vdm_depth_fraction(baked.vdm, uv, polar, azimuth, ci, fetches), 0.0f);
    return trace_result(uv + t * full_depth_offset(v, p.depth_scale), 1.0f - t, fetches);
}

// VDM's own shadow test (Wang et al. 2003, section 3.3; the notes' five steps) for the point
// seen at hit.uv, hit.height (its registry row's shadow method): (1) P̂ from the view lookup; (2) the light direction l (tangent
// space, unit, towards the light); (3) P'' on the top surface where the ray from P̂ towards the
// light leaves the shell, uv'' = hit_uv - (1 - hit_height) * full_depth_offset(l, s); (4) t''
// looked up at P'' in direction l; (5) the ray from P'' down towards P̂ meets the surface at
// depth fraction t'' and reaches P̂ at 1 - hit_height, so P̂ is in shadow when t'' falls short
// of that (by more than the bias that absorbs the table's interpolation and compression error).
// In the paper's distances (d = t s / cos θ) this is d'' < |P'' P̂|. A light below the coarse
// surface's horizon is behind the surface itself: in shadow, as a shadow ray finds it (no
// fetches). 3 to 5 fetches a group otherwise.
bool vdm_in_shadow(sampler2D material, BakedData baked, TraceResult hit, vec3 light_ts,
                   TechniqueParams p, INOUT(int) fetches) {
    if (light_ts.z <= 0.0f) {
        return true;
    }
    vec3 l = safe_view(light_ts);
    float depth = 1.0f - hit.height;
    vec2 uv_top = hit.uv - depth * full_depth_offset(l, p.depth_scale);
    float polar = acos(clamp(l.z, -1.0f, 1.0f));
    vec2 w = azimuth_direction(l);
    float azimuth = atan(w.y, w.x);
    float ci = vdm_curvature_index(normal_curvature(p.shape_ts, w), baked.vdm.params);
    if (polar > vdm_max_polar(baked.vdm, uv_top, azimuth, ci, fetches)) {
        return false;  // the light ray from P'' leaves the shell: nothing on it blocks the light
    }
    float t_light = vdm_depth_fraction(baked.vdm, uv_top, polar, azimuth, ci, fetches);
    return t_light < depth - baked.vdm.params.shadow_bias;
}
