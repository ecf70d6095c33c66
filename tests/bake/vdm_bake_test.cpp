// The VDM bake on the flat base (curvature 0) against closed forms and independent
// computations: a constant height (t = 1 - D), a smooth height field marched along each ray on
// the same triangulated surface without Embree, the same rays traced through truth's own
// micro-mesh of the plane (the bake's flat surface IS truth's), the progress callback, and bad
// layouts.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "bake/vdm_bake.hpp"
#include "core/error.hpp"
#include "core/glsl_compat.hpp"
#include "truth/embree_bvh.hpp"
#include "truth/micro_mesh.hpp"
#include "truth/truth_scenes.hpp"

namespace parallax {
namespace {

constexpr double kPi = 3.14159265358979324;

Texture2D constant_texture(int size, float height) {
    return make_texture(ImageF(size, size, 4, height));
}

// A small layout: 16 texels, polar 0, 20, 40, 60, 80 degrees, 8 azimuths, curvatures 0 and 4.
VdmLayout small_layout(int size) {
    VdmLayout l;
    l.size = size;
    l.polar_count = 5;
    l.azimuth_count = 8;
    l.curvature_count = 2;  // c = 0 and c = max_curvature
    return l;
}

// D = d0: the detail surface is the plane z = -(1 - d0) s, so every ray meets it where its
// depth is (1 - d0) s: t = 1 - d0 at every texel, direction and azimuth.
TEST(VdmBakeFlat, ConstantHeightGivesOneMinusHeight) {
    for (const float d0 : {0.0f, 0.3f, 1.0f}) {
        VdmBakeOptions options;
        options.layout = small_layout(16);
        const VdmLayout& l = options.layout;
        VdmBakeStats stats;
        const VdmRawTable table = bake_vdm(constant_texture(16, d0), options, &stats);
        const int flat = l.curvature_count / 2 - 1;
        ASSERT_EQ(l.curvature(flat), 0.0f);
        double worst = 0.0;
        for (int texel = 0; texel < l.texel_count(); ++texel) {
            for (int j = 0; j < l.azimuth_count; ++j) {
                for (int k = 0; k < l.polar_count; ++k) {
                    const float t = table.at(texel, l.column(k, j, flat));
                    ASSERT_NE(t, kVdmNoHit) << "texel " << texel << " k " << k << " j " << j;
                    worst = std::max(worst, std::fabs(double(t) - (1.0 - double(d0))));
                }
                EXPECT_EQ(table.max_polar[std::size_t(texel) * l.silhouette_column_count() +
                                          l.silhouette_column(j, flat)],
                          float(0.5 * kPi));
            }
        }
        // Float rounding: vertices and rays in float at coordinates below 1.3 (ulp 1.2e-7),
        // Embree's barycentrics, over s tan θ >= 0.018 at θ_1 = 20°: a few 1e-6 (measured
        // 9e-7); a wrong depth, lift or reach would be off by 1e-3 or a miss.
        std::printf("d0 %.1f: worst |t - (1 - d0)| %.2g\n", double(d0), worst);
        EXPECT_LT(worst, 2e-5) << "d0 " << d0;
        EXPECT_GT(stats.rays, 0);
        EXPECT_EQ(stats.hits_after_miss, 0);
    }
}

// A smooth, periodic field steep enough that grazing rays pass over crests: the first hit
// matters.
float wavy(glm::vec2 uv) {
    const double u = uv.x;
    const double v = uv.y;
    return float(0.5 + 0.25 * std::sin(4.0 * kPi * u) + 0.2 * std::cos(2.0 * kPi * (u + v)));
}

// The micro-mesh's surface, written out independently of the bake: vertices at the texel
// corners (i, j) / n with D from textureLod there, each cell split along its (i, j)-(i+1, j+1)
// diagonal, linear on each triangle (docs/truth.md on the plane).
struct TriangulatedField {
    int n;
    std::vector<double> corners;  // [j * n + i], periodic
    double corner(long i, long j) const {
        const long w = ((i % n) + n) % n;
        const long h = ((j % n) + n) % n;
        return corners[std::size_t(h * n + w)];
    }
    double at(glm::dvec2 uv) const {
        const double x = uv.x * n;
        const double y = uv.y * n;
        const long i = long(std::floor(x));
        const long j = long(std::floor(y));
        const double fx = x - double(i);
        const double fy = y - double(j);
        const double h00 = corner(i, j);
        const double h11 = corner(i + 1, j + 1);
        if (fx >= fy) {  // triangle (00, 10, 11)
            return h00 + fx * (corner(i + 1, j) - h00) + fy * (h11 - corner(i + 1, j));
        }
        return h00 + fy * (corner(i, j + 1) - h00) + fx * (h11 - corner(i, j + 1));
    }
};

TriangulatedField triangulate(const Texture2D& texture, int n) {
    TriangulatedField f{n, std::vector<double>(std::size_t(n) * n)};
    const shader::sampler2D sampler{&texture};
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            const glm::vec2 uv(float(double(i) / n), float(double(j) / n));
            f.corners[std::size_t(j) * n + i] = shader::textureLod(sampler, uv, 0.0f).a;
        }
    }
    return f;
}

