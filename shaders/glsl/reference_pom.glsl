// GLSL only, not shared code (it is not in shaders/shared.list): the "straightforward reference
// POM shader" of issue 4's performance goal, the textbook way of writing parallax occlusion
// mapping, which `parallax bench --backend gpu --reference-pom` times against trace_pom
// (docs/performance.md). Same rules as techniques/pom.glsl: the layer count by view angle
// (layer_count), the same steps, and the same intersection of the last segment. What differs is
// how it is written: a loop with a data-dependent exit and texture() inside, so every fetch takes
// its level of detail from the implicit derivatives of the marched uv, instead of one level
// passed in (p.lod is not read). The C++ side of the shared subset deliberately has no implicit
// derivatives, which is why this exists only as GLSL. It returns TraceResult, so the glue
// (render.frag) calls it in place of a technique (GpuRenderer::set_technique_source).
TraceResult trace_reference_pom(sampler2D material, BakedData baked, vec2 uv, vec3 view_ts,
                                TechniqueParams p) {
    vec3 v = safe_view(view_ts);
    int n = layer_count(v, p);
    vec2 step_uv = full_depth_offset(v, p.depth_scale) / float(n);
    float step_height = 1.0f / float(n);

    vec2 uv_i = uv;
    float layer = 1.0f;
    float d = texture(material, uv_i).a;
    float above = layer - d;
    int i = 0;
    while (i < n && layer > d) {
        above = layer - d;
        uv_i += step_uv;
        layer -= step_height;
        d = texture(material, uv_i).a;
        ++i;
    }

    float below = layer - d;
    if (above > 0.0f && below <= 0.0f) {
        float back = below / (above - below);
        return trace_result(uv_i + step_uv * back, layer - step_height * back, i + 1);
    }
    return trace_result(uv_i, max(layer, 0.0f), i + 1);
}
