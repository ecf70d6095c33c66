#include "bake/vdm_bake_mesh.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/glsl_compat.hpp"

namespace parallax::vdm_bake {
namespace {

// Embree's settings for the many small bake meshes (docs/techniques/vdm_bake.md has the
// measurements). LOW (Morton-code build): about 800 builds of 30k triangles each make the
// build a fifth of the bake; its slightly slower rays still leave the bake 7 % faster than
// MEDIUM. Robust: watertight tests, so no ray slips between two triangles through the edges
// they share (the grid's vertices are shared by index). Not compact: 10 % slower bake, and the
// meshes are small (a few MB each, two at a time).
constexpr RTCBuildQuality kBuildQuality = RTC_BUILD_QUALITY_LOW;
const RTCSceneFlags kSceneFlags = RTC_SCENE_FLAG_ROBUST;

// floor(x) as an integer, for the cell range.
std::int64_t floor_index(double x) {
    return std::int64_t(std::floor(x));
}

// Clips the parameter interval [t0, t1] of p + t d to lo <= p + t d <= hi (Liang-Barsky).
void clip(double p, double d, double lo, double hi, double& t0, double& t1) {
    if (d == 0.0) {
        if (p < lo || p > hi) {
            t0 = 1.0;
            t1 = 0.0;
        }
        return;
    }
    double ta = (lo - p) / d;
    double tb = (hi - p) / d;
    if (ta > tb) {
        std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
}

}  // namespace

double sinc(double x) {
    if (std::fabs(x) < 1e-3) {
        const double x2 = x * x;
        return 1.0 - x2 / 6.0 + x2 * x2 / 120.0;
    }
    return std::sin(x) / x;
}

glm::dvec3 bend(double a, double b, double z, double c) {
    const double ca = c * a;
    const double sn = std::sin(ca);
    const double cs = std::cos(ca);
    // sin(ca) / c = a sinc(ca), and (cos(ca) - 1) / c = -(sin(ca) / c) tan(ca / 2) with
    // tan(ca / 2) = sin(ca) / (1 + cos(ca)): both finite and exact to rounding as c -> 0 (a
    // mesh spans less than half a turn about its origin, so |ca| < π / 2 and 1 + cos > 1).
    const double x_top = std::fabs(ca) < 1e-3 ? a * sinc(ca) : sn / c;
    const double z_top = -x_top * sn / (1.0 + cs);
    return {x_top + z * sn, b, z_top + z * cs};
}

LocalFrame frame_at(double a, double c) {
    const double ca = c * a;
    const double sn = std::sin(ca);
    const double cs = std::cos(ca);
    return {{cs, 0.0, -sn}, {sn, 0.0, cs}};
}

float HeightGrid::height(std::int64_t i, std::int64_t j) const {
    const std::int64_t wi = ((i % n) + n) % n;
    const std::int64_t wj = ((j % n) + n) % n;
    return heights[std::size_t(wj * n + wi)];
}

HeightGrid make_height_grid(const Texture2D& material, int size, int vertices_per_texel,
                            double depth_scale) {
    HeightGrid g;
    g.n = size * vertices_per_texel;
    g.cell = 1.0 / double(g.n);
    g.depth_scale = depth_scale;
    g.heights.resize(std::size_t(g.n) * g.n);
    // The mip level where one material texel is one table texel (level-0 width / size).
    const float lod = float(std::log2(double(material.levels.at(0).width) / double(size)));
    const shader::sampler2D sampler{&material};
    for (int j = 0; j < g.n; ++j) {
        for (int i = 0; i < g.n; ++i) {
            const glm::vec2 uv(float(double(i) * g.cell), float(double(j) * g.cell));
            g.heights[std::size_t(j) * g.n + i] = shader::textureLod(sampler, uv, lod).a;
        }
    }
    return g;
}

double facet_sag(double curvature, double cell, double depth_scale) {
    const double k = std::fabs(curvature);
    const double diagonal = std::sqrt(2.0) * cell;
    // The radius of the deepest sheet, 1/|c| - s, is where a chord sags most (convex); on a
    // concave base the facets sag toward the eye, shallower, and the same bound holds.
    const double inner = 1.0 - k * depth_scale;
    return (inner > 0.0 ? diagonal * diagonal * k / (8.0 * inner) : diagonal) + 1e-6;
}

double ray_reach(double curvature, double depth, double theta) {
    const double sn = std::sin(theta);
    const double cs = std::cos(theta);
    if (curvature == 0.0) {
        return depth / std::max(cs, 1e-12);
    }
    const double r = 1.0 / std::fabs(curvature);
    if (curvature > 0.0) {
        // Toward the centre: closest approach r sin θ at distance r cos θ.
        const double bottom = r - depth;
        const double closest = r * sn;
        if (bottom > 0.0 && closest < bottom) {
            return r * cs - std::sqrt(bottom * bottom - closest * closest);
        }
        return 2.0 * r * cs;
    }
    // Away from the centre: |P0 + d (-v) - C|^2 = r^2 + 2 r d cos θ + d^2 = (r + depth)^2.
    const double outer = r + depth;
    return -r * cs + std::sqrt(r * r * cs * cs + outer * outer - r * r);
}

double reach_arclength(double curvature, double depth, double max_theta) {
    if (curvature == 0.0) {
        return depth * std::tan(max_theta);
    }
    const double r = 1.0 / std::fabs(curvature);
    if (curvature > 0.0) {
        const double ratio = std::clamp((r - depth) / r, -1.0, 1.0);
        return r * 2.0 * std::acos(ratio);
    }
    const double d = ray_reach(curvature, depth, max_theta);
    return r * std::atan2(d * std::sin(max_theta), r + d * std::cos(max_theta));
}

RegionCells region_cells(const MeshRegion& region, double cell) {
    const double half_diagonal = std::sqrt(0.5) * cell;
    const double r = region.margin + half_diagonal;  // cell centre to the swept set
    double lo_u = region.hull_lo - r;
    double hi_u = region.hull_hi + r;
    double lo_v = lo_u;
    double hi_v = hi_u;
    if (region.all_directions) {
        lo_u -= region.reach;
        lo_v -= region.reach;
        hi_u += region.reach;
        hi_v += region.reach;
    } else {
        lo_u += std::min(0.0, -region.reach * region.w.x);
        hi_u += std::max(0.0, -region.reach * region.w.x);
        lo_v += std::min(0.0, -region.reach * region.w.y);
        hi_v += std::max(0.0, -region.reach * region.w.y);
    }
    RegionCells cells;
    cells.i0 = floor_index(lo_u / cell);
    cells.j0 = floor_index(lo_v / cell);
    cells.columns = floor_index(hi_u / cell) + 1 - cells.i0;
    cells.rows = floor_index(hi_v / cell) + 1 - cells.j0;
    cells.needed.assign(std::size_t(cells.columns * cells.rows), 0);
    for (std::int64_t y = 0; y < cells.rows; ++y) {
        for (std::int64_t x = 0; x < cells.columns; ++x) {
            const glm::dvec2 q((double(cells.i0 + x) + 0.5) * cell,
                               (double(cells.j0 + y) + 0.5) * cell);
            bool needed = true;
            if (!region.all_directions) {
                // Does q + t w, t in [0, reach] (the origins whose rays pass q), meet the
                // origins' set grown by r? The set is convex: the hull square and the slab.
                double t0 = 0.0;
                double t1 = region.reach;
                clip(q.x, region.w.x, region.hull_lo - r, region.hull_hi + r, t0, t1);
                clip(q.y, region.w.y, region.hull_lo - r, region.hull_hi + r, t0, t1);
                clip(region.flat_a(q), 1.0, region.a_lo - r, region.a_hi + r, t0, t1);
                needed = t0 <= t1;
            }
            if (needed) {
                cells.needed[std::size_t(y * cells.columns + x)] = 1;
                ++cells.count;
            }
        }
    }
    return cells;
}

BentMesh::BentMesh(const EmbreeDevice& device, const HeightGrid& grid, const MeshRegion& region)
    : grid_(grid) {
    const RegionCells cells = region_cells(region, grid.cell);
    // Vertices: the cells' corners, one more column and row than cells.
    i0_ = cells.i0;
    j0_ = cells.j0;
    columns_ = cells.columns + 1;
    const std::int64_t rows = cells.rows + 1;
    if (columns_ * rows >= std::int64_t(UINT32_MAX)) {
        throw Error("vdm bake: a bake mesh would need more than 2^32 vertices");
    }
    positions_.assign(std::size_t(4 * columns_ * rows), 0.0f);
    std::vector<std::uint8_t> used(std::size_t(columns_ * rows), 0);
    indices_.reserve(std::size_t(6 * cells.count));
    const auto vertex = [&](std::int64_t x, std::int64_t y) {
        return std::uint32_t(y * columns_ + x);
    };
    for (std::int64_t y = 0; y < cells.rows; ++y) {
        for (std::int64_t x = 0; x < cells.columns; ++x) {
            if (cells.needed[std::size_t(y * cells.columns + x)] == 0) {
                continue;
            }
            const std::uint32_t v00 = vertex(x, y);
            const std::uint32_t v10 = vertex(x + 1, y);
            const std::uint32_t v11 = vertex(x + 1, y + 1);
            const std::uint32_t v01 = vertex(x, y + 1);
            // Counter-clockwise seen from +N, split along (i, j)-(i + 1, j + 1).
            indices_.insert(indices_.end(), {v00, v10, v11, v00, v11, v01});
            used[v00] = used[v10] = used[v11] = used[v01] = 1;
        }
    }
    const double s = grid.depth_scale;
    for (std::int64_t y = 0; y < rows; ++y) {
        for (std::int64_t x = 0; x < columns_; ++x) {
            const std::uint32_t k = vertex(x, y);
            if (used[k] == 0) {
                continue;  // not referenced by a triangle: Embree never reads it
            }
            const glm::dvec2 uv = vertex_uv(k);
            const double z = -(1.0 - double(grid.height(i0_ + x, j0_ + y))) * s;
            // The flat mesh shared by every azimuth is built in the (u, v, N) frame.
            const glm::dvec3 p = region.all_directions ? glm::dvec3(uv - region.centre, z)
                                                       : bend(region.flat_a(uv), region.flat_b(uv),
                                                              z, region.curvature);
            positions_[4 * std::size_t(k) + 0] = float(p.x);
            positions_[4 * std::size_t(k) + 1] = float(p.y);
            positions_[4 * std::size_t(k) + 2] = float(p.z);
        }
    }

    const RTCDevice d = device.get();
    scene_ = rtcNewScene(d);
    device.check("create a scene");
    try {
        rtcSetSceneFlags(scene_, kSceneFlags);
        rtcSetSceneBuildQuality(scene_, kBuildQuality);
        RTCGeometry geometry = rtcNewGeometry(d, RTC_GEOMETRY_TYPE_TRIANGLE);
        device.check("create the triangle geometry");
        rtcSetGeometryBuildQuality(geometry, kBuildQuality);
        rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                   positions_.data(), 0, 4 * sizeof(float),
                                   std::size_t(columns_ * rows));
        rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                   indices_.data(), 0, 3 * sizeof(std::uint32_t),
                                   indices_.size() / 3);
        rtcCommitGeometry(geometry);
        rtcAttachGeometry(scene_, geometry);
        rtcReleaseGeometry(geometry);
        device.check("set up a bake mesh");
        rtcCommitScene(scene_);
        device.check("build a bake mesh's BVH");
    } catch (...) {
        rtcReleaseScene(scene_);
        throw;
    }
}

BentMesh::~BentMesh() {
    rtcReleaseScene(scene_);
}

glm::dvec2 BentMesh::vertex_uv(std::uint32_t vertex) const {
    const std::int64_t x = std::int64_t(vertex) % columns_;
    const std::int64_t y = std::int64_t(vertex) / columns_;
    return glm::dvec2(double(i0_ + x), double(j0_ + y)) * grid_.cell;
}

glm::dvec2 BentMesh::flat_uv(std::uint32_t primitive, float u, float v) const {
    const std::uint32_t* t = &indices_[3 * std::size_t(primitive)];
    const double wu = double(u);
    const double wv = double(v);
    return vertex_uv(t[0]) * (1.0 - wu - wv) + vertex_uv(t[1]) * wu + vertex_uv(t[2]) * wv;
}

}  // namespace parallax::vdm_bake