// t by marching the ray down through the shell in double: depth τ from 0 to s, uv(τ) = uv0 -
// τ tan θ w, the first τ where τ >= (1 - H(uv(τ))) s, bracketed by steps of 1/64 cell along
// the surface and refined by 60 bisections.
double marched_t(const TriangulatedField& f, glm::dvec2 uv0, double theta, double phi, double s) {
    if (theta == 0.0) {
        return 1.0 - f.at(uv0);
    }
    const glm::dvec2 w(std::cos(phi), std::sin(phi));
    const double slope = std::tan(theta);
    const auto gap = [&](double tau) { return tau - (1.0 - f.at(uv0 - tau * slope * w)) * s; };
    const double step = std::min(s / 2000.0, 1.0 / (64.0 * f.n * slope));
    double lo = 0.0;
    if (gap(lo) >= 0.0) {
        return 0.0;
    }
    double hi = lo;
    while (hi < s) {
        hi = std::min(s, lo + step);
        if (gap(hi) >= 0.0) {
            break;
        }
        lo = hi;
    }
    for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        (gap(mid) >= 0.0 ? hi : lo) = mid;
    }
    return hi / s;
}

Scene wavy_scene(int size, float depth_scale) {
    SceneDescription d;
    d.mesh = "plane";
    d.depth_scale = depth_scale;
    return testing::height_field_scene(d, size, wavy);
}

// Deep enough for the wavy field's crests to occlude.
constexpr float kWavyDepth = 0.15f;

VdmRawTable bake_wavy(const Scene& scene, int size) {
    VdmBakeOptions options;
    options.layout = small_layout(size);
    options.layout.depth_scale = kWavyDepth;
    return bake_vdm(scene.texture, options);
}

TEST(VdmBakeFlat, WavyFieldMatchesAMarchOfTheSameSurface) {
    constexpr int kSize = 32;
    const Scene scene = wavy_scene(kSize, kWavyDepth);
    const VdmRawTable table = bake_wavy(scene, kSize);
    const VdmLayout& l = table.layout;
    const TriangulatedField field = triangulate(scene.texture, kSize);
    const int flat = l.curvature_count / 2 - 1;
    double worst = 0.0;
    int compared = 0;
    // Every 3rd texel (a spread of positions in and across cells), every direction.
    for (int texel = 0; texel < l.texel_count(); texel += 3) {
        const glm::dvec2 uv0((texel % kSize + 0.5) / kSize, (texel / kSize + 0.5) / kSize);
        for (int j = 0; j < l.azimuth_count; ++j) {
            for (int k = 0; k < l.polar_count; ++k) {
                const float t = table.at(texel, l.column(k, j, flat));
                const double expected = marched_t(field, uv0, double(l.polar_angle(k)),
                                                  double(l.azimuth(j)), double(l.depth_scale));
                ASSERT_NE(t, kVdmNoHit);
                worst = std::max(worst, std::fabs(double(t) - expected));
                ++compared;
            }
        }
    }
    std::printf("worst |t - march| %.2g over %d rays\n", worst, compared);
    EXPECT_GT(compared, 5000);
    // Float vertices and Embree's float hit against the double march (the bisection is
    // exact to 1e-15): measured 5e-7. The march with the other cell diagonal differs by 0.55
    // (measured: half the twist, 4e-3, straight down, amplified where a grazing ray skims a
    // crest), so 1e-4 tells the triangulations apart.
    EXPECT_LT(worst, 1e-4);
}

