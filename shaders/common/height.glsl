// Height-map access. The material texture holds albedo in RGB and the height D in A (the
// notes' storage convention); every fetch is counted.

float height_at(sampler2D material, vec2 uv, float lod, INOUT(int) fetches) {
    fetches += 1;
    return textureLod(material, uv, lod).a;
}

// The width of one texel at mip level `lod`, in uv units, per axis.
vec2 texel_size_at(sampler2D material, float lod) {
    return exp2(max(lod, 0.0f)) / vec2(textureSize(material, 0));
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
