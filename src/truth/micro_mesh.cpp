#include "truth/micro_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/error.hpp"
#include "core/uv_tiling.hpp"
#include "truth/crease_walls.hpp"

namespace parallax {
namespace {

// Whether p sorts before q in the canonical order of edge endpoints: lexicographic over the
// position, then the other varyings (two vertices can share a position: uv seams, poles).
bool precedes(const Varyings& p, const Varyings& q) {
    const auto key = [](const Varyings& v) {
        return std::array<float, 13>{
            v.world_position.x, v.world_position.y, v.world_position.z, v.uv.x,      v.uv.y,
            v.normal.x,         v.normal.y,         v.normal.z,         v.tangent.x, v.tangent.y,
            v.tangent.z,        v.bitangent_sign,   v.uv_scale};
    };
    return key(p) < key(q);
}

// p + (q - p) * t for every varying: unlike p * (1 - t) + q * t it keeps a component that p and
// q share exactly, so along a uv seam (copies of an edge whose u differs by a whole period)
// both copies sample the repeat-wrapped height at exactly the same coordinate.
Varyings lerp(const Varyings& p, const Varyings& q, float t) {
    Varyings r;
    r.world_position = p.world_position + (q.world_position - p.world_position) * t;
    r.normal = p.normal + (q.normal - p.normal) * t;
    r.tangent = p.tangent + (q.tangent - p.tangent) * t;
    r.uv = p.uv + (q.uv - p.uv) * t;
    r.bitangent_sign = p.bitangent_sign + (q.bitangent_sign - p.bitangent_sign) * t;
    r.uv_scale = p.uv_scale + (q.uv_scale - p.uv_scale) * t;
    return r;
}

// The texel coordinate of uv along `axis` (texel corners on the integers, centres halfway).
double texel_coordinate(glm::vec2 uv, int axis, glm::ivec2 texture_size) {
    return double(uv[axis]) * texture_size[axis];
}

// The axis along which an edge from uv_p to uv_q runs furthest in texels (u on a tie):
// symmetric in p and q.
int major_axis(glm::vec2 uv_p, glm::vec2 uv_q, glm::ivec2 texture_size) {
    const glm::vec2 d = uv_q - uv_p;
    return std::fabs(double(d.y)) * texture_size.y > std::fabs(double(d.x)) * texture_size.x ? 1
                                                                                             : 0;
}

// The grid values strictly between texel coordinates a and b (docs/truth.md, "Density"):
// multiples of 1 / m, none closer to an end than 1e-3 / m (no sliver segments). `first` is the
// first one's multiple; the others follow it towards b. Symmetric: from b to a it holds the
// same values.
struct GridSpan {
    std::int64_t first = 0;
    std::int64_t count = 0;
    int step = 1;  // +1 or -1: towards b
};

GridSpan grid_span(double a, double b, double m) {
    constexpr double kMargin = 1e-3;
    GridSpan g;
    if (!(std::fabs(b - a) * m > kMargin)) {
        return g;
    }
    g.step = b > a ? 1 : -1;
    const double lo = std::min(a, b) * m, hi = std::max(a, b) * m;
    const std::int64_t low = std::int64_t(std::floor(lo + kMargin)) + 1;
    const std::int64_t high = std::int64_t(std::ceil(hi - kMargin)) - 1;
    g.count = std::max<std::int64_t>(0, high - low + 1);
    g.first = g.step > 0 ? low : high;
    return g;
}

// The grid points per texel: m = ceil(vertices_per_texel), so a micro-edge spans at most
// 1 / vertices_per_texel texel, and at an even m every texel centre is on the grid.
double grid_per_texel(float vertices_per_texel) {
    return std::ceil(double(vertices_per_texel));
}

// One base triangle's layout. Corners A, B, C are its corners rotation, rotation + 1 and
// rotation + 2 (counter-clockwise, as the base), B-C its edge with the fewest segments. Rows
// r = 0..rows run from A (row 0, a single point) to B-C (row `rows`, B-C's own points); row r
// ends on A-B and on A-C at those edges' points round(r * segments / rows), which visits each
// of them (rows >= both counts), so the triangle's boundary is exactly its edges' points.
//
// Where the three edges need different counts (the plane under a tiling that differs per axis,
// the cylinder's side, any long triangle) the points inside a row (all rows but B-C's, which are
// that edge's own) lie on the texel grid along the rows' axis: the uv axis along which B-C, and
// so every row, runs furthest in texels. Their texel coordinate along it (texel corners on the
// integers) is a multiple of 1 / m, m = ceil(vertices_per_texel), so at an even density every
// texel centre the row passes gets a micro-vertex and the micro-mesh follows the bilinear
// field's kinks there, never cutting a one-texel wall's top; the strips are zipped by that
// coordinate, so points on the same grid value are joined. Spaced evenly between the row's ends,
// as where the counts are equal, the points drifted off the grid with the ends: truth let rays
// through grates' walls the field rose 12 % of the depth above (docs/truth.md, "Rows on the
// texel grid"). Where the counts are equal the ends, and the evenly spaced points with them, are
// on the grid already: that is the regular barycentric grid, which the VDM bake's flat surface
// reproduces (vdm_bake_test.cpp), so it stays.
struct TrianglePlan {
    int rotation = 0;
    int rows = 1;
    int left = 1;          // segments of A-B
    int right = 1;         // segments of A-C
    bool on_grid = false;  // the edges' counts differ: the rows' inner points on the texel grid
    int axis = 0;          // the rows' axis: 0 for u, 1 for v
};

// The end of a row on edge A-end: the edge point, and its weights on (A, B, C).
struct RowEnd {
    Varyings point;
    glm::vec3 weights;
};

// One row of one base triangle, and the strip from it to the next row.
struct RowTask {
    std::uint32_t triangle;
    std::int32_t row;
    std::int32_t segments;       // this row's: it has segments + 1 points
    std::int32_t next_segments;  // the next row's (unused on the last row)
    std::int64_t first_vertex;
    std::int64_t first_triangle;  // of the strip below this row
};

void check_density(float vertices_per_texel) {
    if (!(vertices_per_texel >= 1.0f && vertices_per_texel <= 1e4f)) {
        throw Error(fmt::format("truth: vertices_per_texel must be in [1, 10000], got {}",
                                vertices_per_texel));
    }
}

class Tessellator {
  public:
    Tessellator(const MicroMesh& mesh, glm::ivec2 texture_size, float vertices_per_texel)
        : mesh_(mesh),
          texture_size_(texture_size),
          vertices_per_texel_(vertices_per_texel),
          grid_per_texel_(grid_per_texel(vertices_per_texel)) {}