// The same rays through truth's micro-mesh of the plane (2 x 2 world units, uv [0, 2]^2, one
// uv unit per world unit, x = u - 1, z = 1 - v, y = N) built by truth's own code at the bake's
// one vertex per texel: the bake's flat surface must be that micro-mesh. Origins move by (0.5, 0.5)
// uv into the plane's middle: 16 texels, so the vertices still lie on texel corners, and `wavy`
// (sin 4πu, cos 2π(u + v)) is periodic under that shift, so they see the same field. Rays whose
// bake hit lies within 0.02 uv of the plane's near edges, or in the last texel column or row before
// u = 2 or v = 2, are skipped: the plane ends there, and truth's strip zipper splits the last cell
// of every row along the other diagonal (micro_mesh.cpp, build_row: at i = r - 1 the parameters tie
// and the bottom row advances first), so the surfaces differ in those cells by design of truth.
TEST(VdmBakeFlat, FlatSurfaceIsTruthsSurface) {
    constexpr int kSize = 32;
    const Scene scene = wavy_scene(kSize, kWavyDepth);
    const VdmRawTable table = bake_wavy(scene, kSize);
    const VdmLayout& l = table.layout;
    const MicroMesh mesh = build_micro_mesh(scene, TruthOptions{1.0f});  // the bake's density
    const EmbreeBvh bvh(mesh);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    const int flat = l.curvature_count / 2 - 1;
    const double s = double(l.depth_scale);
    const double lift = 1e-5;  // world units above the top, along the view
    double worst = 0.0;
    int compared = 0;
    for (int texel = 0; texel < l.texel_count(); ++texel) {
        const glm::dvec2 uv0 =
            glm::dvec2((texel % kSize + 0.5) / kSize, (texel / kSize + 0.5) / kSize) + 0.5;
        for (int j = 0; j < l.azimuth_count; ++j) {
            const double phi = double(l.azimuth(j));
            const glm::dvec2 w(std::cos(phi), std::sin(phi));
            for (int k = 0; k < l.polar_count; ++k) {
                const double theta = double(l.polar_angle(k));
                const double t = double(table.at(texel, l.column(k, j, flat)));
                const glm::dvec2 uv_hit = uv0 - t * s * std::tan(theta) * w;
                if (std::min(uv_hit.x, uv_hit.y) < 0.02 ||
                    std::max(uv_hit.x, uv_hit.y) > 2.0 - 1.0 / kSize - 0.005) {
                    continue;
                }
                const glm::dvec3 view(std::sin(theta) * w.x, std::cos(theta),
                                      -std::sin(theta) * w.y);
                const glm::dvec3 origin = glm::dvec3(uv0.x - 1.0, 0.0, 1.0 - uv0.y) + lift * view;
                RTCRayHit rh{};
                rh.ray.org_x = float(origin.x);
                rh.ray.org_y = float(origin.y);
                rh.ray.org_z = float(origin.z);
                rh.ray.dir_x = float(-view.x);
                rh.ray.dir_y = float(-view.y);
                rh.ray.dir_z = float(-view.z);
                rh.ray.tfar = 10.0f;
                rh.ray.mask = 0xFFFFFFFFu;
                rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                rtcIntersect1(bvh.scene(), &context, &rh);
                ASSERT_NE(rh.hit.geomID, RTC_INVALID_GEOMETRY_ID);
                double truth_t = 0.0;
                if (theta == 0.0) {
                    truth_t = (double(rh.ray.tfar) - lift) / s;
                } else {
                    const glm::vec2 hit =
                        mesh.base_varyings(mesh.base_point(rh.hit.primID, rh.hit.u, rh.hit.v)).uv;
                    truth_t = glm::dot(uv0 - glm::dvec2(hit), w) / (s * std::tan(theta));
                }
                worst = std::max(worst, std::fabs(t - truth_t));
                ++compared;
            }
        }
    }
    std::printf("worst |t - truth| %.2g over %d rays\n", worst, compared);
    EXPECT_GT(compared, 30000);
    // Both in float, at world coordinates up to 1.5 (ulp 1.2e-7) and truth's hit uv
    // interpolated in float: a few 1e-6 uv over s tan θ >= 0.055: measured 4e-6. A different
    // vertex placement or diagonal fails it by an order of magnitude (the march test above).
    EXPECT_LT(worst, 1e-4);
}

