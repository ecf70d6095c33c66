// GPU glue (GLSL only): the vertex stage of src/cpu/coarse_surface.cpp's transform_mesh.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_tangent;
layout(location = 3) in float a_bitangent_sign;
layout(location = 4) in vec2 a_uv;
layout(location = 5) in float a_uv_scale;
layout(location = 6) in vec3 a_shape;  // tangent_shape_operator (src/core/mesh.hpp)
layout(location = 7) in int a_part;    // Vertex::part: the shape of the mesh

uniform mat4 u_model;
uniform mat3 u_normal_matrix;  // inverse transpose of the model's linear part
uniform mat4 u_view_projection;
uniform mat3 u_uv_transform;
uniform float u_uv_factor;  // world length of a uv unit after the transforms, per unit before
uniform vec3 u_shape_scale;  // UvTilingTerms::shape_scale (src/core/uv_tiling.hpp)

out vec3 v_world;
out vec3 v_normal;
out vec3 v_tangent;
out float v_bitangent_sign;
out vec2 v_uv;
out float v_uv_scale;
out vec3 v_shape;
flat out int v_part;

void main() {
    vec4 world = u_model * vec4(a_position, 1.0f);
    gl_Position = u_view_projection * world;
    v_world = vec3(world);
    v_normal = u_normal_matrix * a_normal;
    v_tangent = mat3(u_model) * a_tangent;
    v_bitangent_sign = a_bitangent_sign;
    v_uv = vec2(u_uv_transform * vec3(a_uv, 1.0f));
    v_uv_scale = a_uv_scale * u_uv_factor;
    v_shape = a_shape * u_shape_scale;
    v_part = a_part;
}