    const Varyings& corner(std::size_t t, const TrianglePlan& p, int k) const {
        return mesh_.base_vertices[mesh_.base_triangles[t][(p.rotation + k) % 3]];
    }

    int segments(const Varyings& p, const Varyings& q) const {
        return edge_segments(p.uv, q.uv, texture_size_, vertices_per_texel_);
    }

    TrianglePlan plan(std::size_t t) const {
        const glm::uvec3& tri = mesh_.base_triangles[t];
        int counts[3];
        for (int e = 0; e < 3; ++e) {
            counts[e] =
                segments(mesh_.base_vertices[tri[e]], mesh_.base_vertices[tri[(e + 1) % 3]]);
        }
        const int shortest = int(std::min_element(counts, counts + 3) - counts);
        TrianglePlan p;
        p.rotation = (shortest + 2) % 3;         // A is the corner opposite the shortest edge
        p.left = counts[p.rotation];             // edge (A, B)
        p.right = counts[(p.rotation + 2) % 3];  // edge (C, A)
        p.rows = std::max(p.left, p.right);
        p.on_grid = counts[0] != counts[1] || counts[1] != counts[2];
        const glm::vec2 bc = (corner(t, p, 2).uv - corner(t, p, 1).uv) * glm::vec2(texture_size_);
        p.axis = std::fabs(bc.y) > std::fabs(bc.x) ? 1 : 0;
        return p;
    }

    // Texel coordinate of v along `axis`: texel corners on the integers, centres halfway. The
    // grid below is its multiples of 1 / m: with an even m it holds every centre and corner,
    // with m = 1 the corners only.
    double cell(const Varyings& v, int axis) const {
        return texel_coordinate(v.uv, axis, texture_size_);
    }

    GridSpan grid_span(double a, double b) const {
        const GridSpan g = parallax::grid_span(a, b, grid_per_texel_);
        if (g.count > kMaxMicroTriangles) {
            throw Error(
                fmt::format("truth: a row would need {} points, more than the "
                            "micro-mesh's {} triangles",
                            g.count, kMaxMicroTriangles));
        }
        return g;
    }

