#include "core/mesh_export.hpp"

#include <fmt/format.h>

namespace parallax {

std::string mesh_to_obj(const Mesh& mesh) {
    std::string obj = fmt::format("# parallax mesh export: {}, {} vertices, {} triangles\n",
                                  mesh.name, mesh.vertices.size(), mesh.triangles.size());
    for (const Vertex& v : mesh.vertices) {
        const glm::vec3 p = glm::vec3(mesh.model * glm::vec4(v.position, 1.0f));
        obj += fmt::format("v {:.9g} {:.9g} {:.9g}\nvt {:.9g} {:.9g}\nvn {:.9g} {:.9g} {:.9g}\n",
                           p.x, p.y, p.z, v.uv.x, v.uv.y, v.normal.x, v.normal.y, v.normal.z);
    }
    for (const glm::uvec3& t : mesh.triangles) {
        obj += fmt::format("f {0}/{0}/{0} {1}/{1}/{1} {2}/{2}/{2}\n", t.x + 1, t.y + 1, t.z + 1);
    }
    return obj;
}

}  // namespace parallax
