// `none`: plain texture mapping. The seen texel is the one under the pixel; shading uses the
// coarse normal (the registry marks it so).
TraceResult trace_none(sampler2D material, BakedData baked, vec2 uv, vec3 view_ts,
                      TechniqueParams p) {
    return trace_result(uv, 1.0f, 0);
}
