// The two mip levels of a pixel (docs/conventions.md, "Level of detail"), each chosen once per
// pixel, outside any loop, from its uv footprint: duv_dx, duv_dy, the derivatives of uv across
// the pixel. The GPU glue passes dFdxFine(uv), dFdyFine(uv); the CPU renderer the same
// differences between neighbouring pixel centres, so both choose the same levels.

// A length in texels as a mip level: log2, at least 0 (a footprint under a texel reads level
// 0, as textureLod does for any level <= 0), and 0 for 0 or NaN (the comparison is false).
float texels_to_level(float texels) {
    return texels > 1.0f ? log2(texels) : 0.0f;
}

// Shading's level: GL 4.5 eq. 8.3-8.6 (isotropic), rho = max(|d(uv * size)/dx|,
// |d(uv * size)/dy|), lambda = log2(rho): what a GPU's implicit texture() would pick.
float footprint_lod(vec2 texture_size, vec2 duv_dx, vec2 duv_dy) {
    float rho = max(length(duv_dx * texture_size), length(duv_dy * texture_size));
    return rho > 0.0f ? log2(rho) : 0.0f;
}

// The minor semi-axis of the footprint ellipse, in texels: the image of the unit pixel disc
// under J = [a b] (a, b the derivatives in texels per pixel) has semi-axes the singular values
// s1 >= s2 of J, with s1^2 + s2^2 = |a|^2 + |b|^2 and s1 * s2 = |det J|. Unlike
// min(|a|, |b|) this does not depend on how the footprint lies on the pixel grid (a 2:1
// footprint at 45 degrees has |a| = |b| = 1.58 s2). s2 = |det J| / s1, with s1 from the ratio
// r = |det J| / (s1^2 + s2^2) in [0, 1/2], so nothing is squared twice or cancels.
float footprint_minor_axis(vec2 a, vec2 b) {
    float sum = dot(a, a) + dot(b, b);
    if (!(sum > 0.0f)) {
        return 0.0f;
    }
    float r = abs(a.x * b.y - a.y * b.x) / sum;
    float major = sqrt(0.5f * sum * (1.0f + sqrt(max(1.0f - 4.0f * r * r, 0.0f))));
    return r * sum / major;
}

// The uv vector of one step of the technique's search along the view ray: the full depth
// offset (the ray's whole path through the shell) over layer_count layers for a layered march
// (steep, pom; in a curved shell the path is its stay there, shell_march_steps's F L), or the
// whole offset for a technique that may land anywhere on it at once (parallax,
// parallax-limited, parallax-slope). p.shape_ts must be the pixel's.
vec2 search_step_uv(vec3 view_ts, TechniqueParams p, bool layered) {
    vec3 v = safe_view(view_ts);
    vec2 offset = full_depth_offset(v, p.depth_scale);
    return layered ? offset * shell_ray_length(shell_bend(v, p)) / float(layer_count(v, p))
                   : offset;
}

// The level of the technique's height fetches, by p.height_lod_policy:
//   HEIGHT_LOD_LEVEL0  0
//   HEIGHT_LOD_MINOR   log2(s2), s2 the footprint ellipse's minor semi-axis in texels
//   HEIGHT_LOD_STEP    log2(|search step| in texels): the coarsest level at which no step is
//                      longer than one of its texels (PlayCanvas's explicit-level POM)
//   HEIGHT_LOD_MAJOR   footprint_lod: shading's level, the footprint's longer axis
// each at least 0. `layered`: the technique marches in layer_count layers (TECHNIQUE_LAYERED).
float pixel_height_lod(vec2 texture_size, vec2 duv_dx, vec2 duv_dy, vec3 view_ts,
                       TechniqueParams p, bool layered) {
    if (p.height_lod_policy == HEIGHT_LOD_LEVEL0) {
        return 0.0f;
    }
    if (p.height_lod_policy == HEIGHT_LOD_MINOR) {
        return texels_to_level(footprint_minor_axis(duv_dx * texture_size, duv_dy * texture_size));
    }
    if (p.height_lod_policy == HEIGHT_LOD_STEP) {
        return texels_to_level(length(search_step_uv(view_ts, p, layered) * texture_size));
    }
    return max(footprint_lod(texture_size, duv_dx, duv_dy), 0.0f);
}
