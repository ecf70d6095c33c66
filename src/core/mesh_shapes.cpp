// The five built-in shapes (docs/meshes.md). Positions are computed in double and stored in
// float; angles come from the index modulo the segment count, so the seam's copies of a vertex
// (same position, uv one period apart) are bit-identical and the closed shapes are watertight.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/mesh_shapes.hpp"

namespace parallax::mesh_detail {
namespace {

constexpr double kPi = std::numbers::pi;

// Plane: 2 x 2 in y = 0; uv in [0, 2], so one uv unit is one object unit.
constexpr float kPlaneHalfSize = 1.0f;
constexpr float kPlaneTiles = 2.0f;
// Cube: the side that keeps the corners (at side * sqrt(3) / 2 = 1.21) near the unit sphere.
constexpr float kCubeSide = 1.4f;
// Every curved mesh is tiled so that one uv unit spans about one object unit, as on the plane:
// a material then shows features of the same size on every mesh.
// Sphere: u covers 6 repeats around, v 3 from pole to pole, so texels are square at the equator
// (both uv units are pi / 3 object units long there).
constexpr double kSphereUTiles = 6.0;
constexpr double kSphereVTiles = 3.0;
// Cylinder: a whole number of repeats around (else repeat wrap shows a seam), and the axis
// tiled at the same texel size, so texels are square everywhere on the side and caps.
constexpr double kCylinderRadius = 0.7;
constexpr double kCylinderHeight = 1.6;
constexpr double kCylinderUTiles = 4.0;
// Torus: whole repeats in both (closed) directions; 6 around and 2 around the tube make a uv
// unit 1.05 x 0.94 object units on the outer equator, the closest whole ratio to square.
constexpr double kTorusMajorRadius = 0.7;
constexpr double kTorusMinorRadius = 0.3;
constexpr double kTorusUTiles = 6.0;
constexpr double kTorusVTiles = 2.0;

glm::vec3 vec(double x, double y, double z) {
    return glm::vec3(float(x), float(y), float(z));
}
glm::vec2 uv(double u, double v) {
    return glm::vec2(float(u), float(v));
}

// Segments for a closed curved direction `length` long when `segments` go along the longest
// one: even, so the mesh is symmetric about y = 0 and has vertices on its equators, and at least
// `minimum`.
int scaled_segments(int segments, double length, double longest, int minimum) {
    return std::max(minimum, 2 * int(std::lround(0.5 * segments * length / longest)));
}

// A flat quad centre + s*T*(2u-1) + s*B*(2v-1), uv in [0, tiles]; T x B must equal N.
void add_flat_quad(Mesh& mesh, glm::vec3 centre, glm::vec3 n, glm::vec3 t, glm::vec3 b,
                   float half_size, float tiles) {
    add_grid(mesh, 1, 1, [&](int i, int j) {
        SurfacePoint p;
        p.position = centre + half_size * (float(2 * i - 1) * t + float(2 * j - 1) * b);
        p.normal = n;
        p.u_direction = t;
        p.v_direction = b;
        p.u_length = p.v_length = 2.0f * half_size / tiles;
        p.uv = glm::vec2(float(i), float(j)) * tiles;
        return p;
    });
}

}  // namespace

Mesh make_plane() {
    Mesh mesh;
    // u along +x and v along -z: then N x T = y x x = -z, so B = +v with sign +1.
    add_flat_quad(mesh, glm::vec3(0.0f), {0, 1, 0}, {1, 0, 0}, {0, 0, -1}, kPlaneHalfSize,
                  kPlaneTiles);
    return mesh;
}

Mesh make_cube() {
    Mesh mesh;
    const float h = 0.5f * kCubeSide;
    // (N, T, B) per face, T x B = N: v up the four sides; top and bottom read like the plane.
    const glm::vec3 faces[6][3] = {
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
        {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
    };
    for (const auto& f : faces) {
        add_flat_quad(mesh, h * f[0], f[0], f[1], f[2], h, 1.0f);
    }
    return mesh;
}

Mesh make_sphere(int segments) {
    const int columns = segments;
    // Pole to pole is half the equator: half the segments.
    const int rings = scaled_segments(segments, kPi, 2.0 * kPi, 2);
    // Longitude phi = 2 pi u / tiles turns counter-clockwise seen from +y, starting at +z;
    // latitude lambda runs from -pi/2 (south, v = 0) to pi/2 (north, v = 1), so dP/du x dP/dv is
    // outward and the sign is +1.
    // Columns are counted in half segments, so that a pole vertex can sit at a segment's middle.
    const auto point = [&](int half_column, int ring) {
        const double phi = kPi * (half_column % (2 * columns)) / columns;
        const double u_fraction = 0.5 * half_column / columns;
        const double lambda = kPi * (double(ring) / rings - 0.5);
        const bool pole = ring == 0 || ring == rings;
        SurfacePoint p;
        p.position = pole ? vec(0, ring == 0 ? -1 : 1, 0)
                          : vec(std::cos(lambda) * std::sin(phi), std::sin(lambda),
                                std::cos(lambda) * std::cos(phi));
        p.normal = p.position;  // radius 1
        p.u_direction = vec(std::cos(phi), 0, -std::sin(phi));
        p.v_direction = vec(-std::sin(lambda) * std::sin(phi), std::cos(lambda),
                            -std::sin(lambda) * std::cos(phi));
        // dP/du = cos(lambda) * 2 pi / tiles, which vanishes at the poles.
        p.u_length = pole ? 0.0f : float(std::cos(lambda) * 2.0 * kPi / kSphereUTiles);
        p.v_length = float(kPi / kSphereVTiles);
        p.uv = uv(u_fraction * kSphereUTiles, kSphereVTiles * ring / rings);
        p.k_u = p.k_v = 1.0f;
        return p;
    };
    Mesh mesh;
    // Rings 1 .. rings - 1 as a grid; each pole is one point, closed by a fan below.
    const unsigned first =
        add_grid(mesh, columns, rings - 2, [&](int i, int j) { return point(2 * i, j + 1); });
    const auto ring_vertex = [&](int i, int ring) {
        return first + unsigned((ring - 1) * (columns + 1) + i);
    };
    for (int i = 0; i < columns; ++i) {
        // One pole vertex per segment, at the segment's middle longitude: its u centres the
        // segment's texels and its tangent is the limit of dP/du along that meridian.
        const auto south = unsigned(mesh.vertices.size());
        mesh.vertices.push_back(make_vertex(point(2 * i + 1, 0)));
        mesh.vertices.push_back(make_vertex(point(2 * i + 1, rings)));
        mesh.triangles.emplace_back(south, ring_vertex(i + 1, 1), ring_vertex(i, 1));
        mesh.triangles.emplace_back(ring_vertex(i, rings - 1), ring_vertex(i + 1, rings - 1),
                                    south + 1);
    }
    return mesh;
}

Mesh make_cylinder(int segments) {
    const double r = kCylinderRadius;
    const double h = kCylinderHeight;
    // One uv unit is this long both around and along the axis (square texels).
    const double texel_length = 2.0 * kPi * r / kCylinderUTiles;
    Mesh mesh;
    // Side: phi around +y as on the sphere, y from bottom (v = 0) to top. Straight along the
    // axis, so one row of quads is exact.
    add_grid(mesh, segments, 1, [&](int i, int j) {
        const double phi = 2.0 * kPi * (i % segments) / segments;
        SurfacePoint p;
        p.position = vec(r * std::sin(phi), h * (j - 0.5), r * std::cos(phi));
        p.normal = vec(std::sin(phi), 0, std::cos(phi));
        p.u_direction = vec(std::cos(phi), 0, -std::sin(phi));
        p.v_direction = {0, 1, 0};
        p.u_length = p.v_length = float(texel_length);
        p.uv = uv(kCylinderUTiles * i / segments, h * j / texel_length);
        p.k_u = float(1.0 / r);  // around: a circle of radius r, convex
        p.k_v = 0.0f;            // along the axis: straight
        return p;
    });
    // Caps: fans with planar uv at the side's texel size; u along +x, v along -z on the top and
    // +z on the bottom, so that T x B = N on both.
    for (const float side : {1.0f, -1.0f}) {
        const auto centre = unsigned(mesh.vertices.size());
        const auto cap_point = [&](double x, double z) {
            SurfacePoint p;
            p.position = vec(x, side * h / 2.0, z);
            p.normal = {0, side, 0};
            p.u_direction = {1, 0, 0};
            p.v_direction = {0, 0, -side};
            p.u_length = p.v_length = float(texel_length);
            p.uv = uv((x + r) / texel_length, (r - side * z) / texel_length);
            return p;
        };
        mesh.vertices.push_back(make_vertex(cap_point(0.0, 0.0)));
        for (int i = 0; i < segments; ++i) {
            const double phi = 2.0 * kPi * i / segments;
            mesh.vertices.push_back(make_vertex(cap_point(r * std::sin(phi), r * std::cos(phi))));
        }
        for (int i = 0; i < segments; ++i) {
            // phi turns counter-clockwise seen from +y: keep that order on top, reverse below.
            const unsigned a = centre + 1 + unsigned(i);
            const unsigned b = centre + 1 + unsigned((i + 1) % segments);
            mesh.triangles.push_back(side > 0.0f ? glm::uvec3(centre, a, b)
                                                 : glm::uvec3(centre, b, a));
        }
    }
    return mesh;
}

Mesh make_torus(int segments) {
    const double big_r = kTorusMajorRadius;
    const double r = kTorusMinorRadius;
    // The tube is r / (R + r) as long as the outer equator.
    const int tube_segments = scaled_segments(segments, r, big_r + r, 4);
    Mesh mesh;
    // phi around +y as on the sphere; theta around the tube from the outer equator (0) upwards,
    // so dP/du x dP/dv is outward and the sign is +1.
    add_grid(mesh, segments, tube_segments, [&](int i, int j) {
        const double phi = 2.0 * kPi * (i % segments) / segments;
        const double theta = 2.0 * kPi * (j % tube_segments) / tube_segments;
        const double rho = big_r + r * std::cos(theta);  // distance from the axis
        SurfacePoint p;
        p.position = vec(rho * std::sin(phi), r * std::sin(theta), rho * std::cos(phi));
        p.normal =
            vec(std::cos(theta) * std::sin(phi), std::sin(theta), std::cos(theta) * std::cos(phi));
        p.u_direction = vec(std::cos(phi), 0, -std::sin(phi));
        p.v_direction = vec(-std::sin(theta) * std::sin(phi), std::cos(theta),
                            -std::sin(theta) * std::cos(phi));
        p.u_length = float(rho * 2.0 * kPi / kTorusUTiles);
        p.v_length = float(r * 2.0 * kPi / kTorusVTiles);
        p.uv = uv(kTorusUTiles * i / segments, kTorusVTiles * j / tube_segments);
        // Along the major circle (radius rho, bending towards the axis) the normal curvature is
        // cos(theta) / rho: convex outside, negative (a saddle) on the inner half. Around the tube
        // it is 1 / r everywhere.
        p.k_u = float(std::cos(theta) / rho);
        p.k_v = float(1.0 / r);
        return p;
    });
    return mesh;
}

}  // namespace parallax::mesh_detail
