// The VDM bake on bent bases against the closed form of a circle: with a constant height the
// detail surface across the bend is a circle of radius R - h (convex, centre below) or R + h
// (concave, centre on the eye's side) about the top's circle of radius R = 1 / |c|, h = (1 - D)
// s. This tests the bend, the slabs, the reach and the silhouette bisection together.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <gtest/gtest.h>

#include "bake/vdm_bake.hpp"

namespace parallax {
namespace {

constexpr double kPi = 3.14159265358979324;

// The ray from the top at angle θ to the inward normal (toward the detail), as the bake casts
// it, meets the circle of radius rho at distance d; the hit's angle ψ about the centre, seen
// from the origin, times R is the arclength Δ on the top, and t = Δ / (s tan θ)
// (vdm_table.hpp). Convex: |P0 + d dir - C|^2 = R^2 - 2 R d cos θ + d^2; concave: + 2 R d cos θ.
// nullopt: the ray passes above the circle (convex, R sin θ > rho) and leaves the shell.
struct CircleHit {
    double t = 0.0;
    double cos_incidence = 1.0;  // between the ray and the circle's normal at the hit
};
std::optional<CircleHit> circle_hit(double c, double s, double h, double theta) {
    if (c == 0.0 || theta == 0.0) {
        return CircleHit{h / s, 1.0};
    }
    const double r = 1.0 / std::fabs(c);
    const double rho = c > 0.0 ? r - h : r + h;
    const double closest = r * std::sin(theta);  // the ray line's distance from the centre
    if (closest > rho) {
        return std::nullopt;
    }
    const double root = std::sqrt(rho * rho - closest * closest);
    const double d = c > 0.0 ? r * std::cos(theta) - root : -r * std::cos(theta) + root;
    const double along = c > 0.0 ? r - d * std::cos(theta) : r + d * std::cos(theta);
    const double psi = std::atan2(d * std::sin(theta), along);
    return CircleHit{r * psi / (s * std::tan(theta)), root / rho};
}

// c in {-8/3, -4/3, 0, 4/3, 8/3, 4}, polar 0, 16, ..., 80 degrees, azimuths every 60 degrees
// (axis-aligned and oblique bends), 64 texels.
VdmLayout curved_layout() {
    VdmLayout l;
    l.size = 64;
    l.polar_count = 6;
    l.azimuth_count = 6;
    l.curvature_count = 6;
    l.max_curvature = 4.0f;
    l.depth_scale = 0.05f;
    return l;
}

TEST(VdmBakeCurved, ConstantHeightMatchesTheCircle) {
    for (const float d0 : {0.4f, 0.9f}) {
        VdmBakeOptions options;
        options.layout = curved_layout();
        const VdmLayout& l = options.layout;
        VdmBakeStats stats;
        const VdmRawTable table = bake_vdm(make_texture(ImageF(64, 64, 4, d0)), options, &stats);
        const double s = double(l.depth_scale);
        const double h = (1.0 - double(d0)) * s;
        // Facets: every vertex lies on the circle of radius rho; a chord of it of length L
        // (at most the cell diagonal sqrt(2) / 64 of flat arclength, times rho / R across the
        // bend) lies inside it, toward the centre, by up to L^2 / (8 rho); and the facet's
        // linear uv departs from the angle of its points by at most L (|c| L)^2 / 8 of
        // arclength.
        const double diagonal = std::sqrt(2.0) / double(l.size);
        int compared = 0;
        int silhouettes = 0;
        double worst_ratio = 0.0;  // error / tolerance, reported
        for (int i = 0; i < l.curvature_count; ++i) {
            const double c = double(l.curvature(i));
            const double r = c == 0.0 ? HUGE_VAL : 1.0 / std::fabs(c);
            const double rho = c > 0.0 ? r - h : r + h;
            const double chord = c == 0.0 ? diagonal : diagonal * std::max(1.0, rho / r);
            const double sag = c == 0.0 ? 0.0 : chord * chord / (8.0 * rho);
            const double uv_skew = chord * (c * chord) * (c * chord) / 8.0;
            // The facets' circle, moved toward the centre by the sag: deeper on a convex base,
            // shallower on a concave one.
            const double h_facets = c > 0.0 ? h + sag : h - sag;
            for (int texel = 0; texel < l.texel_count(); texel += 3) {
                for (int j = 0; j < l.azimuth_count; ++j) {
                    for (int k = 0; k < l.polar_count; ++k) {
                        const double theta = double(l.polar_angle(k));
                        const float t = table.at(texel, l.column(k, j, i));
                        // The same closed form with the facets' circle: rays that
                        // hit one and miss the other graze the facets and may go either way.
                        const auto exact = circle_hit(c, s, h, theta);
                        const auto facets = circle_hit(c, s, h_facets, theta);
                        if (!exact && !facets) {
                            EXPECT_EQ(t, kVdmNoHit) << "c " << c << " θ " << theta;
                            continue;
                        }
                        if (!exact || !facets || facets->cos_incidence < 0.2) {
                            continue;  // grazing: the silhouette test below covers it
                        }
                        ASSERT_NE(t, kVdmNoHit) << "c " << c << " θ " << theta << " j " << j;
                        // A radial shift of the surface by `sag` moves the hit along the ray
                        // by sag / cos(incidence) to first order (x 1.5 for the circle's own
                        // bend along the ray at incidences down to 0.2), and its angle about
                        // the centre by that over the hit's radius: R / (rho - sag) of
                        // arclength on the top. The float rounding of the bake (2e-5 in t,
                        // the flat test) comes on top.
                        const double arclength =
                            (c == 0.0 ? 0.0 : 1.5 * sag / facets->cos_incidence * r / (rho - sag)) +
                            uv_skew;
                        const double tolerance =
                            (theta == 0.0 ? sag / s : arclength / (s * std::tan(theta))) + 5e-5;
                        const double error = std::fabs(double(t) - exact->t);
                        worst_ratio = std::max(worst_ratio, error / tolerance);
                        EXPECT_LE(error, tolerance)
                            << "c " << c << " θ " << theta << " j " << j << " texel " << texel
                            << " t " << t << " expected " << exact->t;
                        ++compared;
                    }
                    // θ_max: π/2 unless convex; else the mesh's silhouette angle lies between
                    // the circle's, asin(rho / R), and the facets' circle's, and the bisection
                    // returns the last hit, at most one step (the bracket / 2^6) below it.
                    const float max_polar =
                        table.max_polar[std::size_t(texel) * l.silhouette_column_count() +
                                        l.silhouette_column(j, i)];
                    if (c <= 0.0) {
                        EXPECT_EQ(max_polar, float(0.5 * kPi));
                        continue;
                    }
                    const double upper = std::asin(rho / r);
                    const double lower = std::asin((rho - sag) / r);
                    // The bracket: between polar samples, or from max_polar to π/2.
                    const double bracket =
                        std::max(double(l.polar_angle(1)), 0.5 * kPi - double(l.max_polar));
                    const double step = bracket / 64.0;
                    EXPECT_LE(double(max_polar), upper + 1e-6) << "c " << c << " texel " << texel;
                    EXPECT_GE(double(max_polar), lower - step - 1e-6)
                        << "c " << c << " texel " << texel;
                    ++silhouettes;
                }
            }
        }
        std::printf("d0 %.2f: worst error / tolerance %.3f over %d rays\n", double(d0), worst_ratio,
                    compared);
        EXPECT_GT(compared, 50000);
        EXPECT_GT(silhouettes, 3000);
        EXPECT_GT(stats.bvh_builds, 5 * 6);  // slabs at the strongest curvatures
        EXPECT_EQ(stats.hits_after_miss, 0);
    }
}

// Convex rays miss exactly beyond the circle's silhouette: with a deep, strongly curved shell
// (R = 1/4, h = 0.045) most polar samples beyond asin((R - h) / R) = 55° leave the shell.
TEST(VdmBakeCurved, ConvexGrazingRaysMiss) {
    VdmBakeOptions options;
    options.layout = curved_layout();
    options.layout.polar_count = 9;  // every 10°
    const VdmLayout& l = options.layout;
    const VdmRawTable table = bake_vdm(make_texture(ImageF(64, 64, 4, 0.1f)), options);
    const int most_convex = l.curvature_count - 1;
    ASSERT_EQ(l.curvature(most_convex), 4.0f);
    int misses = 0;
    for (int texel = 0; texel < l.texel_count(); ++texel) {
        for (int j = 0; j < l.azimuth_count; ++j) {
            for (int k = 6; k < l.polar_count; ++k) {  // 60°, 70°, 80°
                misses += table.at(texel, l.column(k, j, most_convex)) == kVdmNoHit ? 1 : 0;
            }
        }
    }
    EXPECT_EQ(misses, l.texel_count() * l.azimuth_count * 3);
}

}  // namespace
}  // namespace parallax
