// Blinn-Phong shading at the seen texel, shared by every technique and by truth, so two
// renderings differ only where their hit uv differs (DESIGN.md, "Data flow").

vec3 shade_blinn_phong(sampler2D material, vec2 uv, float lod, ShadingInputs s,
                       INOUT(int) fetches) {
    fetches += 1;
    vec3 albedo = vec3(textureLod(material, uv, lod));
    vec3 n = vec3(0.0f, 0.0f, 1.0f);
    if (s.bump) {
        // The height field's normal is uv space's (src/core/uv_tiling.hpp); shading is the
        // tangent frame's.
        n = true_normal(height_field_normal(height_gradient(material, uv, lod, fetches),
                                            s.depth_scale),
                        s.uv_aspect);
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
