// `pom`: parallax occlusion mapping, Tatarchuk 2006. The linear search of `steep` (layer count
// by view angle), then the last segment is intersected with the height profile taken as linear
// between the samples above and below the ray: with a = layer - D before the crossing (> 0) and
// b = layer - D after it (<= 0), the crossing lies a / (a - b) of the way along the step.
// Up to n + 1 fetches.
TraceResult trace_pom(sampler2D material, BakedData baked, vec2 uv, vec3 view_ts,
                      TechniqueParams p) {
    int fetches = 0;
    vec3 v = safe_view(view_ts);
    int n = layer_count(v, p);
    vec2 step_uv = full_depth_offset(v, p.depth_scale) / float(n);
    float step_height = 1.0f / float(n);
    vec2 uv_i = uv;
    float layer = 1.0f;
    float d = height_at(material, uv_i, p.height_lod, fetches);
    float above = layer - d;  // ray height over the field at the previous sample
    for (int i = 0; i < MAX_LAYERS; ++i) {
        if (i >= n || layer <= d) {
            break;
        }
        above = layer - d;
        uv_i += step_uv;
        layer -= step_height;
        d = height_at(material, uv_i, p.height_lod, fetches);
    }
    float below = layer - d;
    if (above > 0.0f && below <= 0.0f) {
        float back = below / (above - below);  // fraction of a step to go back, in [-1, 0]
        uv_i += step_uv * back;
        return trace_result(uv_i, layer + step_height * (-back), fetches);
    }
    return trace_result(uv_i, max(layer, 0.0f), fetches);
}
