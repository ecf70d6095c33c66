#include "core/mesh.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/mesh_import.hpp"
#include "core/mesh_parts.hpp"
#include "core/mesh_shapes.hpp"

namespace parallax {
namespace mesh_detail {

Vertex make_vertex(const SurfacePoint& p) {
    Vertex v;
    v.position = p.position;
    v.normal = p.normal;
    v.tangent = glm::normalize(p.u_direction - p.normal * glm::dot(p.normal, p.u_direction));
    v.bitangent_sign =
        glm::dot(glm::cross(v.normal, v.tangent), p.v_direction) < 0.0f ? -1.0f : 1.0f;
    v.uv = p.uv;
    v.k1 = p.k_u;
    v.k2 = p.k_v;
    v.principal_dir1 = v.tangent;
    v.uv_scale = std::sqrt(p.u_length * p.v_length);
    return v;
}

}  // namespace mesh_detail

std::vector<std::string> mesh_names() {
    return {"plane", "cube", "sphere", "cylinder", "torus"};
}

namespace {

Mesh make_shape(const std::string& shape, int segments) {
    if (is_mesh_file(shape)) {
        return import_mesh(shape);
    } else if (shape == "plane") {
        return mesh_detail::make_plane();
    } else if (shape == "cube") {
        return mesh_detail::make_cube();
    } else if (shape == "sphere") {
        return mesh_detail::make_sphere(segments);
    } else if (shape == "cylinder") {
        return mesh_detail::make_cylinder(segments);
    }
    return mesh_detail::make_torus(segments);  // parse_mesh_parts knows no other name
}

// Appends `shape` scaled and moved as `part` says, its vertices marked with `index`. A uniform
// scale S keeps directions, divides curvatures by S and multiplies lengths per uv unit by S.
void append_part(Mesh& mesh, const Mesh& shape, const MeshPart& part, int index) {
    const unsigned base = unsigned(mesh.vertices.size());
    for (Vertex v : shape.vertices) {
        v.position = v.position * part.scale + part.offset;
        v.k1 /= part.scale;
        v.k2 /= part.scale;
        v.uv_scale *= part.scale;
        v.part = index;
        mesh.vertices.push_back(v);
    }
    for (const glm::uvec3& t : shape.triangles) {
        mesh.triangles.push_back(t + glm::uvec3(base));
    }
}

}  // namespace

Mesh make_mesh(std::string_view name, const MeshOptions& options) {
    if (options.segments < kMinSegments || options.segments > kMaxSegments) {
        throw Error("--segments: expected a whole number in [" + std::to_string(kMinSegments) +
                    ", " + std::to_string(kMaxSegments) + "], got " +
                    std::to_string(options.segments));
    }
    const std::vector<MeshPart> parts = parse_mesh_parts(name);
    Mesh mesh;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        append_part(mesh, make_shape(parts[i].shape, options.segments), parts[i], int(i));
    }
    mesh.name = std::string(name);
    return mesh;
}

glm::vec3 tangent_shape_operator(const Vertex& v) {
    const glm::vec3 bitangent = v.bitangent_sign * glm::cross(v.normal, v.tangent);
    const glm::vec2 d1(glm::dot(v.principal_dir1, v.tangent),
                       glm::dot(v.principal_dir1, bitangent));
    const glm::vec3 dir2 = glm::cross(v.normal, v.principal_dir1);
    const glm::vec2 d2(glm::dot(dir2, v.tangent), glm::dot(dir2, bitangent));
    const glm::vec3 ii = v.k1 * glm::vec3(d1.x * d1.x, d1.x * d1.y, d1.y * d1.y) +
                         v.k2 * glm::vec3(d2.x * d2.x, d2.x * d2.y, d2.y * d2.y);
    return ii * v.uv_scale;
}

}  // namespace parallax
