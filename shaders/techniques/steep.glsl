// `steep`: steep parallax mapping, McGuire & McGuire 2005. March the ray down through n equal
// layers of height, from the top (D = 1) at uv, and stop at the first sample where the ray is
// at or below the surface (layer height <= D). The answer is that sample: exact to within one
// layer. The search always ends: at the bottom layer (height 0) every D >= 0 stops it. The
// seen point is the sample on the ray: its height is the layer's, not D there.
// The march is common/bracket.glsl's march_to_bracket, shared with pom, relief and secant.
// With p.silhouettes = 1 the march runs in a shell curved with the mesh
// (common/curved_shell.glsl) and returns hit = false where the ray leaves it: silhouettes
// (docs/techniques/silhouettes.md).
// Up to n + 1 fetches.
TraceResult trace_steep(sampler2D material, BakedData baked, vec2 uv, vec3 view_ts,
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
    march_to_bracket(material, uv, step_uv, step_height, bend, n, p.height_lod, uv_below,
                     layer_below, above, below, fetches);
    return unbracketed_result(uv, uv_below, layer_below, below, bend, fetches);
}
