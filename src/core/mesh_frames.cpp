#include "core/mesh_frames.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "core/error.hpp"

namespace parallax {
namespace {

// Faces whose normals at a shared position differ by more than this meet at a crease: their
// edges do not enter each other's curvature fit (cos 8°).
constexpr float kCreaseCosine = 0.99f;

// The interior angle of triangle (a, b, c) at a, radians; 0 for a degenerate corner.
float corner_angle(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const glm::vec3 u = b - a;
    const glm::vec3 v = c - a;
    const float lengths = glm::length(u) * glm::length(v);
    if (!(lengths > 0.0f)) {
        return 0.0f;
    }
    return std::acos(std::clamp(glm::dot(u, v) / lengths, -1.0f, 1.0f));
}

// Each vertex's group: the vertices at exactly its position (its copies along uv seams and
// creases), numbered from 0.
std::vector<int> position_groups(const Mesh& mesh) {
    std::map<std::array<float, 3>, int> index;
    std::vector<int> group(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const glm::vec3 p = mesh.vertices[i].position;
        group[i] = index.try_emplace({p.x, p.y, p.z}, int(index.size())).first->second;
    }
    return group;
}

// Any unit vector perpendicular to unit n.
glm::vec3 perpendicular(glm::vec3 n) {
    const glm::vec3 axis = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(axis - n * glm::dot(n, axis));
}

// dP/du and dP/dv of triangle t (Mikkelsen 2008's per-face tangent and bitangent, unnormalised);
// false where its uv are degenerate.
bool uv_gradient(const Mesh& mesh, const glm::uvec3& t, glm::vec3& dp_du, glm::vec3& dp_dv) {
    const Vertex& a = mesh.vertices[t[0]];
    const Vertex& b = mesh.vertices[t[1]];
    const Vertex& c = mesh.vertices[t[2]];
    const glm::vec3 e1 = b.position - a.position;
    const glm::vec3 e2 = c.position - a.position;
    const glm::vec2 d1 = b.uv - a.uv;
    const glm::vec2 d2 = c.uv - a.uv;
    const float det = d1.x * d2.y - d2.x * d1.y;
    if (!(std::fabs(det) > 1e-12f)) {
        return false;
    }
    dp_du = (e1 * d2.y - e2 * d1.y) / det;
    dp_dv = (e2 * d1.x - e1 * d2.x) / det;
    return std::isfinite(glm::dot(dp_du, dp_du)) && std::isfinite(glm::dot(dp_dv, dp_dv));
}

void fill_normals(Mesh& mesh, const std::vector<int>& group) {
    std::vector<glm::vec3> sum(mesh.vertices.size(), glm::vec3(0.0f));
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::vec3 p[3] = {mesh.vertices[t[0]].position, mesh.vertices[t[1]].position,
                                mesh.vertices[t[2]].position};
        const glm::vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
        if (!(glm::length(n) > 0.0f)) {
            continue;
        }
        for (int k = 0; k < 3; ++k) {
            sum[std::size_t(group[t[k]])] +=
                glm::normalize(n) * corner_angle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
        }
    }
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const glm::vec3 s = sum[std::size_t(group[i])];
        mesh.vertices[i].normal = glm::length(s) > 0.0f ? glm::normalize(s) : glm::vec3(0, 1, 0);
    }
}

void fill_tangents(Mesh& mesh) {
    std::vector<glm::vec3> tangent(mesh.vertices.size(), glm::vec3(0.0f));
    std::vector<glm::vec3> bitangent(mesh.vertices.size(), glm::vec3(0.0f));
    for (const glm::uvec3& t : mesh.triangles) {
        glm::vec3 dp_du, dp_dv;
        if (!uv_gradient(mesh, t, dp_du, dp_dv) || !(glm::length(dp_du) > 0.0f) ||
            !(glm::length(dp_dv) > 0.0f)) {
            continue;
        }
        for (int k = 0; k < 3; ++k) {
            const float w =
                corner_angle(mesh.vertices[t[k]].position, mesh.vertices[t[(k + 1) % 3]].position,
                             mesh.vertices[t[(k + 2) % 3]].position);
            tangent[t[k]] += glm::normalize(dp_du) * w;
            bitangent[t[k]] += glm::normalize(dp_dv) * w;
        }
    }
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        Vertex& v = mesh.vertices[i];
        const glm::vec3 t = tangent[i] - v.normal * glm::dot(v.normal, tangent[i]);
        v.tangent = glm::length(t) > 1e-6f ? glm::normalize(t) : perpendicular(v.normal);
        v.bitangent_sign =
            glm::dot(glm::cross(v.normal, v.tangent), bitangent[i]) < 0.0f ? -1.0f : 1.0f;
    }
}

