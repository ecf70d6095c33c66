// `secant`: relief mapping refined by the secant method, Risser, Shah & Pattanaik 2007. The
// linear search of `steep` brackets the first crossing; along the last step, as fractions t
// back from the sample below, the ray's height over the field is f(t) = layer(t) - D(uv(t)),
// with f(t_above) > 0 and f(t_below) <= 0. Each of N iterations intersects the ray with the
// line through the bracket's two samples (the secant of f),
//     t_x = t_below + (t_above - t_below) * f_below / (f_below - f_above),
// samples f there and keeps the sub-bracket whose ends still have opposite signs, so it never
// leaves the bracket (f_below - f_above < 0: no division by zero). The answer is the secant's
// intersection on the final bracket, which costs no fetch: N = 0 is `pom`, and where D is
// linear along the ray the first intersection is already exact.
// With p.silhouettes = 1 the march runs in a shell curved with the mesh
// (common/curved_shell.glsl) and returns hit = false where the ray leaves it: silhouettes
// (docs/techniques/silhouettes.md).
// Up to n + 1 + N fetches.
TraceResult trace_secant(sampler2D material, BakedData baked, vec2 uv, vec3 view_ts,
                         TechniqueParams p) {
    int fetches = 0;
    vec3 v = safe_view(view_ts);
    vec2 step_uv;
    float step_height;
    float bend;
    int n = shell_march_steps(v, p, step_uv, step_height, bend);
    vec2 uv_below;
    float layer_below;
    float f_above;
    float f_below;
    if (!march_to_bracket(material, uv, step_uv, step_height, bend, n, p.height_lod, uv_below,
                          layer_below, f_above, f_below, fetches)) {
        return unbracketed_result(uv, uv_below, layer_below, f_below, bend, fetches);
    }
    int steps = clamp(p.refinement_steps, 0, MAX_REFINEMENT_STEPS);
    float t_below = 0.0f;
    float t_above = 1.0f;
    for (int i = 0; i < MAX_REFINEMENT_STEPS; ++i) {
        if (i >= steps) {
            break;
        }
        float t = t_below + (t_above - t_below) * f_below / (f_below - f_above);
        float f = shell_ray_height(layer_below + step_height * t, bend) -
                  height_at(material, uv_below - step_uv * t, p.height_lod, fetches);
        if (f > 0.0f) {
            t_above = t;
            f_above = f;
        } else {
            t_below = t;
            f_below = f;
        }
    }
    float t = t_below + (t_above - t_below) * f_below / (f_below - f_above);
    return shell_trace_result(uv_below - step_uv * t, layer_below + step_height * t, bend,
                              fetches);
}