TEST(VdmBakeProgress, ReportsOnTheCallingThreadUpToOne) {
    VdmBakeOptions options;
    options.layout = small_layout(32);
    options.layout.azimuth_count = 16;
    std::vector<double> fractions;
    const std::thread::id caller = std::this_thread::get_id();
    bool other_thread = false;
    options.progress = [&](double f) {
        other_thread = other_thread || std::this_thread::get_id() != caller;
        fractions.push_back(f);
    };
    bake_vdm(constant_texture(32, 0.5f), options);
    EXPECT_FALSE(other_thread);
    ASSERT_FALSE(fractions.empty());
    EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
    EXPECT_EQ(fractions.back(), 1.0);
    EXPECT_GE(fractions.front(), 0.0);
}

TEST(VdmBakeProgress, AnExceptionFromTheCallbackStopsTheBake) {
    VdmBakeOptions options;
    options.layout = small_layout(32);
    options.progress = [](double) { throw Error("cancelled"); };
    EXPECT_THROW(bake_vdm(constant_texture(32, 0.5f), options), Error);
}

// Each bad layout throws parallax::Error whose message names the flag.
TEST(VdmBakeValidate, BadLayoutsNameTheirFlag) {
    struct Case {
        const char* flag;
        void (*edit)(VdmLayout&);
    };
    const Case cases[] = {
        {"--table-size", [](VdmLayout& l) { l.size = 4; }},
        {"--table-size", [](VdmLayout& l) { l.size = 2048; }},
        {"--polar", [](VdmLayout& l) { l.polar_count = 1; }},
        {"--polar", [](VdmLayout& l) { l.polar_count = 65; }},
        {"--azimuths", [](VdmLayout& l) { l.azimuth_count = 3; }},
        {"--azimuths", [](VdmLayout& l) { l.azimuth_count = 257; }},
        {"--curvatures", [](VdmLayout& l) { l.curvature_count = 5; }},
        {"--curvatures", [](VdmLayout& l) { l.curvature_count = 0; }},
        {"--curvatures", [](VdmLayout& l) { l.curvature_count = 66; }},
        {"--max-polar", [](VdmLayout& l) { l.max_polar = 0.0f; }},
        {"--max-polar", [](VdmLayout& l) { l.max_polar = 1.56f; }},  // 89.4°
        {"--max-polar", [](VdmLayout& l) { l.max_polar = std::nanf(""); }},
        {"--max-curvature", [](VdmLayout& l) { l.max_curvature = 0.0f; }},
        {"--max-curvature", [](VdmLayout& l) { l.max_curvature = 65.0f; }},
        {"--depth-scale", [](VdmLayout& l) { l.depth_scale = 0.0f; }},
        {"--depth-scale", [](VdmLayout& l) { l.depth_scale = 1.5f; }},
        // 1024^2 texels x 32 x 64 x 32 columns x 4 bytes = 275 GB.
        {"--table-size 1024",
         [](VdmLayout& l) {
             l.size = 1024;
             l.polar_count = 32;
             l.azimuth_count = 64;
             l.curvature_count = 32;
         }},
        // c s = 3.2: the convex shell is deeper than its radius of curvature.
        {"--max-curvature 64", [](VdmLayout& l) { l.max_curvature = 64.0f; }},
        // Texels of 1/8 uv on a cylinder of radius 1/4: no slab holds a texel.
        {"--max-curvature 4", [](VdmLayout& l) { l.size = 8; }},
    };
    for (const Case& c : cases) {
        VdmLayout layout;
        c.edit(layout);
        try {
            validate(layout);
            ADD_FAILURE() << "accepted a bad layout for " << c.flag;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(c.flag), std::string::npos) << e.what();
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
        }
    }
    EXPECT_NO_THROW(validate(VdmLayout{}));
    VdmLayout edge;
    edge.max_polar = float(89.0 * kPi / 180.0);
    EXPECT_NO_THROW(validate(edge));
}

TEST(VdmBakeValidate, TheBakeRefusesAnUnreachableMesh) {
    // --depth-scale 1 at --max-polar 89°: rays travel 57 uv, a mesh of 3e9 triangles at 256.
    VdmBakeOptions options;
    options.layout.size = 256;
    options.layout.depth_scale = 1.0f;
    options.layout.max_curvature = 0.25f;
    options.layout.max_polar = float(89.0 * kPi / 180.0);
    try {
        bake_vdm(constant_texture(8, 0.5f), options);
        ADD_FAILURE() << "baked an unreachable mesh";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("--max-polar"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace parallax