void fill_uv_scale(Mesh& mesh, const std::vector<int>& group) {
    std::vector<double> sum(mesh.vertices.size(), 0.0);
    std::vector<double> weight(mesh.vertices.size(), 0.0);
    double all_sum = 0.0;
    double all_weight = 0.0;
    for (const glm::uvec3& t : mesh.triangles) {
        glm::vec3 dp_du, dp_dv;
        if (!uv_gradient(mesh, t, dp_du, dp_dv)) {
            continue;
        }
        const glm::vec3 a = mesh.vertices[t[0]].position;
        const double area = 0.5 * glm::length(glm::cross(mesh.vertices[t[1]].position - a,
                                                         mesh.vertices[t[2]].position - a));
        const double scale = std::sqrt(double(glm::length(dp_du)) * glm::length(dp_dv));
        for (int k = 0; k < 3; ++k) {
            sum[std::size_t(group[t[k]])] += area * scale;
            weight[std::size_t(group[t[k]])] += area;
        }
        all_sum += area * scale;
        all_weight += area;
    }
    if (!(all_weight > 0.0)) {
        throw Error(
            "every triangle has degenerate texture coordinates (no uv area): a "
            "displacement needs uv");
    }
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const std::size_t g = std::size_t(group[i]);
        mesh.vertices[i].uv_scale =
            float(weight[g] > 0.0 ? sum[g] / weight[g] : all_sum / all_weight);
    }
}

// One edge from a corner of a triangle: its direction, the normal's change along it, and the
// corner's normal (to leave out the faces across a crease).
struct EdgeSample {
    glm::vec3 edge;
    glm::vec3 normal_change;
    glm::vec3 corner_normal;
};

void fill_curvature(Mesh& mesh, const std::vector<int>& group) {
    const int groups =
        mesh.vertices.empty() ? 0 : 1 + *std::max_element(group.begin(), group.end());
    std::vector<std::vector<EdgeSample>> samples(std::size_t(std::max(groups, 0)));
    for (const glm::uvec3& t : mesh.triangles) {
        for (int k = 0; k < 3; ++k) {
            const Vertex& a = mesh.vertices[t[k]];
            for (const int j : {(k + 1) % 3, (k + 2) % 3}) {
                const Vertex& b = mesh.vertices[t[j]];
                samples[std::size_t(group[t[k]])].push_back(
                    {b.position - a.position, b.normal - a.normal, a.normal});
            }
        }
    }
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        Vertex& v = mesh.vertices[i];
        const glm::vec3 b = v.bitangent_sign * glm::cross(v.normal, v.tangent);
        // Least squares for S = [[s0, s1], [s1, s2]] in (T, B): S e = dn, two rows per edge.
        glm::dmat3 normal_matrix(0.0);
        glm::dvec3 right(0.0);
        for (const EdgeSample& s : samples[std::size_t(group[i])]) {
            if (glm::dot(s.corner_normal, v.normal) < kCreaseCosine) {
                continue;
            }
            const double ex = glm::dot(s.edge, v.tangent);
            const double ey = glm::dot(s.edge, b);
            const double nx = glm::dot(s.normal_change, v.tangent);
            const double ny = glm::dot(s.normal_change, b);
            for (const glm::dvec4& row :
                 {glm::dvec4(ex, ey, 0.0, nx), glm::dvec4(0.0, ex, ey, ny)}) {
                const glm::dvec3 r(row);
                normal_matrix += glm::outerProduct(r, r);
                right += r * row.w;
            }
        }
        v.k1 = v.k2 = 0.0f;
        v.principal_dir1 = v.tangent;
        const double det = glm::determinant(normal_matrix);
        const double size = normal_matrix[0][0] + normal_matrix[1][1] + normal_matrix[2][2];
        if (!(det > 1e-9 * size * size * size)) {
            continue;  // too few edges in independent directions: flat
        }
        const glm::dvec3 s = glm::inverse(normal_matrix) * right;
        const double mean = 0.5 * (s.x + s.z);
        const double spread = std::sqrt(0.25 * (s.x - s.z) * (s.x - s.z) + s.y * s.y);
        const double angle = 0.5 * std::atan2(2.0 * s.y, s.x - s.z);
        v.k1 = float(mean + spread);
        v.k2 = float(mean - spread);
        v.principal_dir1 =
            glm::normalize(float(std::cos(angle)) * v.tangent + float(std::sin(angle)) * b);
    }
}

}  // namespace

void complete_imported_frames(Mesh& mesh, ImportedAttributes given) {
    const std::vector<int> group = position_groups(mesh);
    if (!given.normals) {
        fill_normals(mesh, group);
    }
    if (!given.tangents) {
        fill_tangents(mesh);
    }
    fill_uv_scale(mesh, group);
    fill_curvature(mesh, group);
}

}  // namespace parallax
