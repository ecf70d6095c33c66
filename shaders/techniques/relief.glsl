// `relief`: relief mapping, Policarpo, Oliveira & Comba 2005. The linear search of `steep`
// (layer count by view angle) brackets the first crossing between the last sample above the
// surface and the first one at or below it; then N binary-search steps halve the bracket: with
// the bracket as fractions t of the last step back from the sample below (t_below = 0, on or
// under the field; t_above = 1, over it), sample the midpoint t_m = (t_below + t_above) / 2 and
// keep the half whose ends still straddle the surface (the paper's depth += size, halved each
// step). The answer is the bracket's end below the surface, as in the paper's shader: the
// crossing lies at most 2^-N of a step before it. N = 0 is `steep`.
// With p.silhouettes = 1 the march runs in a shell curved with the mesh
// (common/curved_shell.glsl) and returns hit = false where the ray leaves it: silhouettes
// (docs/techniques/silhouettes.md).
// Up to n + 1 + N fetches.
TraceResult trace_relief(sampler2D material, BakedData baked, vec2 uv, vec3 view_ts,
                         TechniqueParams p) {
    int fetches = 0;
    vec3 v = safe_view(view_ts);
    vec2 step_uv;
    float step_height;
    float bend;
    int n = shell_march_steps(v, p, step_uv, step_height, bend);
    vec2 uv_below;
    float layer_below;
    float above;
    float below;
    if (!march_to_bracket(material, uv, step_uv, step_height, bend, n, p.height_lod, uv_below,
                          layer_below, above, below, fetches)) {
        return unbracketed_result(uv, uv_below, layer_below, below, bend, fetches);
    }
    int steps = clamp(p.refinement_steps, 0, MAX_REFINEMENT_STEPS);
    float t_below = 0.0f;
    float t_above = 1.0f;
    for (int i = 0; i < MAX_REFINEMENT_STEPS; ++i) {
        if (i >= steps) {
            break;
        }
        float t = 0.5f * (t_below + t_above);
        float d = height_at(material, uv_below - step_uv * t, p.height_lod, fetches);
        if (shell_ray_height(layer_below + step_height * t, bend) <= d) {
            t_below = t;
        } else {
            t_above = t;
        }
    }
    // n subtractions of 1/n can leave the bottom layer a little below 0; steep clamps it too.
    return shell_trace_result(uv_below - step_uv * t_below, layer_below + step_height * t_below,
                              bend, fetches);
}
