// Blinn-Phong shading at the seen texel, shared by every technique and by truth, so two
// renderings differ only where their hit uv differs (DESIGN.md, "Data flow").

// The bump normal in uv space: the normal map's (one fetch, at the footprint's level in its own
// texels: it may be another size than the material) or the heights' gradient's (four).
vec3 detail_normal(sampler2D material, sampler2D normal_map, vec2 uv, float lod, ShadingInputs s,
                   INOUT(int) fetches) {
    if (s.normal_mapped) {
        fetches += 1;
        float texels = float(textureSize(normal_map, 0).x) / float(textureSize(material, 0).x);
        vec3 n = vec3(textureLod(normal_map, uv, lod + log2(texels)));
        // Opposite normals filtered together may cancel: then the coarse normal.
        return dot(n, n) > 1e-12f ? normalize(n) : vec3(0.0f, 0.0f, 1.0f);
    }
    return height_field_normal(height_gradient(material, uv, lod, fetches), s.depth_scale);
}

vec3 shade_blinn_phong(sampler2D material, sampler2D normal_map, vec2 uv, float lod,
                       ShadingInputs s, INOUT(int) fetches) {
    fetches += 1;
    vec3 albedo = vec3(textureLod(material, uv, lod));
    vec3 n = vec3(0.0f, 0.0f, 1.0f);
    if (s.bump) {
        // Uv space's normal (src/core/uv_tiling.hpp); shading is the tangent frame's.
        n = true_normal(detail_normal(material, normal_map, uv, lod, s, fetches), s.uv_aspect);
    }
    // The coarse surface hides a light below its own horizon; the soft edge over the last ~6
    // degrees avoids a hard terminator where bumps would otherwise catch grazing light.
    float horizon = clamp(s.light_ts.z * 10.0f, 0.0f, 1.0f);
    float n_dot_l = max(dot(n, s.light_ts), 0.0f);
    // The half vector is undefined where the light is exactly opposite the view (their sum is
    // zero: normalize would give NaN); there the specular term is 0.
    vec3 h = s.light_ts + s.view_ts;
    float spec = n_dot_l > 0.0f && dot(h, h) > 0.0f
                     ? s.specular * pow(max(dot(n, normalize(h)), 0.0f), s.shininess)
                     : 0.0f;
    return s.ambient * albedo +
           (horizon * s.light_visibility) * s.light_radiance * (albedo * n_dot_l + vec3(spec));
}
