// The coarse meshes techniques are drawn on: built-in analytic shapes with exact tangent frames,
// principal curvatures and texel scale per vertex (docs/meshes.md gives every formula).
// Object space is right-handed, +y up; triangles are counter-clockwise seen from outside.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/glm_config.hpp"

namespace parallax {

struct Vertex {
    glm::vec3 position;           // object space
    glm::vec3 normal;             // unit, outward
    glm::vec3 tangent;            // unit, along +u, orthogonal to normal
    float bitangent_sign = 1.0f;  // +1 or -1: B = sign * cross(N, T) points along +v
    glm::vec2 uv;  // after the mesh's default tiling; may exceed [0, 1] (repeat wrap)
    // Principal curvatures in 1/object units; positive = convex (the surface bends away from its
    // normal, as a sphere with outward normals: k = +1/r). k1 is the curvature along
    // principal_dir1 (on the built-in shapes the u direction, so not necessarily the larger).
    float k1 = 0.0f, k2 = 0.0f;
    glm::vec3
        principal_dir1;     // unit tangent direction of k1; k2's is cross(normal, principal_dir1)
    float uv_scale = 0.0f;  // object-space length of one uv unit here: sqrt(|dP/du| * |dP/dv|)
    int part = 0;  // which placed shape of the mesh's name it belongs to, from 0 (mesh_parts.hpp)
};

struct Mesh {
    std::string name;
    std::vector<Vertex> vertices;
    std::vector<glm::uvec3> triangles;  // indices into vertices, counter-clockwise from outside
    glm::mat4 model{1.0f};              // object to world
};

// Segment limits: below 3 no shape closes; above 4096 a mesh has tens of millions of triangles.
inline constexpr int kMinSegments = 3;
inline constexpr int kMaxSegments = 4096;

struct MeshOptions {
    // Tessellation around the longest curved direction; other curved directions get segments in
    // proportion to their length (so quads are about square); straight directions get one.
    int segments = 64;
};

// A built-in shape ("sphere"), or several placed and joined into one mesh
// ("plane+sphere@0:0:0:0.5", core/mesh_parts.hpp), each vertex marked with its part. Throws
// Error listing the valid names for an unknown name (parse_mesh_parts' errors), and naming
// --segments when options.segments is outside [kMinSegments, kMaxSegments].
Mesh make_mesh(std::string_view name, const MeshOptions& options = {});

// The built-in shapes.
std::vector<std::string> mesh_names();

// The shape operator (second fundamental form) at `v` in its tangent frame (T, B = sign N x T),
// per uv unit of the mesh's own uv: (xx, xy, yy) = uv_scale * (k1 d1 d1^T + k2 d2 d2^T), d1 the
// principal direction 1 and d2 = N x d1 in (T, B) coordinates. The normal curvature along a
// unit tangent-space direction w is w^T II w (Euler's formula for any frame), convex positive;
// it is what the VDM table is indexed by (src/bake/vdm_table.hpp). A uv transform that tiles
// the texture n times divides it by n (renderers apply that).
glm::vec3 tangent_shape_operator(const Vertex& v);  // plane, cube, sphere, cylinder, torus

}  // namespace parallax
