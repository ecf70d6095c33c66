// `pom`: parallax occlusion mapping, Tatarchuk 2006. The linear search of `steep` (layer count
// by view angle), then the last segment is intersected with the height profile taken as linear
// between the samples above and below the ray: with a = layer - D before the crossing (> 0) and
// b = layer - D after it (<= 0), the crossing lies a / (a - b) of the way along the step.
// The march is common/bracket.glsl's march_to_bracket; a march that brackets nothing returns
// its last sample, as steep does.
// With p.silhouettes = 1 the march runs in a shell curved with the mesh
// (common/curved_shell.glsl) and returns hit = false where the ray leaves it: silhouettes
// (docs/techniques/silhouettes.md).
// Up to n + 1 fetches.
TraceResult trace_pom(sampler2D material, BakedData baked, vec2 uv, vec3 view_ts,
                      TechniqueParams p) {
    int fetches = 0;
    vec3 v = safe_view(view_ts);
    vec2 step_uv;
    float step_height;
    float bend;
    int n = shell_march_steps(v, p, step_uv, step_height, bend);
    vec2 uv_below;
    float layer_below;
    float above;  // ray height over the field at the sample before the crossing
    float below;  // and at the sample after it
    if (march_to_bracket(material, uv, step_uv, step_height, bend, n, p.height_lod, uv_below,
                         layer_below, above, below, fetches)) {
        float back = below / (above - below);  // fraction of a step to go back, in [-1, 0]
        return shell_trace_result(uv_below + step_uv * back,
                                  layer_below + step_height * (-back), bend, fetches);
    }
    return unbracketed_result(uv, uv_below, layer_below, below, bend, fetches);
}
