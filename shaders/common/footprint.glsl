// The mip level of a pixel's fetches, from its uv footprint: GL 4.5 eq. 8.3-8.6 (isotropic),
// rho = max(|d(uv * size)/dx|, |d(uv * size)/dy|), lambda = log2(rho). Techniques fetch every
// sample along the ray at this one level (docs/conventions.md, "Level of detail"): the GPU glue
// passes dFdx(uv), dFdy(uv); the CPU renderer passes the same differences between neighbouring
// pixel centres, so both choose the same level.
float footprint_lod(vec2 texture_size, vec2 duv_dx, vec2 duv_dy) {
    float rho = max(length(duv_dx * texture_size), length(duv_dy * texture_size));
    return rho > 0.0f ? log2(rho) : 0.0f;
}
