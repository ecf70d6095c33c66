#include "truth/crease_walls.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "truth/micro_mesh.hpp"

namespace parallax {
namespace {

using Position = std::array<float, 3>;

Position base_position(const MicroMesh& m, std::uint32_t base_vertex) {
    const glm::vec3& p = m.base_vertices[base_vertex].world_position;
    return {p.x, p.y, p.z};
}

Position micro_position(const MicroMesh& m, std::uint32_t vertex) {
    const float* p = &m.positions[3 * std::size_t(vertex)];
    return {p[0], p[1], p[2]};
}

// A base edge as found on one triangle, oriented from its lesser end position to its greater
// one, so the two triangles' copies of a geometric edge read the same way.
struct OrientedEdge {
    std::uint32_t triangle;
    std::uint32_t from;  // base vertex at the lesser position
    std::uint32_t to;
    std::vector<std::uint32_t> vertices;  // micro-vertices from `from` to `to`
};

void emit(MicroMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, glm::uvec3 owners) {
    m.indices.insert(m.indices.end(), {a, b, c});
    m.wall_owners.push_back(owners);
}

// The strip between two displaced copies of one edge, zipped by their parameter along it as the
// tessellator zips two rows (micro_mesh.cpp, build_row).
void add_wall(MicroMesh& m, const OrientedEdge& p, const OrientedEdge& q) {
    if (std::equal(p.vertices.begin(), p.vertices.end(), q.vertices.begin(), q.vertices.end(),
                   [&](std::uint32_t a, std::uint32_t b) {
                       return micro_position(m, a) == micro_position(m, b);
                   })) {
        return;  // the copies coincide: nothing opens here
    }
    const std::int64_t n_p = std::int64_t(p.vertices.size()) - 1;
    const std::int64_t n_q = std::int64_t(q.vertices.size()) - 1;
    std::int64_t i = 0;
    std::int64_t j = 0;
    while (i < n_p || j < n_q) {
        if (j == n_q || (i < n_p && (i + 1) * n_q < (j + 1) * n_p)) {
            emit(m, p.vertices[i], q.vertices[j], p.vertices[i + 1],
                 {p.triangle, q.triangle, p.triangle});
            ++i;
        } else {
            emit(m, p.vertices[i], q.vertices[j], q.vertices[j + 1],
                 {p.triangle, q.triangle, q.triangle});
            ++j;
        }
    }
}

// One displaced copy of a base corner: the micro-vertex there and its triangle.
struct CornerCopy {
    std::uint32_t vertex;
    std::uint32_t triangle;
};

// Where three or more faces meet at a corner, their walls leave a hole between the faces'
// displaced corners: a fan closes it, its points in angular order around their centre.
void add_corner_cap(MicroMesh& m, std::vector<CornerCopy> copies) {
    std::vector<CornerCopy> distinct;
    for (const CornerCopy& c : copies) {
        if (std::none_of(distinct.begin(), distinct.end(), [&](const CornerCopy& d) {
                return micro_position(m, d.vertex) == micro_position(m, c.vertex);
            })) {
            distinct.push_back(c);
        }
    }
    if (distinct.size() < 3) {
        return;
    }
    const auto point = [&](const CornerCopy& c) {
        const Position p = micro_position(m, c.vertex);
        return glm::dvec3(p[0], p[1], p[2]);
    };
    glm::dvec3 centre(0.0);
    for (const CornerCopy& c : distinct) {
        centre += point(c) / double(distinct.size());
    }
    // The fan's plane: its normal from the first two spokes (Newell's method would do for a
    // flat fan; three points, the only case on the built-in meshes, are flat anyway).
    const glm::dvec3 e0 = point(distinct[0]) - centre;
    glm::dvec3 normal(0.0);
    for (std::size_t k = 1; k < distinct.size() && glm::length(normal) == 0.0; ++k) {
        normal = glm::cross(e0, point(distinct[k]) - centre);
    }
    if (glm::length(normal) == 0.0) {
        return;  // collinear: no hole
    }
    const glm::dvec3 e1 = glm::cross(glm::normalize(normal), e0);
    const auto angle = [&](const CornerCopy& c) {
        const glm::dvec3 d = point(c) - centre;
        return std::atan2(glm::dot(d, e1), glm::dot(d, e0));
    };
    std::sort(distinct.begin(), distinct.end(),
              [&](const CornerCopy& a, const CornerCopy& b) { return angle(a) < angle(b); });
    for (std::size_t k = 1; k + 1 < distinct.size(); ++k) {
        emit(m, distinct[0].vertex, distinct[k].vertex, distinct[k + 1].vertex,
             {distinct[0].triangle, distinct[k].triangle, distinct[k + 1].triangle});
    }
}

}  // namespace

void add_crease_walls(MicroMesh& m, const std::vector<BaseEdgeVertices>& edges) {
    std::map<std::array<Position, 2>, std::vector<OrientedEdge>> by_position;
    std::map<Position, std::vector<CornerCopy>> corners;
    for (std::uint32_t t = 0; t < m.base_triangles.size(); ++t) {
        for (int e = 0; e < 3; ++e) {
            const std::uint32_t a = m.base_triangles[t][e];
            const std::uint32_t b = m.base_triangles[t][(e + 1) % 3];
            OrientedEdge edge{t, a, b, edges[t][e]};
            if (base_position(m, b) < base_position(m, a)) {
                std::swap(edge.from, edge.to);
                std::reverse(edge.vertices.begin(), edge.vertices.end());
            }
            corners[base_position(m, a)].push_back({edges[t][e].front(), t});
            by_position[{base_position(m, edge.from), base_position(m, edge.to)}].push_back(
                std::move(edge));
        }
    }
    for (const auto& [position, copies] : by_position) {
        // Copies that share their base vertices are one smooth edge, built crack-free by the
        // tessellator; the others are creases (or seams, which add_wall skips).
        for (std::size_t i = 0; i < copies.size(); ++i) {
            for (std::size_t j = i + 1; j < copies.size(); ++j) {
                if (copies[i].from != copies[j].from || copies[i].to != copies[j].to) {
                    add_wall(m, copies[i], copies[j]);
                }
            }
        }
    }
    for (const auto& [position, copies] : corners) {
        add_corner_cap(m, copies);
    }
}

}  // namespace parallax
