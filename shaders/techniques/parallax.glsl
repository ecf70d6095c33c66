// `parallax`: parallax mapping, Kaneko et al. 2001. From the notes: the ray at depth
// (1 - D) * s below the top has moved v.xy / v.z * (1 - D) * s across the surface, and the
// height D at the pixel's own uv stands in for the unknown height at the hit:
//     uv' = uv - (v.xy / v.z) * (1 - D(uv)) * s
// Exact where the height is locally constant; at grazing angles 1 / v.z makes the offset blow
// up (`parallax-limited` is the usual fix). One fetch.
TraceResult trace_parallax(sampler2D material, BakedData baked, vec2 uv, vec3 view_ts,
                      TechniqueParams p) {
    int fetches = 0;
    vec3 v = safe_view(view_ts);
    float d = height_at(material, uv, p.height_lod, fetches);
    return trace_result(uv + full_depth_offset(v, p.depth_scale) * (1.0f - d), d, fetches);
}