    // Point k of the n segments from p to q, and its parameter along p to q: where the edge
    // crosses the k-th grid value of its major axis (edge_segments). Computed from the
    // canonically first endpoint, so the two triangles sharing the edge get bit-identical
    // varyings (no cracks).
    struct EdgePoint {
        Varyings point;
        float s;  // from p (0) to q (1)
    };
    EdgePoint edge_point(const Varyings& p, const Varyings& q, int k, int n) const {
        if (k == 0) {
            return {p, 0.0f};
        }
        if (k == n) {
            return {q, 1.0f};
        }
        const bool from_q = precedes(q, p);
        const Varyings& first = from_q ? q : p;
        const Varyings& last = from_q ? p : q;
        const int axis = major_axis(first.uv, last.uv, texture_size_);
        const double a = cell(first, axis);
        const double b = cell(last, axis);
        const GridSpan g = grid_span(a, b);
        const int index = from_q ? n - k : k;
        const double at = double(g.first + std::int64_t(g.step) * (index - 1)) / grid_per_texel_;
        const float t = float((at - a) / (b - a));
        return {lerp(first, last, t), from_q ? 1.0f - t : t};
    }

    // The edge point that row r ends on, on A-C (right) or A-B: round(r * n / rows), in integers.
    static int row_end_index(const TrianglePlan& p, int r, bool right) {
        const int n = right ? p.right : p.left;
        return int((2 * std::int64_t(r) * n + p.rows) / (2 * std::int64_t(p.rows)));
    }

    RowEnd row_end(std::size_t t, const TrianglePlan& p, int r, bool right) const {
        const int n = right ? p.right : p.left;
        const EdgePoint e =
            edge_point(corner(t, p, 0), corner(t, p, right ? 2 : 1), row_end_index(p, r, right), n);
        return {e.point,
                right ? glm::vec3(1.0f - e.s, 0.0f, e.s) : glm::vec3(1.0f - e.s, e.s, 0.0f)};
    }

    int row_segments(std::size_t t, const TrianglePlan& p, int r) const {
        if (r == 0) {
            return 0;
        }
        const RowEnd left = row_end(t, p, r, false);
        const RowEnd right = row_end(t, p, r, true);
        if (r == p.rows || !p.on_grid) {
            return segments(left.point, right.point);
        }
        return int(grid_span(cell(left.point, p.axis), cell(right.point, p.axis)).count) + 1;
    }

    // Point k of row r (which has `count` segments) and its weights on (A, B, C).
    RowEnd row_point(std::size_t t, const TrianglePlan& p, int r, int k, int count,
                     const RowEnd& left, const RowEnd& right) const {
        if (r == 0) {
            return {corner(t, p, 0), glm::vec3(1.0f, 0.0f, 0.0f)};
        }
        if (k == 0) {
            return left;
        }
        if (k == count) {
            return right;
        }
        if (r == p.rows) {  // on B-C: that edge's own points
            const EdgePoint e = edge_point(corner(t, p, 1), corner(t, p, 2), k, count);
            return {e.point, glm::vec3(0.0f, 1.0f - e.s, e.s)};
        }
        if (!p.on_grid) {
            const glm::vec3 w =
                left.weights + (right.weights - left.weights) * (float(k) / float(count));
            return {blend(corner(t, p, 0), corner(t, p, 1), corner(t, p, 2), w), w};
        }
        const double a = cell(left.point, p.axis);
        const double b = cell(right.point, p.axis);
        const GridSpan g = grid_span(a, b);
        const double at = double(g.first + std::int64_t(g.step) * (k - 1)) / grid_per_texel_;
        const float s = float((at - a) / (b - a));
        const glm::vec3 w = left.weights + (right.weights - left.weights) * s;
        return {blend(corner(t, p, 0), corner(t, p, 1), corner(t, p, 2), w), w};
    }

