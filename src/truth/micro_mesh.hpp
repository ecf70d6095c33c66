// The displaced micro-mesh of truth (docs/truth.md). Every base triangle of the scene's mesh,
// in world space, is cut into micro-triangles fine enough that every micro-edge spans at most
// 1 / vertices_per_texel level-0 texel along u and along v, and each micro-vertex is moved along
// its unit interpolated normal by -(1 - D(uv)) * depth_scale * uv_scale world units, D the
// bilinear level-0 height the techniques sample.
//
// Tessellation: each base edge gets its own points (from its uv alone, so both triangles sharing
// it agree): its ends and where it crosses the texel grid (multiples of 1 / ceil(vertices_per_
// texel) texel) along its major axis, computed from the canonically first endpoint, so both
// produce them bit for bit: no cracks. Inside, a triangle is cut into
// rows parallel to its edge with the fewest segments (the rows' end points are the other two
// edges' points; each row has as many segments as its texel extent needs, its inner points on
// the texel grid where the three edges' counts differ), and each strip between two rows is
// zipped into triangles. On a triangle whose three counts are equal (the
// plane's, the sphere's) that is the regular barycentric grid of n x n sub-triangles; on a long
// thin one (the cylinder's side) it needs far fewer than n^2.
//
// Only positions, indices and each micro-vertex's base barycentrics are stored; a hit's base
// frame and uv are blended from the base triangle at the hit's base barycentrics, as the
// rasterizer blends the coarse triangle.
#pragma once

#include <cstdint>
#include <vector>

#include "core/scene.hpp"
#include "cpu/screen_triangle.hpp"
#include "truth/truth_renderer.hpp"

namespace parallax {

// More micro-triangles than this is refused (parallax::Error): with Embree's BVH a
// micro-triangle costs about 80-100 bytes, so this is 8-10 GB.
inline constexpr std::int64_t kMaxMicroTriangles = 100'000'000;

struct MicroMesh {
    std::vector<Varyings> base_vertices;     // world space, after the uv transform
    std::vector<glm::uvec3> base_triangles;  // as scene.mesh.triangles
    // Micro-triangles of base triangle t are [first_triangle[t], first_triangle[t + 1]).
    std::vector<std::int64_t> first_triangle;
    // xyz per micro-vertex, world units, plus one float of padding: Embree reads vertices with
    // 16-byte loads, so the last one needs 4 readable bytes after it.
    std::vector<float> positions;
    // Per micro-vertex, the weights of its base triangle's corners 1 and 2 (corner 0 has the
    // rest): where on the base triangle it was made.
    std::vector<float> base_weights;
    std::vector<std::uint32_t> indices;  // 3 per micro-triangle, counter-clockwise like the base
    // After the faces' micro-triangles, the crease walls' (crease_walls.hpp): per wall triangle,
    // the base triangle each of its corners was made on.
    std::vector<glm::uvec3> wall_owners;

    std::int64_t vertex_count() const { return std::int64_t(positions.size() / 3); }
    std::int64_t triangle_count() const { return std::int64_t(indices.size() / 3); }
    std::int64_t face_triangle_count() const { return first_triangle.back(); }
    std::int64_t memory_bytes() const;

    // The base triangle that face micro-triangle `primitive` (Embree's primID) belongs to.
    std::size_t base_triangle(std::uint32_t primitive) const;
    // Where on the base mesh a point of micro-triangle `primitive` with Embree's barycentrics
    // (u, v) (weights 1 - u - v, u, v on its corners) was made: its base triangle and the
    // weights on that triangle's corners. A wall point belongs to the face whose corners weigh
    // most there: a wall shows the texel of the nearer displaced edge.
    struct BasePoint {
        std::size_t triangle;
        glm::vec3 weights;
    };
    BasePoint base_point(std::uint32_t primitive, float u, float v) const;
    // The base triangle's varyings at `p`, blended like the rasterizer blends the coarse
    // triangle: linear in the base barycentrics, not renormalised.
    Varyings base_varyings(const BasePoint& p) const;
};

// The scene's mesh in world space, per vertex: the rasterizer's vertex-stage formulas
// (src/cpu/coarse_surface.cpp, transform_mesh), without the projection.
std::vector<Varyings> world_vertices(const Scene& scene);

// Segments of a base edge from uv_p to uv_q: one more than the grid values, multiples of
// 1 / ceil(vertices_per_texel) level-0 texel (corners on the integers), strictly between its
// ends along the axis it runs furthest on (u on a tie), none within 1e-3 of a step of an end.
// Symmetric in p and q.
int edge_segments(glm::vec2 uv_p, glm::vec2 uv_q, glm::ivec2 texture_size,
                  float vertices_per_texel);

// The faces' micro-triangles, then the walls that close the shell at creases
// (crease_walls.hpp). Throws parallax::Error for vertices_per_texel outside [1, 1e4] or a mesh
// over kMaxMicroTriangles (before allocating it).
MicroMesh build_micro_mesh(const Scene& scene, const TruthOptions& options);

}  // namespace parallax
