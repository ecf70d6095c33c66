// Internal to the mesh module: the analytic surface sample every built-in shape is made of, and
// the shape builders make_mesh dispatches to. Not for use outside src/core/mesh*.cpp.
#pragma once

#include "core/mesh.hpp"

namespace parallax::mesh_detail {

// One point of a shape's analytic parameterization P(u, v).
struct SurfacePoint {
    glm::vec3 position;
    glm::vec3 normal;       // unit, outward
    glm::vec3 u_direction;  // unit direction of dP/du; its limit where dP/du vanishes (a pole)
    glm::vec3 v_direction;  // unit direction of dP/dv
    float u_length = 0.0f;  // |dP/du|, object units per uv unit
    float v_length = 0.0f;  // |dP/dv|
    glm::vec2 uv;
    // Normal curvatures along u and v, convex positive. Every built-in shape's parameter lines
    // are lines of curvature, so these are the principal curvatures.
    float k_u = 0.0f;
    float k_v = 0.0f;
};

// T = u_direction Gram-Schmidt orthogonalized against N; the sign makes sign * (N x T) point
// along +v; k1 = k_u along T.
Vertex make_vertex(const SurfacePoint& p);

// Appends a (columns + 1) x (rows + 1) vertex grid, sample(i, j) giving the point of column i,
// row j; the last column is a separate copy of the first on closed shapes, so uv stays continuous
// across every triangle. Quads become two triangles, counter-clockwise from outside when
// (dP/du x dP/dv) points outward. Returns the index of vertex (0, 0).
template <class Sample>
unsigned add_grid(Mesh& mesh, int columns, int rows, Sample sample) {
    const unsigned base = unsigned(mesh.vertices.size());
    for (int j = 0; j <= rows; ++j) {
        for (int i = 0; i <= columns; ++i) {
            mesh.vertices.push_back(make_vertex(sample(i, j)));
        }
    }
    const auto index = [&](int i, int j) { return base + unsigned(j * (columns + 1) + i); };
    for (int j = 0; j < rows; ++j) {
        for (int i = 0; i < columns; ++i) {
            mesh.triangles.emplace_back(index(i, j), index(i + 1, j), index(i + 1, j + 1));
            mesh.triangles.emplace_back(index(i, j), index(i + 1, j + 1), index(i, j + 1));
        }
    }
    return base;
}

Mesh make_plane();
Mesh make_cube();
Mesh make_sphere(int segments);
Mesh make_cylinder(int segments);
Mesh make_torus(int segments);

}  // namespace parallax::mesh_detail
