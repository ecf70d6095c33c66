// The geometry of the VDM bake (docs/techniques/vdm_bake.md): the material's height field as a
// micro-mesh in texture space (uv units), bent over a cylinder of curvature c along the view's
// azimuth, in an Embree BVH, and the bounds that say how far a bake ray can travel.
//
// Flat coordinates of a point: a = arclength along the bend direction w = (cos φ, sin φ) (uv
// units, measured from the mesh's own origin), b along w⊥ = (-sin φ, cos φ), z = height above
// the top surface (z = -(1 - D) s on the detail surface). bend() maps them onto the cylinder in
// the frame (w, w⊥, N) of the origin a = 0; the map is isometric on every sheet z = const up to
// the factor 1 + c z (the cylinder is developable), so the texture lies on the top without
// stretching.
#pragma once

#include <cstdint>
#include <vector>

#include <embree3/rtcore.h>

#include "core/glm_config.hpp"
#include "core/texture.hpp"
#include "embree/embree_device.hpp"

namespace parallax::vdm_bake {

// sin(x) / x, stable at 0 (the series to x^4 is exact in double below |x| = 1e-3).
double sinc(double x);

// (a, b, z) -> (sin(c a) / c + z sin(c a), b, (cos(c a) - 1) / c + z cos(c a)): the point at
// arclength a along the top of a cylinder of curvature c (convex positive: the centre lies at
// -N / c), z above its top. Reduces to (a, b, z) at c = 0 without dividing by c.
glm::dvec3 bend(double a, double b, double z, double c);

// The unit tangent X' = dP/da and normal N' of the top at arclength a (frame (w, w⊥, N)).
struct LocalFrame {
    glm::dvec3 tangent;
    glm::dvec3 normal;
};
LocalFrame frame_at(double a, double c);

// The periodic grid of micro-vertex heights: vertex (i, j) sits at uv (i, j) / n, n =
// vertices_per_texel * size, so with one vertex per texel the vertices are the table texels'
// corners, as truth's micro-mesh places them on the plane (docs/truth.md: segments of
// 1 / vertices_per_texel texel from the corner uv 0). D is the alpha of textureLod at the
// vertex's uv (repeat wrap: the material tiles), like truth's displacement.
struct HeightGrid {
    int n = 0;                   // vertices per uv unit (and per period) along u and v
    double cell = 0.0;           // 1 / n, uv units
    double depth_scale = 0.0;    // s, uv units
    std::vector<float> heights;  // D at [j * n + i], j along v

    float height(std::int64_t i, std::int64_t j) const;  // any i, j: wrapped
};
HeightGrid make_height_grid(const Texture2D& material, int size, int vertices_per_texel,
                            double depth_scale);

// How far below the nominal shell (uv units) the facets may reach: a chord of length L over a
// circle of radius rho sags L^2 / (8 rho) inside it, and the longest edge of a cell's triangles
// is its diagonal, sqrt(2) * cell. The bottom of the shell (radius 1/c - s on a convex base)
// sags most. Plus 1e-6 uv for float rounding of the vertices.
double facet_sag(double curvature, double cell, double depth_scale);

// The distance along a bake ray from its origin on the top to where it leaves the shell of
// depth `depth` (uv units, the shell's depth plus the facets' sag): the bottom, or on a convex
// base the top again if it passes above the bottom circle (then 2 R cos θ, the chord).
double ray_reach(double curvature, double depth, double theta);

// The largest arclength along the top (toward -w) between a ray's origin and any point of it
// within ray_reach, over θ in [0, max_theta] (flat and concave: only the polar samples are
// cast) or [0, π/2) (convex: the silhouette bisection goes up to grazing).
//   flat:    depth tan(max_theta)
//   convex:  R * 2 acos((R - depth) / R), the chord tangent to the bottom circle
//   concave: R * atan2(d sin θ, R + d cos θ) at θ = max_theta, d = ray_reach
double reach_arclength(double curvature, double depth, double max_theta);

// Where a mesh is needed: rays start at points p of the texel centres' hull [lo, hi]^2 whose
// a = dot(p - centre, w) - a_offset is in [a_lo, a_hi], and travel toward -w by at most
// `reach` of arclength; every cell within `margin` of that swept set is meshed. With
// all_directions (the flat base, shared by every azimuth) rays may travel any way: the hull
// grown by reach + margin on every side.
struct MeshRegion {
    double curvature = 0.0;
    glm::dvec2 w{1.0, 0.0};       // bend direction in uv
    glm::dvec2 centre{0.5, 0.5};  // uv where a = a_offset, b = 0
    double a_offset = 0.0;        // a of the mesh origin (a = 0 of bend) from the centre
    double hull_lo = 0.0;         // the texel centres' hull, uv (same for u and v)
    double hull_hi = 1.0;
    double a_lo = 0.0;  // the slab's ray origins (mesh-origin a)
    double a_hi = 0.0;
    double reach = 0.0;   // arclength, uv units
    double margin = 0.0;  // uv units
    bool all_directions = false;

    glm::dvec2 w_perp() const { return glm::dvec2(-w.y, w.x); }
    double flat_a(glm::dvec2 uv) const { return glm::dot(uv - centre, w) - a_offset; }
    double flat_b(glm::dvec2 uv) const { return glm::dot(uv - centre, w_perp()); }
};

// The bent micro-mesh of one region in a BVH. Vertices form the region's bounding grid (index
// (j - j0) * columns + (i - i0)); only the cells of the region are triangulated, each split
// along its (i, j)-(i + 1, j + 1) diagonal like the plane's base quad (mesh_shapes.cpp), whose
// regular barycentric micro-grid truth cuts with edges parallel to it.
class BentMesh {
  public:
    BentMesh(const EmbreeDevice& device, const HeightGrid& grid, const MeshRegion& region);
    ~BentMesh();
    BentMesh(const BentMesh&) = delete;
    BentMesh& operator=(const BentMesh&) = delete;

    RTCScene scene() const { return scene_; }
    std::int64_t triangle_count() const { return std::int64_t(indices_.size() / 3); }
    // The flat uv of a point of triangle `primitive` with Embree's barycentrics (u, v): the
    // vertices' uv blended with weights 1 - u - v, u, v.
    glm::dvec2 flat_uv(std::uint32_t primitive, float u, float v) const;

  private:
    glm::dvec2 vertex_uv(std::uint32_t vertex) const;

    const HeightGrid& grid_;
    std::int64_t i0_ = 0;
    std::int64_t j0_ = 0;
    std::int64_t columns_ = 0;
    std::vector<float> positions_;  // 4 floats per vertex (xyz + padding for 16-byte loads)
    std::vector<std::uint32_t> indices_;
    RTCScene scene_ = nullptr;
};

// Cells (i, j) covering [i, i + 1] x [j, j + 1] / n that a region needs: the bounding range and
// a mask, exposed for the tests.
struct RegionCells {
    std::int64_t i0 = 0, j0 = 0, columns = 0, rows = 0;  // cells [i0, i0 + columns) x ...
    std::vector<std::uint8_t> needed;                    // [(j - j0) * columns + (i - i0)]
    std::int64_t count = 0;
};
RegionCells region_cells(const MeshRegion& region, double cell);

}  // namespace parallax::vdm_bake
