// The techniques of shaders/techniques/ against closed-form answers on synthetic height fields,
// through parallax::shader::trace, the same entry point the CPU renderer uses.
//
// Notation (docs/conventions.md): v is the unit view vector in texture space, s the depth scale,
// D the height (1 = top of the shell). The ray from the top at uv0 reaches depth fraction t
// (t = 0 at the top, 1 at the bottom of the shell) at uv0 + t * F with F = -v.xy / v.z * s,
// where the ray's height is 1 - t; it hits the field at the first t with 1 - t <= D(uv0 + t F).
// Errors are measured in texels of the 256x256 textures used here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "core/shared_code.hpp"
#include "core/texture.hpp"

namespace parallax::shader {
namespace {

constexpr int kSize = 256;
constexpr double kPi = 3.14159265358979323846;

// A 4-channel material of kSize^2 texels whose height (channel 3) at texel centre (u, v) is
// height(u, v); the colour channels hold 0.5. Rows are placed so that after make_texture's row
// flip texel row y is at v = (y + 0.5) / kSize.
Texture2D height_texture(const std::function<double(double, double)>& height, Wrap wrap) {
    ImageF image(kSize, kSize, 4, 0.5f);
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            const double u = (x + 0.5) / kSize;
            const double v = (y + 0.5) / kSize;
            image.at(x, kSize - 1 - y, 3) = float(height(u, v));
        }
    }
    return make_texture(image, wrap);
}

// The planar ramp D = a + bu u + bv v (a function of both u and v, so a wrong row flip shows).
constexpr double kA = 0.35, kBu = 0.3, kBv = -0.2;
double ramp(double u, double v) {
    return kA + kBu * u + kBv * v;
}

// A smooth bump field, periodic on [0,1]^2 (used with repeat): slopes up to 0.3 * 2 pi * 3 ~ 5.7
// per uv, i.e. 16 degrees at s = 0.05; wavelengths of 85 and 128 texels, so the bilinear field is
// smooth at the scale of the layers.
double sine_bump(double u, double v) {
    return 0.5 + 0.3 * std::sin(2 * kPi * 3 * u) * std::sin(2 * kPi * 2 * v);
}

vec3 view_from_angles(double elevation_deg, double azimuth_deg) {
    const double e = elevation_deg * kPi / 180, a = azimuth_deg * kPi / 180;
    return vec3(float(std::cos(e) * std::cos(a)), float(std::cos(e) * std::sin(a)),
                float(std::sin(e)));
}

struct View {
    double elevation;
    vec3 v;
};

// Elevations 90, 60, 30, 15 and 5 degrees, several azimuths each (one straight down).
std::vector<View> test_views() {
    std::vector<View> views{{90.0, vec3(0, 0, 1)}};
    for (double e : {60.0, 30.0, 15.0, 5.0}) {
        for (double a : {0.0, 37.0, 90.0, 143.0, 210.0, 290.0}) {
            views.push_back({e, view_from_angles(e, a)});
        }
    }
    return views;
}

// refinement_steps (relief, secant) defaults to the scene's default, 5.
TechniqueParams params(float depth_scale, int min_layers, int max_layers, int iterations,
                       int refinement_steps = 5) {
    TechniqueParams p;
    p.depth_scale = depth_scale;
    p.lod = 0.0f;
    p.height_lod = 0.0f;
    p.min_layers = min_layers;
    p.max_layers = max_layers;
    p.iterations = iterations;
    p.refinement_steps = refinement_steps;
    p.silhouettes = 0;
    return p;
}

// F = -v.xy / v.z * s, in double.
dvec2 full_offset(vec3 v, double s) {
    return -dvec2(v.x, v.y) / double(v.z) * s;
}

double texels(dvec2 duv) {
    return length(duv) * kSize;
}
double texels_between(vec2 a, dvec2 b) {
    return texels(dvec2(a) - b);
}

float field(const Texture2D& t, vec2 uv) {
    return textureLod(sampler2D{&t}, uv, 0.0f).a;
}

// The exact first hit of the ray with the *filtered* field the techniques sample (bilinear, level
// 0): a march in 20000 steps of t (0.007 texel at the flattest view here), then 60 bisections.
dvec2 exact_hit(const Texture2D& t, vec2 uv0, vec3 v, double s) {
    const dvec2 f = full_offset(v, s);
    const auto above = [&](double tt) {
        return (1.0 - tt) - double(field(t, vec2(dvec2(uv0) + tt * f)));
    };
    constexpr int kSteps = 20000;
    double lo = 0.0;
    double hi = 1.0;
    if (above(0.0) > 0.0) {
        for (int k = 1; k <= kSteps; ++k) {
            const double tt = double(k) / kSteps;
            if (above(tt) <= 0.0) {
                hi = tt;
                break;
            }
            lo = tt;
        }
        for (int i = 0; i < 60; ++i) {
            const double mid = 0.5 * (lo + hi);
            (above(mid) > 0.0 ? lo : hi) = mid;
        }
    } else {
        hi = 0.0;
    }
    return dvec2(uv0) + hi * f;
}

