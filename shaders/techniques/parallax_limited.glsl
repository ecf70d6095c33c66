// `parallax-limited`: parallax mapping with offset limiting, Welsh 2004. The 1 / v.z of
// Kaneko's offset is dropped, so the offset never exceeds (1 - D) * s however grazing the view:
//     uv' = uv - v.xy * (1 - D(uv)) * s
// Stable at grazing angles, at the price of too little parallax there. One fetch.
TraceResult trace_parallax_limited(sampler2D material, BakedData baked, vec2 uv, vec3 view_ts,
                      TechniqueParams p) {
    int fetches = 0;
    vec3 v = safe_view(view_ts);
    float d = height_at(material, uv, p.height_lod, fetches);
    return trace_result(uv - vec2(v.x, v.y) * (1.0f - d) * p.depth_scale, d, fetches);
}