  private:
    const MicroMesh& mesh_;
    glm::ivec2 texture_size_;
    float vertices_per_texel_;
    double grid_per_texel_;  // m: the rows' points sit on multiples of 1 / m texel
};

// Row r's points (displaced) and the strip of triangles between it and row r + 1, zipped along
// the rows (TrianglePlan says how): every triangle has two points on one row and one on the
// other, wound like (A, B, C).
void build_row(const Tessellator& tess, const TrianglePlan& p, const RowTask& task,
               const Scene& scene, MicroMesh& m) {
    const shader::sampler2D material{&scene.texture};
    const float depth_scale = scene.description.depth_scale;  // uv units
    const std::size_t t = task.triangle;
    const int r = task.row;
    const RowEnd left = tess.row_end(t, p, r, false);
    const RowEnd right = tess.row_end(t, p, r, true);
    // The points' coordinates along the rows' axis, for the zip on the grid (top_first below).
    std::vector<double> top_cells;
    for (int k = 0; k <= task.segments; ++k) {
        const RowEnd g = tess.row_point(t, p, r, k, task.segments, left, right);
        if (p.on_grid) {
            top_cells.push_back(tess.cell(g.point, p.axis));
        }
        const float height = shader::textureLod(material, g.point.uv, 0.0f).a;
        // World units: the shell is depth_scale * uv_scale deep (docs/conventions.md).
        const glm::vec3 position =
            g.point.world_position -
            glm::normalize(g.point.normal) * ((1.0f - height) * depth_scale * g.point.uv_scale);
        const std::size_t v = std::size_t(task.first_vertex + k);
        m.positions[3 * v + 0] = position.x;
        m.positions[3 * v + 1] = position.y;
        m.positions[3 * v + 2] = position.z;
        // Back from (A, B, C) to the base triangle's own corner order.
        float w[3];
        for (int c = 0; c < 3; ++c) {
            w[(p.rotation + c) % 3] = g.weights[c];
        }
        m.base_weights[2 * v + 0] = w[1];
        m.base_weights[2 * v + 1] = w[2];
    }
    if (r == p.rows) {
        return;
    }
    const std::int64_t top = task.first_vertex;
    const std::int64_t bottom = task.first_vertex + task.segments + 1;
    const std::int64_t n_top = task.segments;
    const std::int64_t n_bottom = task.next_segments;
    std::uint32_t* out = &m.indices[3 * std::size_t(task.first_triangle)];
    const auto emit = [&out](std::int64_t a, std::int64_t b, std::int64_t c) {
        *out++ = std::uint32_t(a);
        *out++ = std::uint32_t(b);
        *out++ = std::uint32_t(c);
    };
    // Whether the strip's next triangle takes the top row's next point: the one that comes
    // first along the rows, by coordinate on the grid (the rows run the same way, both parallel
    // to B-C), by parameter (i + 1) / n_top < (j + 1) / n_bottom off it.
    std::vector<double> bottom_cells;
    double toward = 1.0;
    if (p.on_grid) {
        const RowEnd next_left = tess.row_end(t, p, r + 1, false);
        const RowEnd next_right = tess.row_end(t, p, r + 1, true);
        for (int k = 0; k <= n_bottom; ++k) {
            bottom_cells.push_back(tess.cell(
                tess.row_point(t, p, r + 1, k, int(n_bottom), next_left, next_right).point,
                p.axis));
        }
        toward = bottom_cells.back() >= bottom_cells.front() ? 1.0 : -1.0;
    }
    const auto top_first = [&](std::int64_t i, std::int64_t j) {
        return p.on_grid ? toward * top_cells[std::size_t(i + 1)] <
                               toward * bottom_cells[std::size_t(j + 1)]
                         : (i + 1) * n_bottom < (j + 1) * n_top;
    };
    std::int64_t i = 0;
    std::int64_t j = 0;
    while (i < n_top || j < n_bottom) {
        if (j == n_bottom || (i < n_top && top_first(i, j))) {
            emit(top + i, bottom + j, top + i + 1);
            ++i;
        } else {
            emit(top + i, bottom + j, bottom + j + 1);
            ++j;
        }
    }
}

// The micro-vertices along base triangle t's edges, from its row tasks (rows 0..rows): row r's
// first point lies on A-B at that edge's point round(r n / rows) and its last on A-C, so the
// rows' ends visit every edge point, some twice (rows >= n); row `rows` is B-C itself.
BaseEdgeVertices edge_vertices(const TrianglePlan& p, const RowTask* rows) {
    std::vector<std::uint32_t> ab;
    std::vector<std::uint32_t> ac;
    for (int r = 0; r <= p.rows; ++r) {
        const std::uint32_t first = std::uint32_t(rows[r].first_vertex);
        const auto new_point = [&](bool right) {
            return r == 0 || Tessellator::row_end_index(p, r, right) !=
                                 Tessellator::row_end_index(p, r - 1, right);
        };
        if (new_point(false)) {
            ab.push_back(first);
        }
        if (new_point(true)) {
            ac.push_back(first + std::uint32_t(rows[r].segments));
        }
    }
    std::vector<std::uint32_t> bc;
    const RowTask& bottom = rows[p.rows];
    for (std::int64_t k = 0; k <= bottom.segments; ++k) {
        bc.push_back(std::uint32_t(bottom.first_vertex + k));
    }
    // A, B, C are the base corners rotation, rotation + 1, rotation + 2: A-B is base edge
    // `rotation`, B-C the next one and C-A (A-C reversed) the one after.
    BaseEdgeVertices edges;
    std::reverse(ac.begin(), ac.end());
    edges[std::size_t(p.rotation)] = std::move(ab);
    edges[std::size_t((p.rotation + 1) % 3)] = std::move(bc);
    edges[std::size_t((p.rotation + 2) % 3)] = std::move(ac);
    return edges;
}

}  // namespace

std::vector<Varyings> world_vertices(const Scene& scene) {
    const Mesh& mesh = scene.mesh;
    const glm::mat3 linear(mesh.model);
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(linear));
    const float uv_factor =
        std::cbrt(std::fabs(glm::determinant(linear))) / uv_tiling_terms(scene.uv_transform).mean;
    std::vector<Varyings> world(mesh.vertices.size());
    for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
        const Vertex& v = mesh.vertices[k];
        Varyings& w = world[k];
        w.world_position = glm::vec3(mesh.model * glm::vec4(v.position, 1.0f));
        w.normal = normal_matrix * v.normal;
        w.tangent = linear * v.tangent;
        w.uv = glm::vec2(scene.uv_transform * glm::vec3(v.uv, 1.0f));
        w.bitangent_sign = v.bitangent_sign;
        w.uv_scale = v.uv_scale * uv_factor;
    }
    return world;
}

