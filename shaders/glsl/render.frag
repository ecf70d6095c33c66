// GPU glue (GLSL only): the fragment stage of the CPU renderer (src/cpu/coarse_surface.cpp's
// fragment setup + src/cpu/cpu_renderer.cpp's shade_pixel), calling the shared technique
// TECHNIQUE_FUNCTION (defined by the host, src/gpu/gpu_renderer.cpp) and the shared shading.
// With TECHNIQUE_VDM defined it calls trace_vdm with the table's textures instead, discards
// where the view ray misses the surface, and runs VDM's shadow test when u_vdm_shadows is set.
// TECHNIQUE_LAYERED (from the registry's height_search) says the technique marches in layers,
// which the `step` height level of detail divides the ray by.
layout(binding = 0) uniform sampler2D u_material;
#ifdef TECHNIQUE_VDM
layout(binding = 1) uniform sampler2DArray u_vdm_weights;
layout(binding = 2) uniform sampler2DArray u_vdm_functions;
layout(binding = 3) uniform sampler2DArray u_vdm_silhouette;
uniform VdmParams u_vdm;
uniform bool u_vdm_shadows;
#endif

uniform vec3 u_eye;
uniform TechniqueParams u_params;  // lod and height_lod are set per fragment
uniform ShadingInputs u_shading;   // view_ts, light_ts and light_radiance are set per fragment
uniform LightParams u_light;

in vec3 v_world;
in vec3 v_normal;
in vec3 v_tangent;
in float v_bitangent_sign;
in vec2 v_uv;
in float v_uv_scale;
in vec3 v_shape;

layout(location = 0) out vec4 o_color;  // linear RGB, 1
layout(location = 1) out vec4 o_aov0;   // u, v, depth, mask
layout(location = 2) out vec4 o_aov1;   // fetches, shadow, 0, 0

void main() {
    // The footprint first, outside any branch: fine derivatives within the 2x2 quad, which
    // the CPU renderer reproduces (docs/conventions.md, "Level of detail").
    vec2 duv_dx = dFdxFine(v_uv);
    vec2 duv_dy = dFdyFine(v_uv);

    vec3 n = normalize(v_normal);
    vec3 t = normalize(v_tangent - n * dot(n, v_tangent));
    vec3 b = (v_bitangent_sign < 0.0f ? -1.0f : 1.0f) * cross(n, t);
    vec3 to_eye = u_eye - v_world;
    float eye_distance = length(to_eye);
    to_eye /= eye_distance;
    vec3 view_ts = vec3(dot(to_eye, t), dot(to_eye, b), dot(to_eye, n));

    // Both levels once per pixel, before the search (docs/conventions.md, "Level of detail").
    TechniqueParams p = u_params;
    vec2 texture_size = vec2(textureSize(u_material, 0));
    p.lod = footprint_lod(texture_size, duv_dx, duv_dy);
#ifdef TECHNIQUE_LAYERED
    p.height_lod = pixel_height_lod(texture_size, duv_dx, duv_dy, view_ts, p, true);
#else
    p.height_lod = pixel_height_lod(texture_size, duv_dx, duv_dy, view_ts, p, false);
#endif
#ifdef TECHNIQUE_VDM
    TraceResult hit = trace_vdm(u_vdm_weights, u_vdm_functions, u_vdm_silhouette, v_uv, view_ts,
                                v_shape, p, u_vdm);
    if (!hit.hit) {
        discard;  // outside the silhouette: the depth test keeps whatever lies behind
    }
#else
    TraceResult hit = TECHNIQUE_FUNCTION(u_material, v_uv, view_ts, p);
#endif

    float below = (1.0f - hit.height) * p.depth_scale * v_uv_scale / max(view_ts.z, MIN_VIEW_COSINE);
    vec3 seen = v_world - to_eye * below;
    vec3 to_light = light_direction(u_light, seen);

    ShadingInputs s = u_shading;
    s.view_ts = view_ts;
    s.light_ts = vec3(dot(to_light, t), dot(to_light, b), dot(to_light, n));
    s.light_radiance = light_radiance(u_light, seen);
    float shadow = 0.0f;
#ifdef TECHNIQUE_VDM
    if (u_vdm_shadows) {
        bool shadowed = vdm_in_shadow(u_vdm_weights, u_vdm_functions, u_vdm_silhouette, hit.uv,
                                      hit.height, s.light_ts, v_shape, p, u_vdm, hit.fetches);
        s.light_visibility = shadowed ? 0.0f : 1.0f;
        shadow = shadowed ? 1.0f : 0.0f;
    }
#endif
    int shading_fetches = 0;
    vec3 color = shade_blinn_phong(u_material, hit.uv, p.lod, s, shading_fetches);

    o_color = vec4(color, 1.0f);
    o_aov0 = vec4(hit.uv, eye_distance + below, 1.0f);
    o_aov1 = vec4(float(hit.fetches), shadow, float(shading_fetches), 0.0f);
}