// Closed-form hit of the ray with the plane D = a + bu u + bv v:
//   1 - t = D(uv0 + t F)  =>  t = (1 - D(uv0)) / (1 + (bu, bv) . F).
dvec2 ramp_hit(vec2 uv0, vec3 v, double s) {
    const dvec2 f = full_offset(v, s);
    const double t = (1.0 - ramp(uv0.x, uv0.y)) / (1.0 + dot(dvec2(kBu, kBv), f));
    return dvec2(uv0) + t * f;
}

// steep and pom's layer count for view cosine z, in double: round(mix(max, min, z)).
int expected_layers(int lo, int hi, double z) {
    return int(std::floor(hi + (lo - hi) * z + 0.5));
}

const Technique kMoving[] = {
    Technique::parallax, Technique::parallax_limited, Technique::parallax_slope, Technique::steep,
    Technique::pom,      Technique::relief,           Technique::secant};

// ---------------------------------------------------------------------------------------------
// Constant height D = c: the exact offset is F (1 - c).

TEST(Analytic, ConstantHeightExactTechniques) {
    constexpr double kC = 0.37;
    const Texture2D t = height_texture([](double, double) { return kC; }, Wrap::repeat);
    const vec2 uv0(0.43f, 0.61f);
    const float s = 0.05f;
    for (const View& view : test_views()) {
        const dvec2 exact = dvec2(uv0) + full_offset(view.v, s) * (1.0 - kC);
        for (Technique tech : {Technique::parallax, Technique::parallax_slope, Technique::pom}) {
            for (int layers : {8, 13, 64}) {
                const TraceResult r =
                    trace(tech, sampler2D{&t}, uv0, view.v, params(s, layers, layers, 3));
                // float rounding of an offset of at most 0.36 uv (~1e-7 uv = 3e-5 texel); pom
                // also accumulates uv over up to 64 steps (64 ulps of 0.5 ~ 4e-6 uv = 1e-3 texel).
                EXPECT_LT(texels_between(r.uv, exact), 2e-3)
                    << technique_info(tech).name << " elevation " << view.elevation << " v ("
                    << view.v.x << "," << view.v.y << ") layers " << layers;
                // The returned height is the field's (or for pom the ray's height at the hit, on
                // the field here): c to float rounding plus pom's layer accumulation.
                EXPECT_NEAR(r.height, kC, 1e-5) << technique_info(tech).name;
            }
        }
    }
}

TEST(Analytic, ConstantHeightParallaxLimitedFollowsItsOwnFormula) {
    constexpr double kC = 0.37;
    const Texture2D t = height_texture([](double, double) { return kC; }, Wrap::repeat);
    const vec2 uv0(0.43f, 0.61f);
    const float s = 0.05f;
    for (const View& view : test_views()) {
        // Welsh: -v.xy (1 - c) s, the exact offset times v.z (not exact by design).
        const dvec2 expected = dvec2(uv0) - dvec2(view.v.x, view.v.y) * (1.0 - kC) * double(s);
        const TraceResult r =
            trace(Technique::parallax_limited, sampler2D{&t}, uv0, view.v, params(s, 8, 8, 1));
        EXPECT_LT(texels_between(r.uv, expected), 1e-4)  // offset <= 0.032 uv: float rounding
            << "elevation " << view.elevation;
        EXPECT_EQ(r.fetches, 1);
    }
}

