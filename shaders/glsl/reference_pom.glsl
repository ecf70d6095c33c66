// A straightforward POM, as commonly written (GLSL only; not a technique of the registry): the
// baseline `parallax bench --reference-pom` times our `pom` against (issue 4's performance goal).
// It samples with texture() and its implicit derivatives inside the loop, and marches a fixed
// max_layers steps with an early exit: the same quality as `pom` with min = max layers.
TraceResult trace_reference_pom(sampler2D material, vec2 uv, vec3 view_ts, TechniqueParams p) {
    vec3 v = normalize(vec3(view_ts.xy, max(view_ts.z, MIN_VIEW_COSINE)));
    int n = clamp(p.max_layers, 1, MAX_LAYERS);
    vec2 step_uv = -v.xy / v.z * p.depth_scale / float(n);
    float step_height = 1.0 / float(n);
    vec2 cur_uv = uv;
    float layer = 1.0;
    float d = texture(material, cur_uv).a;
    float prev_above = 0.0;
    int fetches = 1;
    for (int i = 0; i < n && layer > d; ++i) {
        prev_above = layer - d;
        cur_uv += step_uv;
        layer -= step_height;
        d = texture(material, cur_uv).a;
        ++fetches;
    }
    float below = layer - d;
    float back = prev_above > 0.0 ? below / (prev_above - below) : 0.0;
    TraceResult r;
    r.uv = cur_uv + step_uv * back;
    r.height = layer - step_height * back;
    r.fetches = fetches;
    return r;
}
