// `bump`: bump mapping (Blinn 1978). The seen texel is the one under the pixel; only the
// shading normal changes, from D_u, D_v at that texel (shade_blinn_phong does that part).
TraceResult trace_bump(sampler2D material, BakedData baked, vec2 uv, vec3 view_ts,
                      TechniqueParams p) {
    return trace_result(uv, 1.0f, 0);
}
