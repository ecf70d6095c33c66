// GPU glue (GLSL only): the fragment stage's inputs from GL's varyings, the shared fragment
// pipeline (shaders/common/fragment.glsl's shade_fragment), and its outputs. The host's defines
// (src/core/shader_sources.cpp, technique_defines) name the one technique this program runs.
// Every kind of baked data is one member of u_baked; the renderer binds those the technique
// reads.
layout(binding = 0) uniform sampler2D u_material;
// The material's normal map (flat without one: u_shading.normal_mapped says whether it is read);
// unit 9, after the baked data's (src/core/data_kinds.cpp).
layout(binding = 9) uniform sampler2D u_normal_map;
uniform BakedData u_baked;

uniform vec3 u_eye;
uniform TechniqueParams u_params;  // lod, height_lod and shape_ts are set per fragment
uniform ShadingInputs u_shading;   // view_ts, light_ts and light_radiance are set per fragment
uniform LightParams u_light;
uniform bool u_shadows;            // run the technique's shadow method
uniform mat4 u_view_projection;    // render.vert's, for the seen point's window depth

in vec3 v_world;
in vec3 v_normal;
in vec3 v_tangent;
in float v_bitangent_sign;
in vec2 v_uv;
in float v_uv_scale;
in vec3 v_shape;
flat in int v_part;

layout(location = 0) out vec4 o_color;  // linear RGB, 1
layout(location = 1) out vec4 o_aov0;   // u, v, depth, mask
layout(location = 2) out vec4 o_aov1;   // fetches, shadow, shading fetches, part

void main() {
    SurfacePoint f;
    // The footprint first, outside any branch: fine derivatives within the 2x2 quad, which
    // the CPU renderer reproduces (docs/conventions.md, "Level of detail").
#ifdef NO_FINE_DERIVATIVES
    // GLSL ES 3.00 (WebGL2) has no fine derivatives: the quad's coarse ones, which differ from
    // the CPU's in the quad's second row and column (an exported shader's choice, docs/
    // integration.md; parallax's own programs never define this).
    f.duv_dx = dFdx(v_uv);
    f.duv_dy = dFdy(v_uv);
#else
    f.duv_dx = dFdxFine(v_uv);
    f.duv_dy = dFdyFine(v_uv);
#endif
    f.normal = normalize(v_normal);
    f.tangent = normalize(v_tangent - f.normal * dot(f.normal, v_tangent));
    f.bitangent = (v_bitangent_sign < 0.0f ? -1.0f : 1.0f) * cross(f.normal, f.tangent);
    f.position = v_world;
    vec3 to_eye = u_eye - v_world;
    f.eye_distance = length(to_eye);
    f.to_eye = to_eye / f.eye_distance;
    f.uv = v_uv;
    f.uv_scale = v_uv_scale;
    f.shape_ts = v_shape;

    FragmentResult r =
        shade_fragment(u_material, u_normal_map, u_baked, f, u_params, u_shading, u_light,
                       u_shadows);
    if (!r.covered) {
        discard;  // outside the silhouette: the depth test keeps whatever lies behind
    }
#ifdef PIXEL_DEPTH_OFFSET
    // The depth test sees the seen point, r.depth from the eye along the pixel's ray, not the
    // coarse surface: window depth in GL's default range [0, 1] (src/cpu/cpu_renderer.cpp
    // compares the same points by eye distance). Writing it turns off the early depth test.
    vec4 seen_clip = u_view_projection * vec4(u_eye - f.to_eye * r.depth, 1.0f);
    gl_FragDepth = 0.5f * seen_clip.z / seen_clip.w + 0.5f;
#endif
    o_color = vec4(r.color, 1.0f);
    o_aov0 = vec4(r.uv, r.depth, 1.0f);
    o_aov1 = vec4(float(r.fetches), r.shadow, float(r.shading_fetches), float(v_part));
}
