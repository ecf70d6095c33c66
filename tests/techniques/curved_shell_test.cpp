// The searches (steep, pom, relief, secant, sphere-trace; maxmip, cone, relaxed-cone) in a shell
// curved with the base surface (shaders/common/curved_shell.glsl, docs/techniques/silhouettes.md),
// through shader::trace as the CPU renderer calls it, each with its baked data. In the
// curved shell the ray's height at depth fraction t is H(t) = 1 - t + c t^2 with c = s (w^T II w) /
// 2, w = -v.xy / v.z; on a constant height D0 it meets the field at the smaller root of c t^2 - t +
// (1 - D0) = 0, and not at all where that has no real root: those closed forms are what the tests
// hold the searches to. curved_shell_exact_test.cpp holds the exact ones to the converged ray on
// random and thin fields.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/shared_code.hpp"
#include "support/exact_search_data.hpp"
#include "support/height_fields.hpp"
#include "support/small_distance.hpp"

namespace parallax::shader {
namespace {

using testing::height_texture;
using testing::view_from_angles;

constexpr Technique kSearches[] = {Technique::steep,  Technique::pom,          Technique::relief,
                                   Technique::secant, Technique::sphere_trace, Technique::maxmip,
                                   Technique::cone,   Technique::relaxed_cone};

// The exact ones: the ray's first point on the bilinear field, not a step's.
bool exact(Technique t) {
    return t == Technique::maxmip || t == Technique::cone || t == Technique::relaxed_cone;
}

// The most a search may fetch here (32 layers, 16 refinement steps; the exact ones' bounds).
int fetch_bound(Technique t) {
    switch (t) {
        case Technique::maxmip:
            return MAX_MAXMIP_STEPS;
        case Technique::cone:
            return 2 * MAX_CONE_STEPS;
        case Technique::relaxed_cone:
            return 2 * MAX_CONE_STEPS + MAX_RELAXED_HALVINGS;
        default:
            // n <= max_layers = 32 samples after the first, 16 refinement steps, and
            // sphere-trace's one volume read past its steps.
            return 32 + 2 + MAX_REFINEMENT_STEPS;
    }
}

// A field with its distance volume (sphere-trace's, baked for depth 0.05 with the default
// slices) and the exact searches' pyramid and cone maps; the marches read the field alone.
struct Field {
    Texture2D texture;
    testing::ExactSearchData exact;
    std::shared_ptr<const DistanceTextures> volume;
    BakedData baked{};
    explicit Field(Texture2D t)
        : texture(std::move(t)),
          exact(texture),
          volume(testing::small_distance(texture, 0, 0.05f, DistanceBakeOptions{}.slices)),
          baked(exact.baked) {
        volume->attach(baked);
    }
    TraceResult trace(Technique t, vec2 uv, vec3 v, const TechniqueParams& p) const {
        return shader::trace(t, sampler2D{&texture}, uv, v, p, baked);
    }
};

TechniqueParams params(float depth_scale, int refinement_steps, int silhouettes, vec3 shape) {
    TechniqueParams p{};
    p.depth_scale = depth_scale;
    p.min_layers = 8;
    p.max_layers = 32;
    p.refinement_steps = refinement_steps;
    p.iterations = 4;
    p.silhouettes = silhouettes;
    p.shape_ts = shape;
    return p;
}

std::vector<vec3> views() {
    std::vector<vec3> v{vec3(0.0f, 0.0f, 1.0f)};
    for (double e : {60.0, 30.0, 15.0, 5.0, 2.0}) {
        for (double a : {0.0, 37.0, 90.0, 143.0, 210.0, 290.0}) {
            v.push_back(view_from_angles(e, a));
        }
    }
    return v;
}

// A flat base (II = 0) bends nothing: the curved shell's march is the flat one, bit for bit, and
// the flat shell ignores the base's shape. One-texel posts (the thin features) and smooth noise.
TEST(CurvedShell, FlatBaseMarchesAsTheFlatShell) {
    std::mt19937 rng(7);
    const Field posts(testing::one_texel_posts(64, rng));
    const Field smooth(height_texture(64, [](int x, int y) {
        return 0.5f + 0.4f * std::sin(0.3f * float(x)) * std::cos(0.2f * float(y));
    }));
    int compared = 0;
    for (const Field* field : {&posts, &smooth}) {
        for (const Technique t : kSearches) {
            for (const vec3& v : views()) {
                for (const vec2& uv : {vec2(0.31f, 0.62f), vec2(0.9f, 0.05f)}) {
                    const TraceResult flat =
                        field->trace(t, uv, v, params(0.05f, 5, 0, vec3(0.0f)));
                    const TraceResult curved =
                        field->trace(t, uv, v, params(0.05f, 5, 1, vec3(0.0f)));
                    const TraceResult shaped =
                        field->trace(t, uv, v, params(0.05f, 5, 0, vec3(2.0f, 0.5f, 1.0f)));
                    for (const TraceResult& r : {curved, shaped}) {
                        EXPECT_EQ(r.uv.x, flat.uv.x);
                        EXPECT_EQ(r.uv.y, flat.uv.y);
                        EXPECT_EQ(r.height, flat.height);
                        EXPECT_EQ(r.depth, flat.depth);
                        EXPECT_EQ(r.fetches, flat.fetches);
                        EXPECT_TRUE(r.hit);
                    }
                    compared += 1;
                }
            }
        }
    }
    EXPECT_EQ(compared, 2 * 8 * 31 * 2);
}

// On a constant height D0 every sample of the ray is above the field wherever its lowest point,
// 1 - 1/(4c), is (c > 0): then the marches must miss, exactly. Where the ray dips below D0 over
// more than one step of the march, some sample lies in the dip and they must hit, at the
// closed-form root t* = 2 a / (1 + sqrt(1 - 4 c a)), a = 1 - D0: relief with 16 binary steps (and
// sphere-trace, whose answer is relief's) to within 2^-16 of a step (1e-4 of t leaves room for
// float rounding of the layer sums); steep's sample below and pom's and secant's chord within one
// step. The exact searches need no sample in the dip: they hit wherever the root is real, to 1e-4
// of t. Convex, concave and saddle bases, the sphere's II (1.05 per uv) and a tighter one.
TEST(CurvedShell, ConstantHeightMeetsTheClosedForm) {
    const float s = 0.05f;
    int hits = 0, misses = 0, skipped = 0;
    for (const float d0 : {0.0f, 0.5f, 0.9f}) {
        const Field field(height_texture(64, [&](int, int) { return d0; }));
        for (const vec3& shape : {vec3(1.05f, 0.0f, 1.05f), vec3(4.4f, 0.0f, 4.4f),
                                  vec3(-2.0f, 0.0f, -2.0f), vec3(2.0f, 0.7f, -2.0f)}) {
            for (const vec3& view : views()) {
                const vec3 v = glm::normalize(view);
                const double wx = -v.x / v.z, wy = -v.y / v.z;
                const double c =
                    0.5 * s * (shape.x * wx * wx + 2.0 * shape.y * wx * wy + shape.z * wy * wy);
                const double a = 1.0 - d0;
                const double discriminant = 1.0 - 4.0 * c * a;
                const double ray_length =
                    c > 0.25 ? 1.0 / c : 2.0 / (1.0 + std::sqrt(1.0 - 4.0 * c));
                const vec2 uv0(0.4f, 0.3f);
                for (const Technique t : kSearches) {
                    const TechniqueParams p = params(s, 16, 1, shape);
                    const TraceResult r = field.trace(t, uv0, v, p);
                    const std::string where = std::string(technique_info(t).name) +
                                              " D0=" + std::to_string(d0) +
                                              " c=" + std::to_string(c);
                    if (std::abs(discriminant) < 1e-3) {
                        ++skipped;  // a ray grazing D0: float rounding decides
                        continue;
                    }
                    if (discriminant < 0.0) {
                        EXPECT_FALSE(r.hit) << where;
                        ++misses;
                        continue;
                    }
                    const int n = int(glm::mix(32.0f, 8.0f, v.z) + 0.5f);
                    const double step = ray_length / n;
                    const double dip = c > 0.0 ? std::sqrt(discriminant) / c : 1e30;
                    if (!exact(t) && dip < 1.01 * step) {
                        ++skipped;  // the dip may fall between two samples
                        continue;
                    }
                    const double root = 2.0 * a / (1.0 + std::sqrt(discriminant));
                    ASSERT_TRUE(r.hit) << where;
                    ++hits;
                    const bool bisected =
                        t == Technique::relief || t == Technique::sphere_trace || exact(t);
                    const double tolerance = bisected ? 1e-4 : step + 1e-4;
                    EXPECT_NEAR(r.depth, root, tolerance) << where;
                    const vec2 expected = uv0 + float(r.depth) * vec2(wx * s, wy * s);
                    EXPECT_NEAR(r.uv.x, expected.x, 1e-5) << where;
                    EXPECT_NEAR(r.uv.y, expected.y, 1e-5) << where;
                    if (bisected) {
                        EXPECT_NEAR(r.height, d0, 1e-3) << where;
                    }
                }
            }
        }
    }
    std::printf("constant heights: %d hits, %d misses, %d grazing cases skipped\n", hits, misses,
                skipped);
    EXPECT_GT(hits, 500);
    EXPECT_GT(misses, 100);
    EXPECT_LT(skipped, hits / 4);
}

// A field that reaches the top everywhere is met at the first sample: no base discards it.
TEST(CurvedShell, AFieldAtTheTopIsNeverMissed) {
    const Field top(height_texture(16, [](int, int) { return 1.0f; }));
    for (const Technique t : kSearches) {
        for (const vec3& v : views()) {
            const TraceResult r =
                top.trace(t, vec2(0.5f), v, params(0.05f, 5, 1, vec3(50.0f, 0.0f, 50.0f)));
            EXPECT_TRUE(r.hit) << technique_info(t).name;
            // sphere-trace reads the volume once first (its bound there is 0: no step); maxmip
            // reads a node per level down to the cell, cone a cone and the cell's corners.
            if (!exact(t)) {
                EXPECT_EQ(r.fetches, t == Technique::sphere_trace ? 2 : 1)
                    << technique_info(t).name;
            }
            EXPECT_EQ(r.depth, 0.0f) << technique_info(t).name;
        }
    }
}

// Any base and view, down to edge-on and back-facing, any depth: finite, bounded, in range.
TEST(CurvedShell, AnyBaseAndViewIsBoundedAndFinite) {
    std::mt19937 rng(11);
    const Field posts(testing::one_texel_posts(64, rng));
    const Field zero(height_texture(16, [](int, int) { return 0.0f; }));
    std::vector<vec3> all_views = views();
    for (const vec3& v : {vec3(1.0f, 0.0f, 0.0f), vec3(0.0f, 1.0f, -0.3f), vec3(0.0f, 0.0f, -1.0f),
                          glm::normalize(vec3(1.0f, 1.0f, 1e-4f))}) {
        all_views.push_back(v);
    }
    int misses = 0, runs = 0;
    for (const Field* field : {&posts, &zero}) {
        for (const Technique t : kSearches) {
            for (const vec3& shape :
                 {vec3(1.0f, 0.0f, 1.0f), vec3(-1.0f, 0.0f, -1.0f), vec3(3.0f, 2.0f, -3.0f),
                  vec3(1e6f, 0.0f, 1e6f), vec3(-1e6f, 3e5f, -1e6f), vec3(1e-30f)}) {
                for (const vec3& v : all_views) {
                    for (const float s : {0.0f, 1e-6f, 0.05f, 10.0f}) {
                        const TraceResult r =
                            field->trace(t, vec2(0.3f, 0.7f), v, params(s, 1000, 1, shape));
                        const std::string where =
                            std::string(technique_info(t).name) + " s=" + std::to_string(s);
                        EXPECT_TRUE(std::isfinite(r.uv.x) && std::isfinite(r.uv.y)) << where;
                        EXPECT_GE(r.height, 0.0f) << where;
                        EXPECT_LE(r.height, 1.0f) << where;
                        EXPECT_TRUE(std::isfinite(r.depth) && r.depth >= 0.0f) << where;
                        EXPECT_LE(r.fetches, fetch_bound(t)) << where;
                        misses += !r.hit;
                        runs += 1;
                    }
                }
            }
        }
    }
    std::printf("%d of %d rays missed\n", misses, runs);
    EXPECT_GT(misses, 0);  // convex bases at grazing views do discard
}

}  // namespace
}  // namespace parallax::shader
