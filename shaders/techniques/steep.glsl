// `steep`: steep parallax mapping, McGuire & McGuire 2005. March the ray down through n equal
// layers of height, from the top (D = 1) at uv, and stop at the first sample where the ray is
// at or below the surface (layer height <= D). The answer is that sample: exact to within one
// layer. The search always ends: at the bottom layer (height 0) every D >= 0 stops it. The
// seen point is the sample on the ray: its height is the layer's, not D there.
// The march is common/bracket.glsl's march_to_bracket, shared with pom, relief and secant.
// Up to n + 1 fetches.
TraceResult trace_steep(sampler2D material, BakedData baked, vec2 uv, vec3 view_ts,
                      TechniqueParams p) {
    int fetches = 0;
    vec3 v = safe_view(view_ts);
    int n = layer_count(v, p);
    vec2 step_uv = full_depth_offset(v, p.depth_scale) / float(n);
    float step_height = 1.0f / float(n);
    vec2 uv_below;
    float layer_below;
    float above;
    float below;
    march_to_bracket(material, uv, step_uv, step_height, n, p.height_lod, uv_below, layer_below,
                     above, below, fetches);
    return trace_result(uv_below, max(layer_below, 0.0f), fetches);
}
