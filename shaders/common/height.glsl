// Height-map access. The material texture holds albedo in RGB and the height D in A (the
// notes' storage convention); every fetch is counted.

float height_at(sampler2D material, vec2 uv, float lod, INOUT(int) fetches) {
    fetches += 1;
    return textureLod(material, uv, lod).a;
}

// The width of one texel at mip level `lod`, in uv units, per axis. The level is kept in the
// chain as textureLod keeps it: at most the last (1x1) level, and level 0 for lod <= 0 or NaN
// (the comparison is false for NaN), so the width is never NaN and never far beyond the texture.
vec2 texel_size_at(sampler2D material, float lod) {
    vec2 size = vec2(textureSize(material, 0));
    float level = lod > 0.0f ? min(lod, log2(max(size.x, size.y))) : 0.0f;
    return exp2(level) / size;
}

// (dD/du, dD/dv) by central differences one texel either side at the fetch's mip level: exact
// for a bilinear field that is planar over those texels. 4 fetches.
vec2 height_gradient(sampler2D material, vec2 uv, float lod, INOUT(int) fetches) {
    vec2 h = texel_size_at(material, lod);
    float du = height_at(material, uv + vec2(h.x, 0.0f), lod, fetches) -
               height_at(material, uv - vec2(h.x, 0.0f), lod, fetches);
    float dv = height_at(material, uv + vec2(0.0f, h.y), lod, fetches) -
               height_at(material, uv - vec2(0.0f, h.y), lod, fetches);
    return vec2(du, dv) / (2.0f * h);
}

// Normal of the height field z = D(u,v) * depth_scale in texture space (unit, z > 0).
vec3 height_field_normal(vec2 gradient, float depth_scale) {
    return normalize(vec3(-gradient * depth_scale, 1.0f));
}