TEST(Analytic, ConstantHeightSteepStopsAtTheFirstLayerBelow) {
    // Steep answers with the first sample at or below the surface: layer k = ceil((1 - c) n), so
    // its uv is uv0 + (k / n) F, overshooting the exact hit by less than one layer, F / n.
    // c = 0.37 keeps (1 - c) n at least 0.03 layer away from an integer for these n, so float
    // rounding of the layer heights cannot change k.
    constexpr double kC = 0.37;
    const Texture2D t = height_texture([](double, double) { return kC; }, Wrap::repeat);
    const vec2 uv0(0.43f, 0.61f);
    const float s = 0.05f;
    for (const View& view : test_views()) {
        const dvec2 f = full_offset(view.v, s);
        for (int n : {1, 4, 8, 13, 32, 64, 90}) {
            const double k = std::ceil((1.0 - kC) * n);
            ASSERT_GT(k - (1.0 - kC) * n, 0.03) << n;
            ASSERT_LT(k - (1.0 - kC) * n, 0.97) << n;
            const TraceResult r =
                trace(Technique::steep, sampler2D{&t}, uv0, view.v, params(s, n, n, 1));
            // uv accumulated over k <= 64 steps: about k ulps of 0.5, ~1e-3 texel.
            EXPECT_LT(texels_between(r.uv, dvec2(uv0) + (k / n) * f), 2e-3)
                << "elevation " << view.elevation << " n " << n;
            const double error = texels_between(r.uv, dvec2(uv0) + (1.0 - kC) * f);
            EXPECT_LE(error, texels(f) / n + 2e-3) << "one-layer bound, n " << n;
            EXPECT_EQ(r.fetches, int(k) + 1) << "n " << n;
            // steep returns the ray's height at its sample, layer k: 1 - k / n, to the float
            // rounding of k subtractions of 1 / n.
            EXPECT_NEAR(r.height, 1.0 - k / n, 1e-5);
        }
    }
}