int edge_segments(glm::vec2 uv_p, glm::vec2 uv_q, glm::ivec2 texture_size,
                  float vertices_per_texel) {
    const int axis = major_axis(uv_p, uv_q, texture_size);
    const double a = texel_coordinate(uv_p, axis, texture_size);
    const double b = texel_coordinate(uv_q, axis, texture_size);
    const double m = grid_per_texel(vertices_per_texel);
    if (!(std::fabs(b - a) * m <= double(kMaxMicroTriangles))) {
        throw Error(fmt::format(
            "truth: a base edge from uv ({}, {}) to ({}, {}) would need {} segments, more than "
            "the micro-mesh's {} triangles",
            uv_p.x, uv_p.y, uv_q.x, uv_q.y, std::fabs(b - a) * m, kMaxMicroTriangles));
    }
    // One segment more than the grid values strictly inside: an edge whose ends lie on the
    // grid (the plane's) gets extent * m, as evenly spaced points would; float noise within
    // 1e-3 / m of an end (an extent of 48.00001) adds none.
    return int(grid_span(a, b, m).count) + 1;
}

std::int64_t MicroMesh::memory_bytes() const {
    return std::int64_t(base_vertices.capacity() * sizeof(Varyings) +
                        base_triangles.capacity() * sizeof(glm::uvec3) +
                        first_triangle.capacity() * sizeof(std::int64_t) +
                        (positions.capacity() + base_weights.capacity()) * sizeof(float) +
                        indices.capacity() * sizeof(std::uint32_t) +
                        wall_owners.capacity() * sizeof(glm::uvec3));
}

std::size_t MicroMesh::base_triangle(std::uint32_t primitive) const {
    return std::size_t(
        std::upper_bound(first_triangle.begin(), first_triangle.end(), std::int64_t(primitive)) -
        first_triangle.begin() - 1);
}

MicroMesh::BasePoint MicroMesh::base_point(std::uint32_t primitive, float u, float v) const {
    const float corner_weight[3] = {1.0f - u - v, u, v};
    std::size_t owner = 0;
    bool counts[3] = {true, true, true};  // the corners made on the owner
    if (std::int64_t(primitive) < face_triangle_count()) {
        owner = base_triangle(primitive);
    } else {
        // A wall: the owner whose corners weigh most at the point, its corners' weights
        // renormalised (their base weights are on its triangle only).
        const glm::uvec3 owners = wall_owners[std::size_t(primitive - face_triangle_count())];
        float best = -1.0f;
        for (int k = 0; k < 3; ++k) {
            float weight = 0.0f;
            for (int c = 0; c < 3; ++c) {
                weight += owners[c] == owners[k] ? corner_weight[c] : 0.0f;
            }
            if (weight > best) {
                best = weight;
                owner = owners[k];
            }
        }
        for (int c = 0; c < 3; ++c) {
            counts[c] = owners[c] == owner;
        }
    }
    glm::vec2 w(0.0f);  // weights of base corners 1 and 2
    float total = 0.0f;
    for (int k = 0; k < 3; ++k) {
        if (counts[k]) {
            const std::size_t vertex = indices[3 * std::size_t(primitive) + k];
            w += glm::vec2(base_weights[2 * vertex], base_weights[2 * vertex + 1]) *
                 corner_weight[k];
            total += corner_weight[k];
        }
    }
    if (total > 0.0f && total != 1.0f) {
        w /= total;
    }
    return {owner, glm::vec3(1.0f - w.x - w.y, w.x, w.y)};
}

