// `parallax-slope`: iterative parallax mapping with slope information, Premecz 2006.
// Each iteration intersects the view ray with the tangent plane of the height field at the
// current estimate (uv_i, D_i), and moves the estimate to that intersection. With the ray
// r(t) = (uv, 0) - t * v (z = height above the top, so the field is z = -(1 - D) * s) and the
// field's normal n_i = (-s * grad D, 1) at q_i = (uv_i, -(1 - D_i) * s), the plane
// dot(n_i, r(t) - q_i) = 0 gives
//     t = dot(n_i, (uv - uv_i, (1 - D_i) * s)) / dot(n_i, v),   uv_{i+1} = uv - t * v.xy.
// One iteration from uv_0 = uv is the notes' single step; it is exact on a planar ramp.
// t is kept inside the shell [0, s / v.z]; a plane facing away from the eye (dot <= 0) leaves
// the estimate where it is. 5 fetches per iteration.
TraceResult trace_parallax_slope(sampler2D material, BakedData baked, vec2 uv, vec3 view_ts,
                      TechniqueParams p) {
    int fetches = 0;
    vec3 v = safe_view(view_ts);
    float s = p.depth_scale;
    int iterations = clamp(p.iterations, 1, MAX_SLOPE_ITERATIONS);
    vec2 uv_i = uv;
    float d_i = height_at(material, uv_i, p.height_lod, fetches);
    float ray_height = 1.0f;  // the ray's own height at uv_i: the seen point lies on the ray
    for (int i = 0; i < MAX_SLOPE_ITERATIONS; ++i) {
        if (i >= iterations) {
            break;
        }
        vec3 n = vec3(-s * height_gradient(material, uv_i, p.height_lod, fetches), 1.0f);
        float n_dot_v = dot(n, v);
        if (n_dot_v > 0.0f) {
            float t = clamp(dot(n, vec3(uv - uv_i, (1.0f - d_i) * s)) / n_dot_v, 0.0f, s / v.z);
            uv_i = uv - t * vec2(v.x, v.y);
            ray_height = s > 0.0f ? 1.0f - t * v.z / s : 1.0f;
            d_i = height_at(material, uv_i, p.height_lod, fetches);
        }
    }
    return trace_result(uv_i, clamp(ray_height, 0.0f, 1.0f), fetches);
}