TEST(Analytic, BumpAndNoneNeverMoveUv) {
    const Texture2D t = height_texture(sine_bump, Wrap::repeat);
    for (const View& view : test_views()) {
        for (vec2 uv0 : {vec2(0.43f, 0.61f), vec2(-3.2f, 7.9f), vec2(0.0f, 1.0f)}) {
            for (Technique tech : {Technique::none, Technique::bump}) {
                const TraceResult r =
                    trace(tech, sampler2D{&t}, uv0, view.v, params(1.0f, 8, 32, 4));
                // Exactly: these techniques copy uv through, no arithmetic on it.
                EXPECT_EQ(r.uv, uv0) << technique_info(tech).name;
                EXPECT_EQ(r.fetches, 0) << technique_info(tech).name;
                EXPECT_EQ(r.height, 1.0f) << technique_info(tech).name;
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The planar ramp D = 0.35 + 0.3 u - 0.2 v, clamp to edge, rays kept well inside the texture.

struct RampCase {
    View view;
    vec2 uv0;
    dvec2 hit;
};

std::vector<RampCase> ramp_cases(float s) {
    std::vector<RampCase> cases;
    for (const View& view : test_views()) {
        for (vec2 uv0 : {vec2(0.5f, 0.5f), vec2(0.45f, 0.58f), vec2(0.56f, 0.47f)}) {
            cases.push_back({view, uv0, ramp_hit(uv0, view.v, s)});
        }
    }
    return cases;
}

// The bilinear field equals the plane only at least half a texel inside the edges, and
// parallax-slope's central differences reach one texel further; steep and pom sample anywhere on
// the ray from the top (uv0) to the bottom of the shell (uv0 + F), so all of it must be inside.
void expect_inside(const RampCase& c, float s) {
    const double margin = 2.0 / kSize;
    for (dvec2 p : {dvec2(c.uv0), c.hit, dvec2(c.uv0) + full_offset(c.view.v, s)}) {
        ASSERT_GT(p.x, margin);
        ASSERT_LT(p.x, 1 - margin);
        ASSERT_GT(p.y, margin);
        ASSERT_LT(p.y, 1 - margin);
    }
    const double d = ramp(c.hit.x, c.hit.y);
    ASSERT_GT(d, 0.0);
    ASSERT_LT(d, 1.0);
}

// s = 0.03 keeps the whole ray inside the texture at 5 degrees (|F| = 0.34 uv).
constexpr float kRampDepth = 0.03f;

TEST(Analytic, RampParallaxSlopeIsExactAfterOneIteration) {
    const Texture2D t = height_texture(ramp, Wrap::clamp_to_edge);
    const float s = kRampDepth;
    double worst = 0;
    for (const RampCase& c : ramp_cases(s)) {
        expect_inside(c, s);
        for (int iterations : {1, 2, 5}) {
            const TraceResult r = trace(Technique::parallax_slope, sampler2D{&t}, c.uv0, c.view.v,
                                        params(s, 8, 8, iterations));
            const double error = texels_between(r.uv, c.hit);
            worst = std::max(worst, error);
            // The central-difference gradient of a bilinear plane is exact up to float rounding
            // of heights (~3e-8 over a difference of 0.0023: 1e-5 relative), which moves an
            // offset of <= 0.45 uv by ~1e-3 texel at 5 degrees; later iterations stay put.
            EXPECT_LT(error, 3e-3)
                << "elevation " << c.view.elevation << " iterations " << iterations;
            EXPECT_EQ(r.fetches, 1 + 5 * iterations);
            EXPECT_NEAR(r.height, ramp(c.hit.x, c.hit.y), 1e-5);  // D at the hit
        }
    }
    std::printf("parallax-slope on the ramp: worst error %.2e texel\n", worst);
}

TEST(Analytic, RampParallaxUsesTheHeightUnderThePixel) {
    // Kaneko and Welsh read D at uv0 and offset by it, so on a ramp they follow their own
    // formulas (and differ from the exact hit, which the last check makes sure of).
    const Texture2D t = height_texture(ramp, Wrap::clamp_to_edge);
    const float s = kRampDepth;
    for (const RampCase& c : ramp_cases(s)) {
        expect_inside(c, s);
        const double d0 = ramp(c.uv0.x, c.uv0.y);
        const vec3 v = c.view.v;
        const dvec2 kaneko = dvec2(c.uv0) + full_offset(v, s) * (1.0 - d0);
        const dvec2 welsh = dvec2(c.uv0) - dvec2(v.x, v.y) * double(s) * (1.0 - d0);
        const TraceResult p =
            trace(Technique::parallax, sampler2D{&t}, c.uv0, v, params(s, 8, 8, 1));
        const TraceResult l =
            trace(Technique::parallax_limited, sampler2D{&t}, c.uv0, v, params(s, 8, 8, 1));
        // Float rounding of one offset of <= 0.4 uv.
        EXPECT_LT(texels_between(p.uv, kaneko), 1e-3) << "elevation " << c.view.elevation;
        EXPECT_LT(texels_between(l.uv, welsh), 1e-3) << "elevation " << c.view.elevation;
        EXPECT_NEAR(p.height, d0, 1e-5);
        if (c.view.elevation < 90) {
            // The ramp rises or falls along every oblique ray here, so one step misses the exact
            // hit by well over the 1e-3 formula tolerance (0.009 texel at least, at 60 degrees).
            EXPECT_GT(texels_between(p.uv, c.hit), 5e-3) << "elevation " << c.view.elevation;
        }
    }
}

// Max and RMS error (texels) of a layered technique at a fixed layer count n over a set of rays.
struct Ray {
    View view;
    vec2 uv0;
    dvec2 hit;  // exact
};

struct ErrorStats {
    double max = 0, rms = 0;
};

ErrorStats march_errors(const Texture2D& t, Technique tech, int n, float s,
                        const std::vector<Ray>& rays, int refinement_steps = 5) {
    ErrorStats stats;
    for (const Ray& ray : rays) {
        const TraceResult r =
            trace(tech, sampler2D{&t}, ray.uv0, ray.view.v, params(s, n, n, 1, refinement_steps));
        const double e = texels_between(r.uv, ray.hit);
        stats.max = std::max(stats.max, e);
        stats.rms += e * e;
    }
    stats.rms = std::sqrt(stats.rms / double(rays.size()));
    return stats;
}

TEST(Analytic, RampSteepConvergesAndPomIsExact) {
    const Texture2D t = height_texture(ramp, Wrap::clamp_to_edge);
    const float s = kRampDepth;
    std::vector<Ray> rays;
    double longest = 0;  // the longest F, in texels
    for (const RampCase& c : ramp_cases(s)) {
        expect_inside(c, s);
        rays.push_back({c.view, c.uv0, c.hit});
        longest = std::max(longest, texels(full_offset(c.view.v, s)));
    }
    std::printf(
        "ramp, s = %.2f (texel error over %zu rays)\nlayers  steep max  steep rms  pom max\n", s,
        rays.size());
    double previous_steep = 1e30;
    for (int n : {8, 16, 32, 64, 128}) {
        const ErrorStats steep = march_errors(t, Technique::steep, n, s, rays);
        const ErrorStats pom = march_errors(t, Technique::pom, n, s, rays);
        std::printf("%6d  %9.4f  %9.4f  %.2e\n", n, steep.max, steep.rms, pom.max);
        // Steep overshoots by less than one step F / n (plus float rounding, 1e-3 texel).
        EXPECT_LE(steep.max, longest / n + 1e-3) << n;
        EXPECT_LT(steep.max, previous_steep) << n;
        previous_steep = steep.max;
        // On a plane the ray's height over the field is linear along the ray, so pom's linear
        // intersection of the last segment is exact at any layer count; what remains is float
        // rounding of uv and layer accumulated over up to 128 steps (~5e-3 texel).
        EXPECT_LT(pom.max, 1e-2) << n;
        EXPECT_LT(pom.max, steep.max) << n;
    }
}

// ---------------------------------------------------------------------------------------------
// A smooth non-planar field: the exact hit comes from dense bisection.

TEST(Analytic, SineBumpSteepAndPomConverge) {
    const Texture2D t = height_texture(sine_bump, Wrap::repeat);
    const float s = 0.05f;
    std::vector<Ray> rays;
    for (const View& view : test_views()) {
        for (vec2 uv0 :
             {vec2(0.5f, 0.5f), vec2(0.31f, 0.72f), vec2(0.62f, 0.41f), vec2(0.12f, 0.2f)}) {
            rays.push_back({view, uv0, exact_hit(t, uv0, view.v, s)});
        }
    }
    std::printf(
        "sine bump, s = %.2f (texel error over %zu rays)\n"
        "layers  steep max  steep rms    pom max    pom rms\n",
        s, rays.size());
    ErrorStats previous_steep{1e30, 1e30}, previous_pom{1e30, 1e30};
    for (int n : {8, 16, 32, 64, 128}) {
        const ErrorStats steep = march_errors(t, Technique::steep, n, s, rays);
        const ErrorStats pom = march_errors(t, Technique::pom, n, s, rays);
        std::printf("%6d  %9.4f  %9.4f  %9.4f  %9.4f\n", n, steep.max, steep.rms, pom.max, pom.rms);
        // Steep is first order: halving the step halves its worst error (0.6 allows for where
        // the hit falls inside a step). Pom interpolates linearly between samples, second order
        // on a smooth field: its RMS error falls by ~4 per doubling, and still by > 2.2 at 128
        // layers where the kinks of the bilinear field (one per texel) start to dominate.
        EXPECT_LT(steep.max, 0.6 * previous_steep.max) << n;
        EXPECT_LT(steep.rms, 0.6 * previous_steep.rms) << n;
        EXPECT_LT(pom.rms, 0.45 * previous_pom.rms) << n;
        EXPECT_LT(pom.max, previous_pom.max) << n;
        EXPECT_LT(pom.max, steep.max) << n;
        EXPECT_LT(pom.rms, steep.rms) << n;
        if (n == 64) {
            // Linear interpolation over a step of 1/64 of the ray: error ~ (1/64)^2 / 8 times the
            // field's second derivative along the ray (~35 at 5 degrees) ~ 1e-3 in height, which
            // is ~0.15 texel along the 146-texel ray at 5 degrees.
            EXPECT_LT(pom.max, 0.15);
        }
        previous_steep = steep;
        previous_pom = pom;
    }
}

TEST(Analytic, SineBumpParallaxSlopeConvergesAtModerateAngles) {
    // Each iteration is a Newton step on the ray's height over the field, so where the first
    // crossing is the only one near the start (views at 30 degrees and above for this field) the
    // error falls at least quadratically. (At 5 degrees it settles on crossings hidden behind a
    // bump, up to ~100 texels away: docs/techniques/parallax-slope.md; not asserted here.)
    const Texture2D t = height_texture(sine_bump, Wrap::repeat);
    const float s = 0.05f;
    std::vector<Ray> rays;
    for (const View& view : test_views()) {
        if (view.elevation < 30) {
            continue;
        }
        for (vec2 uv0 :
             {vec2(0.5f, 0.5f), vec2(0.31f, 0.72f), vec2(0.62f, 0.41f), vec2(0.12f, 0.2f)}) {
            rays.push_back({view, uv0, exact_hit(t, uv0, view.v, s)});
        }
    }
    std::printf("parallax-slope on the sine bump, views >= 30 degrees (%zu rays)\n", rays.size());
    double previous = 1e30;
    for (int iterations : {1, 2, 4}) {
        double worst = 0;
        for (const Ray& ray : rays) {
            const TraceResult r = trace(Technique::parallax_slope, sampler2D{&t}, ray.uv0,
                                        ray.view.v, params(s, 8, 8, iterations));
            worst = std::max(worst, texels_between(r.uv, ray.hit));
        }
        std::printf("iterations %d: worst error %.2e texel\n", iterations, worst);
        EXPECT_LT(worst, previous) << iterations;
        previous = worst;
    }
    // One iteration misses by up to ~1.7 texel at 30 degrees; four land on the bisected hit to
    // the accuracy of the central-difference gradient on the bilinear field.
    EXPECT_LT(previous, 0.01);
}

TEST(Analytic, ReturnedPointsLieOnTheRayAndPomMatchesTheField) {
    struct Field {
        const char* name;
        Texture2D texture;
        float s;
        double pom_tolerance;  // |pom height - D(pom uv)|, see below
    };
    // On the ramp pom's hit is exact, so only float rounding remains (1e-5). On the sine bump at
    // 64 layers the hit's height error is the interpolation error ~1e-3 (see above), and D at the
    // returned uv differs from the ray's height by that times (1 + slope along the ray) < 3.
    const Field fields[] = {
        {"ramp", height_texture(ramp, Wrap::clamp_to_edge), kRampDepth, 1e-5},
        {"sine", height_texture(sine_bump, Wrap::repeat), 0.05f, 5e-3},
    };
    for (const Field& f : fields) {
        double worst = 0;
        for (const View& view : test_views()) {
            const vec2 uv0(0.5f, 0.5f);
            for (Technique tech : kMoving) {
                const TraceResult r =
                    trace(tech, sampler2D{&f.texture}, uv0, view.v, params(f.s, 64, 64, 4));
                EXPECT_GE(r.height, 0.0f) << f.name << " " << technique_info(tech).name;
                EXPECT_LE(r.height, 1.0f) << f.name << " " << technique_info(tech).name;
                if (tech != Technique::parallax_limited) {
                    // Every technique but parallax-limited returns a point on the view ray:
                    // uv0 + (1 - height) F, to float rounding of up to 64 accumulated steps
                    // (1e-3 texel).
                    const dvec2 on_ray =
                        dvec2(uv0) + (1.0 - double(r.height)) * full_offset(view.v, f.s);
                    EXPECT_LT(texels_between(r.uv, on_ray), 2e-3)
                        << f.name << " " << technique_info(tech).name;
                }
                if (tech == Technique::pom || tech == Technique::secant) {
                    const double e = std::abs(double(r.height) - field(f.texture, r.uv));
                    worst = std::max(worst, e);
                    EXPECT_LT(e, f.pom_tolerance) << f.name << " elevation " << view.elevation;
                } else if (tech == Technique::parallax || tech == Technique::parallax_limited) {
                    // One step assumes the height under the pixel and returns it.
                    EXPECT_NEAR(r.height, field(f.texture, uv0), 1e-6)
                        << f.name << " " << technique_info(tech).name;
                }
            }
        }
        std::printf("%s: worst |height - D(uv)| of pom and secant = %.2e\n", f.name, worst);
    }
}

// ---------------------------------------------------------------------------------------------
// Relief and secant: steep's bracket, then N refinement steps on it.

// Relief's binary search keeps the half of the bracket that still straddles the surface, so
// after N steps the answer (the bracket's end below the surface) overshoots the hit by at most
// 2^-N of a layer; on D = c the ray's height over the field is linear, so secant's first
// intersection is already exact. c = 0.37: the crossing lies x* = (1 - c) n - (k - 1) of the
// way along the last step, k = ceil((1 - c) n), at least 0.03 from either end (as in
// ConstantHeightSteepStopsAtTheFirstLayerBelow), and for N <= 8 x* 2^N is at least 0.02 from an
// integer, so relief's answer is exactly ceil(x* 2^N) / 2^N of the step, which float rounding
// of the comparisons (~1e-7 of the ray) cannot change.
TEST(Analytic, ConstantHeightReliefHalvesTheBracketAndSecantIsExact) {
    constexpr double kC = 0.37;
    const Texture2D t = height_texture([](double, double) { return kC; }, Wrap::repeat);
    const vec2 uv0(0.43f, 0.61f);
    const float s = 0.05f;
    for (const View& view : test_views()) {
        const dvec2 f = full_offset(view.v, s);
        const dvec2 exact = dvec2(uv0) + (1.0 - kC) * f;
        for (int n : {4, 8, 13, 32}) {
            const double k = std::ceil((1.0 - kC) * n);
            const double x = (1.0 - kC) * n - (k - 1);
            for (int steps : {0, 1, 2, 3, 5, 8, 16}) {
                const TechniqueParams p = params(s, n, n, 1, steps);
                const TraceResult relief = trace(Technique::relief, sampler2D{&t}, uv0, view.v, p);
                const double error = texels_between(relief.uv, exact);
                // 2e-3 texel: uv accumulated over k <= 21 steps plus the refinement's rounding.
                EXPECT_LE(error, texels(f) / n * std::ldexp(1.0, -steps) + 2e-3)
                    << "elevation " << view.elevation << " n " << n << " steps " << steps;
                // Never before the hit: the answer is the bracket's end below the surface.
                EXPECT_GE(1.0 - double(relief.height), 1.0 - kC - 1e-5) << n << " " << steps;
                if (steps <= 8) {
                    const double scaled = x * std::ldexp(1.0, steps);
                    ASSERT_GT(std::abs(scaled - std::round(scaled)), 0.02) << n << " " << steps;
                    const double landed = (k - 1 + std::ceil(scaled) / std::ldexp(1.0, steps)) / n;
                    EXPECT_LT(texels_between(relief.uv, dvec2(uv0) + landed * f), 2e-3)
                        << "elevation " << view.elevation << " n " << n << " steps " << steps;
                }
                EXPECT_EQ(relief.fetches, int(k) + 1 + steps) << n << " " << steps;

                const TraceResult secant = trace(Technique::secant, sampler2D{&t}, uv0, view.v, p);
                EXPECT_LT(texels_between(secant.uv, exact), 2e-3)
                    << "elevation " << view.elevation << " n " << n << " steps " << steps;
                EXPECT_NEAR(secant.height, kC, 1e-5) << n << " " << steps;
                EXPECT_EQ(secant.fetches, int(k) + 1 + steps) << n << " " << steps;
            }
        }
    }
}

// On the planar ramp: relief with N = 0 is steep, bit for bit (the same march, and t = 0 adds
// nothing), and every step halves its worst error until float rounding (1e-3 texel) is left;
// secant with N = 0 is pom, and like pom it is exact at any N (the ray's height over a plane is
// linear along the ray, so every secant intersection is the hit).
TEST(Analytic, RampReliefHalvesItsErrorAndSecantIsExact) {
    const Texture2D t = height_texture(ramp, Wrap::clamp_to_edge);
    const float s = kRampDepth;
    std::vector<Ray> rays;
    for (const RampCase& c : ramp_cases(s)) {
        expect_inside(c, s);
        rays.push_back({c.view, c.uv0, c.hit});
    }
    std::printf(
        "ramp, s = %.2f (texel error over %zu rays)\n"
        "layers  steps  relief max  secant max\n",
        s, rays.size());
    for (int n : {8, 32}) {
        for (int steps : {0, 1, 2, 4, 8}) {
            double relief_max = 0, secant_max = 0;
            for (const Ray& ray : rays) {
                const TechniqueParams p = params(s, n, n, 1, steps);
                const TraceResult relief =
                    trace(Technique::relief, sampler2D{&t}, ray.uv0, ray.view.v, p);
                const TraceResult secant =
                    trace(Technique::secant, sampler2D{&t}, ray.uv0, ray.view.v, p);
                const double relief_error = texels_between(relief.uv, ray.hit);
                relief_max = std::max(relief_max, relief_error);
                secant_max = std::max(secant_max, texels_between(secant.uv, ray.hit));
                // The overshoot is at most 2^-N of a layer, F / n, plus float rounding.
                EXPECT_LE(relief_error,
                          texels(full_offset(ray.view.v, s)) / n * std::ldexp(1.0, -steps) + 1e-3)
                    << "elevation " << ray.view.elevation << " n " << n << " steps " << steps;
                if (steps == 0) {
                    const TraceResult steep =
                        trace(Technique::steep, sampler2D{&t}, ray.uv0, ray.view.v, p);
                    const TraceResult pom =
                        trace(Technique::pom, sampler2D{&t}, ray.uv0, ray.view.v, p);
                    EXPECT_EQ(relief.uv.x, steep.uv.x);
                    EXPECT_EQ(relief.uv.y, steep.uv.y);
                    EXPECT_EQ(relief.fetches, steep.fetches);
                    // The same quotient computed with the signs of both operands flipped: only
                    // a contracted multiply-add could make it differ, by an ulp (1e-5 texel).
                    EXPECT_LT(texels_between(secant.uv, dvec2(pom.uv)), 1e-4);
                    EXPECT_EQ(secant.fetches, pom.fetches);
                }
            }
            std::printf("%6d  %5d  %10.2e  %10.2e\n", n, steps, relief_max, secant_max);
            // As pom: float rounding of uv over up to 32 steps and of the secant's quotient.
            EXPECT_LT(secant_max, 1e-2) << n << " " << steps;
        }
    }
}

// On the smooth field: relief's worst error falls by about half per step until the bilinear
// field's own kinks and rounding remain; secant converges faster than linearly (the regula
// falsi on a smooth f), so 3 iterations at 32 layers beat pom at 128.
TEST(Analytic, SineBumpReliefAndSecantConverge) {
    const Texture2D t = height_texture(sine_bump, Wrap::repeat);
    const float s = 0.05f;
    std::vector<Ray> rays;
    for (const View& view : test_views()) {
        for (vec2 uv0 :
             {vec2(0.5f, 0.5f), vec2(0.31f, 0.72f), vec2(0.62f, 0.41f), vec2(0.12f, 0.2f)}) {
            rays.push_back({view, uv0, exact_hit(t, uv0, view.v, s)});
        }
    }
    constexpr int kLayers = 32;
    const ErrorStats pom32 = march_errors(t, Technique::pom, kLayers, s, rays);
    const ErrorStats pom128 = march_errors(t, Technique::pom, 128, s, rays);
    std::printf(
        "sine bump, s = %.2f, %d layers (texel error over %zu rays; pom 32: max %.4f rms "
        "%.4f; pom 128: max %.4f rms %.4f)\n"
        "steps  relief max  relief rms  secant max  secant rms\n",
        s, kLayers, rays.size(), pom32.max, pom32.rms, pom128.max, pom128.rms);
    ErrorStats previous_relief{1e30, 1e30};
    for (int steps : {0, 1, 2, 3, 4, 5, 8}) {
        const ErrorStats relief = march_errors(t, Technique::relief, kLayers, s, rays, steps);
        const ErrorStats secant = march_errors(t, Technique::secant, kLayers, s, rays, steps);
        std::printf("%5d  %10.4f  %10.4f  %10.4f  %10.4f\n", steps, relief.max, relief.rms,
                    secant.max, secant.rms);
        if (steps <= 5) {
            EXPECT_LT(relief.max, 0.6 * previous_relief.max) << steps;
        }
        if (steps == 3) {
            EXPECT_LT(secant.max, pom128.max);
            EXPECT_LT(secant.rms, pom128.rms);
        }
        previous_relief = relief;
    }
}

// ---------------------------------------------------------------------------------------------
// Fetch counts.

TEST(Analytic, FetchCounts) {
    const Texture2D ramp_t = height_texture(ramp, Wrap::clamp_to_edge);
    const Texture2D zero_t = height_texture([](double, double) { return 0.0; }, Wrap::repeat);
    const Texture2D sine_t = height_texture(sine_bump, Wrap::repeat);
    const float s = 0.05f;
    constexpr int kMin = 8, kMax = 32;
    for (const View& view : test_views()) {
        const vec2 uv0(0.5f, 0.5f);
        const TechniqueParams p = params(s, kMin, kMax, 3);
        for (Technique tech : {Technique::none, Technique::bump}) {
            EXPECT_EQ(trace(tech, sampler2D{&ramp_t}, uv0, view.v, p).fetches, 0);
        }
        for (Technique tech : {Technique::parallax, Technique::parallax_limited}) {
            EXPECT_EQ(trace(tech, sampler2D{&ramp_t}, uv0, view.v, p).fetches, 1);
        }
        // The ramp's tangent planes all face the eye here (1 + grad . F > 0), so every iteration
        // spends 4 fetches on the gradient and 1 on the new height.
        for (int n : {1, 3, 7, 32}) {
            EXPECT_EQ(trace(Technique::parallax_slope, sampler2D{&ramp_t}, uv0, view.v,
                            params(s, kMin, kMax, n))
                          .fetches,
                      1 + 5 * n);
        }
        // Layers are interpolated from min (straight down) to max (grazing) by v.z. The
        // elevations here keep mix(32, 8, v.z) at least 0.1 away from a rounding tie.
        const double raw = kMax + (kMin - kMax) * double(view.v.z);
        ASSERT_GT(std::abs(raw - std::floor(raw) - 0.5), 0.1) << raw;
        const int n = expected_layers(kMin, kMax, view.v.z);
        for (Technique tech : {Technique::steep, Technique::pom}) {
            // On D = 0 the ray stays above the field to the bottom: all n layers, n + 1 fetches.
            EXPECT_EQ(trace(tech, sampler2D{&zero_t}, uv0, view.v, p).fetches, n + 1)
                << technique_info(tech).name << " elevation " << view.elevation;
            for (const Texture2D* tex : {&ramp_t, &sine_t}) {
                const int fetches = trace(tech, sampler2D{tex}, uv0, view.v, p).fetches;
                EXPECT_GE(fetches, 1);
                EXPECT_LE(fetches, n + 1);
            }
        }
    }
}

}  // namespace
}  // namespace parallax::shader