Varyings MicroMesh::base_varyings(const BasePoint& p) const {
    const glm::uvec3& t = base_triangles[p.triangle];
    return blend(base_vertices[t[0]], base_vertices[t[1]], base_vertices[t[2]], p.weights);
}

MicroMesh build_micro_mesh(const Scene& scene, const TruthOptions& options) {
    check_density(options.vertices_per_texel);
    MicroMesh m;
    m.base_vertices = world_vertices(scene);
    m.base_triangles = scene.mesh.triangles;
    const TextureLevel& level0 = scene.texture.levels.at(0);
    const Tessellator tess(m, glm::ivec2(level0.width, level0.height), options.vertices_per_texel);
    const std::size_t base_count = m.base_triangles.size();

    // Plans first, refusing a mesh whose rows alone (every strip holds a triangle or more)
    // exceed the limit before anything per row is computed.
    std::vector<TrianglePlan> plans(base_count);
    std::int64_t total_rows = 0;
    for (std::size_t t = 0; t < base_count; ++t) {
        plans[t] = tess.plan(t);
        total_rows += plans[t].rows;
    }
    // Every row of every triangle, in order: row r holds segments(r) + 1 points, and the strip
    // below it segments(r) + segments(r + 1) triangles. Walked twice: to count (and refuse a
    // mesh over the limit before allocating it), then to lay out the row tasks.
    const auto walk_rows = [&](const auto& visit) {
        for (std::size_t t = 0; t < base_count; ++t) {
            const TrianglePlan& p = plans[t];
            int segments = tess.row_segments(t, p, 0);
            for (int r = 0; r <= p.rows; ++r) {
                const int next = r < p.rows ? tess.row_segments(t, p, r + 1) : 0;
                visit(t, r, segments, next);
                segments = next;
            }
        }
    };
    std::int64_t triangles = total_rows;  // a lower bound until counted
    if (total_rows <= kMaxMicroTriangles) {
        triangles = 0;
        walk_rows([&](std::size_t t, int r, int segments, int next) {
            triangles += r < plans[t].rows ? segments + next : 0;
        });
    }
    if (triangles > kMaxMicroTriangles) {
        throw Error(fmt::format(
            "truth: the micro-mesh would have {}{} triangles, more than {}; use a smaller "
            "material, uv tiling or vertices_per_texel",
            total_rows > kMaxMicroTriangles ? "at least " : "", triangles, kMaxMicroTriangles));
    }

    std::vector<RowTask> tasks;
    tasks.reserve(std::size_t(total_rows) + base_count);
    m.first_triangle.assign(base_count + 1, 0);
    std::int64_t vertices = 0;
    triangles = 0;
    walk_rows([&](std::size_t t, int r, int segments, int next) {
        if (r == 0) {
            m.first_triangle[t] = triangles;
        }
        tasks.push_back({std::uint32_t(t), r, segments, next, vertices, triangles});
        vertices += segments + 1;
        triangles += r < plans[t].rows ? segments + next : 0;
    });
    m.first_triangle[base_count] = triangles;
    m.positions.resize(std::size_t(3 * vertices + 1), 0.0f);
    m.base_weights.resize(std::size_t(2 * vertices));
    m.indices.resize(std::size_t(3 * triangles));

    // One row per task: the plane has only two base triangles, so triangles alone would not
    // keep both cores busy.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tasks.size()),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                          for (std::size_t k = range.begin(); k != range.end(); ++k) {
                              build_row(tess, plans[tasks[k].triangle], tasks[k], scene, m);
                          }
                      });

    std::vector<BaseEdgeVertices> edges(base_count);
    for (std::size_t t = 0, task = 0; t < base_count; task += std::size_t(plans[t].rows) + 1, ++t) {
        edges[t] = edge_vertices(plans[t], &tasks[task]);
    }
    add_crease_walls(m, edges);
    return m;
}

}  // namespace parallax
