// `sphere-trace` (shaders/techniques/sphere_trace.glsl) with its real distance bake, through
// parallax::shader::trace as the CPU renderer calls it: exact to its binary bracket on a constant
// and a planar field, never past the first crossing of one-texel posts at grazing views, fewer
// fetches than relief where the volume proves space empty, and finite and bounded for every
// input the robustness test gives the other techniques.
//
// Notation as in analytic_test.cpp: the ray from the top at uv0 reaches depth fraction t at
// uv0 + t F, F = -v.xy / v.z * s, height 1 - t; the hit is the first t with 1 - t <= D.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "bake/distance_bake.hpp"
#include "bake/distance_textures.hpp"
#include "core/shared_code.hpp"
#include "core/texture.hpp"
#include "support/height_fields.hpp"

namespace parallax::shader {
namespace {

using testing::height_texture;
using testing::kPi;
using testing::one_texel_posts;
using testing::view_from_angles;

struct Volume {
    DistanceTextures textures;
    BakedData baked{};
    Volume(const Texture2D& material, float depth, int slices) {
        DistanceBakeOptions options;
        options.slices = slices;
        textures = make_distance_textures(bake_distance_volume(material, depth, options), 0);
        textures.attach(baked);
    }
};

TechniqueParams params(float depth, int layers, int refinements) {
    TechniqueParams p{};
    p.depth_scale = depth;
    p.min_layers = layers;
    p.max_layers = layers;
    p.iterations = 1;
    p.refinement_steps = refinements;
    return p;
}

dvec2 full_offset(vec3 v, double s) {
    return -dvec2(v.x, v.y) / double(v.z) * s;
}

// The depth fraction t of a result on the ray (every result lies on it: height = 1 - t).
double t_of(const TraceResult& r) {
    return 1.0 - double(r.height);
}

// The first crossing of the ray with the bilinear level-0 field: a march in 1/`steps` of t,
// then 50 bisections. Resolves features whose crossing is longer than 1/steps of the ray.
double first_crossing(const Texture2D& t, vec2 uv0, vec3 v, double s, int steps) {
    const dvec2 f = full_offset(v, s);
    const auto above = [&](double tt) {
        return (1.0 - tt) - double(textureLod(sampler2D{&t}, vec2(dvec2(uv0) + tt * f), 0.0f).a);
    };
    if (above(0.0) <= 0.0) {
        return 0.0;
    }
    double lo = 0.0, hi = 1.0;
    for (int k = 1; k <= steps; ++k) {
        const double tt = double(k) / steps;
        if (above(tt) <= 0.0) {
            hi = tt;
            break;
        }
        lo = tt;
    }
    for (int i = 0; i < 50; ++i) {
        const double mid = 0.5 * (lo + hi);
        (above(mid) > 0.0 ? lo : hi) = mid;
    }
    return hi;
}

// On D = c and on a tilted plane the hit is unique, so the answer must lie in the bracket the
// march closed, halved N times: at or after the crossing t*, within 2^-N of a layer (1/n of t)
// of it. 2e-6 of t: float rounding of uv0 + t F and of the comparisons.
TEST(SphereTrace, ExactToItsBracketOnPlanes) {
    const float s = 0.1f;
    const int size = 128;
    const Texture2D constant = height_texture(size, [](int, int) { return 0.37f; });
    // D = 0.2 + 0.5 u: a plane; clamp to edge so it does not wrap back down.
    const Texture2D ramp = height_texture(
        size, [&](int x, int) { return 0.2f + 0.5f * (float(x) + 0.5f) / float(size); },
        Wrap::clamp_to_edge);
    for (const Texture2D* field : {&constant, &ramp}) {
        const Volume volume(*field, s, 32);
        for (double e : {90.0, 60.0, 30.0, 15.0, 5.0}) {
            for (double a : {0.0, 37.0, 143.0, 250.0}) {
                const vec3 v = view_from_angles(e, a);
                const vec2 uv0(0.43f, 0.61f);
                const double exact = first_crossing(*field, uv0, v, s, 100000);
                for (int n : {4, 16, 64}) {
                    for (int steps : {0, 3, 8}) {
                        const TraceResult r = trace(Technique::sphere_trace, sampler2D{field}, uv0,
                                                    v, params(s, n, steps), volume.baked);
                        const double t = t_of(r);
                        EXPECT_GE(t, exact - 2e-6) << "elevation " << e << " n " << n;
                        EXPECT_LE(t, exact + std::ldexp(1.0, -steps) / n + 2e-6)
                            << "elevation " << e << " azimuth " << a << " n " << n << " steps "
                            << steps;
                        EXPECT_LE(r.fetches, n + 2 + steps);
                    }
                }
            }
        }
    }
}

// One-texel posts at full height on a low floor (each bilinear post is a tent one texel either
// side of its centre) at 5, 15 and 30 degrees. A step of the bound never enters the solid
// (distance_bake_test.cpp checks it per step) and every other step is one linear step (1/n of t)
// and checked, so no step can pass a stretch of solid at least a linear step long: the answer
// must lie at or before the end of the first such stretch on the ray (found by a march in
// 1/(32 n) of t), and at or below the surface. A ray that only grazes a post's tip for less
// than a linear step may be stepped over, as by any march.
TEST(SphereTrace, NeverStepsOverAOneTexelPost) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const int size = 64;
    const Texture2D posts = one_texel_posts(size, rng);
    const float s = 0.1f;
    const Volume volume(posts, s, 32);
    for (int n : {16, 64}) {
        int rays = 0, with_long_stretch = 0, past = 0, above = 0;
        double sphere_fetches = 0.0, relief_fetches = 0.0;
        const int fine = 32 * n;
        for (double e : {5.0, 15.0, 30.0}) {
            for (int i = 0; i < 400; ++i) {
                const vec3 v = view_from_angles(e, 360.0 * unit(rng));
                const vec2 uv0(unit(rng), unit(rng));
                const dvec2 f = full_offset(v, s);
                const auto inside = [&](double t) {
                    return 1.0 - t <=
                           double(textureLod(sampler2D{&posts}, vec2(dvec2(uv0) + t * f), 0.0f).a);
                };
                // The end of the first run of inside samples spanning at least a linear step.
                double stretch_end = 2.0;
                int run_start = -1;
                for (int k = 0; k <= fine && stretch_end > 1.5; ++k) {
                    if (!inside(double(k) / fine)) {
                        run_start = -1;
                        continue;
                    }
                    run_start = run_start < 0 ? k : run_start;
                    if (k - run_start >= 32 || k == fine) {
                        // Runs to the end of the stretch; the bottom (t = 1) is always inside.
                        int end_k = k;
                        while (end_k < fine && inside(double(end_k + 1) / fine)) {
                            ++end_k;
                        }
                        stretch_end = double(end_k + 1) / fine;
                    }
                }
                const TechniqueParams p = params(s, n, 5);
                const TraceResult sphere =
                    trace(Technique::sphere_trace, sampler2D{&posts}, uv0, v, p, volume.baked);
                const TraceResult relief = trace(Technique::relief, sampler2D{&posts}, uv0, v, p);
                ++rays;
                with_long_stretch += stretch_end < 1.0;
                past += t_of(sphere) > stretch_end + 2e-6;
                // 1e-5 of height: float rounding of the comparison at the answer.
                above += 1.0 - t_of(sphere) >
                         double(textureLod(sampler2D{&posts}, sphere.uv, 0.0f).a) + 1e-5;
                sphere_fetches += sphere.fetches;
                relief_fetches += relief.fetches;
            }
        }
        std::printf(
            "n %d: %d rays, %d meet a stretch of solid a layer long before the bottom; "
            "answers past it %d, above the surface %d; mean fetches %.1f, relief %.1f\n",
            n, rays, with_long_stretch, past, above, sphere_fetches / rays, relief_fetches / rays);
        EXPECT_EQ(past, 0) << "n " << n;
        EXPECT_EQ(above, 0) << "n " << n;
        // The test is not empty: many rays meet such a stretch before the bottom.
        EXPECT_GT(with_long_stretch, rays / 8) << "n " << n;
    }
}

// Every sample relief checks before the point where sphere-trace turns linear lies on a stretch
// a sphere step proved empty, so both close the same bracket and refine it the same way: the
// same answer, up to float rounding of the sample positions (relief accumulates its steps,
// sphere-trace computes k / n; 1e-5 of t). Within that rounding of the surface a binary step's
// decision can flip, which moves the answer by that step's half of the bracket (seen: the last
// or second-to-last of 5, for 1 to 2 % of the rays at n = 128, where the bracket is smallest):
// every answer must lie in relief's bracket (within 1/n of relief's), and at most 1 in 30 may
// differ by more than the rounding. Never more than one fetch over relief's (the volume read that
// finds no room), and fewer on average wherever open space spans more than a layer.
TEST(SphereTrace, ReturnsReliefsAnswerWithFewerFetches) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const int size = 64;
    const Texture2D posts = one_texel_posts(size, rng);
    const Texture2D noise = height_texture(size, [&](int, int) { return 0.6f * unit(rng); });
    for (const auto& [field, name] : {std::pair{&posts, "posts"}, std::pair{&noise, "noise"}}) {
        for (float s : {0.05f, 0.2f}) {
            const Volume volume(*field, s, 32);
            for (int n : {8, 32, 128}) {
                int rays = 0, differ = 0, other_bracket = 0, more_fetches = 0;
                double sphere_fetches = 0.0, relief_fetches = 0.0;
                for (double e : {5.0, 15.0, 45.0, 90.0}) {
                    for (int i = 0; i < 250; ++i) {
                        const vec3 v = view_from_angles(e, 360.0 * unit(rng));
                        const vec2 uv0(unit(rng), unit(rng));
                        const TechniqueParams p = params(s, n, 5);
                        const TraceResult sphere = trace(Technique::sphere_trace, sampler2D{field},
                                                         uv0, v, p, volume.baked);
                        const TraceResult relief =
                            trace(Technique::relief, sampler2D{field}, uv0, v, p);
                        ++rays;
                        const double gap = std::abs(t_of(sphere) - t_of(relief));
                        differ += gap > 1e-5;
                        other_bracket += gap > 1.0 / n + 1e-5;
                        // Each far step skips at least one of relief's samples and the first
                        // volume read replaces relief's fetch at t = 0; one more where rounding
                        // re-checks the sample at the point reached.
                        more_fetches += sphere.fetches > relief.fetches + 1;
                        sphere_fetches += sphere.fetches;
                        relief_fetches += relief.fetches;
                    }
                }
                std::printf(
                    "%s s %.2f n %3d: %d of %d answers differ from relief's; mean "
                    "fetches %.1f vs relief %.1f\n",
                    name, s, n, differ, rays, sphere_fetches / rays, relief_fetches / rays);
                EXPECT_EQ(other_bracket, 0) << name << " s " << s << " n " << n;
                EXPECT_LE(differ, rays / 30) << name << " s " << s << " n " << n;
                EXPECT_EQ(more_fetches, 0) << name << " s " << s << " n " << n;
                // With 8 layers a layer is so long that open space rarely spans one: the volume's
                // read is mostly the one extra fetch. From 32 layers it saves on average.
                if (n >= 32) {
                    EXPECT_LT(sphere_fetches, relief_fetches) << name << " s " << s << " n " << n;
                }
            }
        }
    }
}

// sphere-trace's shadow test passes over only samples the volume proves outside the solid, so
// it decides as the shared light march does, for every point and light, and spends at most a
// volume read and a height fetch per sample. Whether it spends fewer fetches depends on the
// material's open space (docs/techniques/sphere-trace.md measures it); printed here.
TEST(SphereTrace, ShadowsAsTheLightMarchDoes) {
    std::mt19937 rng(12);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const int size = 64;
    const Texture2D posts = one_texel_posts(size, rng);
    const Texture2D noise = height_texture(size, [&](int, int) { return 0.6f * unit(rng); });
    for (const auto& [field, name] : {std::pair{&posts, "posts"}, std::pair{&noise, "noise"}}) {
        const float s = 0.1f;
        const Volume volume(*field, s, 32);
        int points = 0, differ = 0, shadowed = 0, over = 0;
        double sphere_fetches = 0.0, march_fetches = 0.0;
        for (int i = 0; i < 4000; ++i) {
            const vec2 uv(unit(rng), unit(rng));
            TraceResult hit;
            hit.uv = uv;
            // On the surface, as a trace leaves it.
            hit.height = textureLod(sampler2D{field}, uv, 0.0f).a;
            hit.fetches = 0;
            hit.hit = true;
            const vec3 light = view_from_angles(5.0 + 80.0 * unit(rng), 360.0 * unit(rng));
            const TechniqueParams p = params(s, 64, 5);
            int fs = 0, fm = 0;
            const bool a =
                sphere_trace_in_shadow(sampler2D{field}, volume.baked, hit, light, p, fs);
            const bool b =
                height_march_in_shadow(sampler2D{field}, volume.baked, hit, light, p, fm);
            ++points;
            differ += a != b;
            shadowed += b;
            over += fs > 2 * std::max(fm, 0) + 2;
            sphere_fetches += fs;
            march_fetches += fm;
        }
        std::printf(
            "%s: %d points, %d shadowed, %d decided differently; mean fetches %.1f vs "
            "the march's %.1f\n",
            name, points, shadowed, differ, sphere_fetches / points, march_fetches / points);
        EXPECT_EQ(differ, 0) << name;
        EXPECT_GT(shadowed, points / 20) << name;
        EXPECT_EQ(over, 0) << name;
    }
}

// As tests/techniques/robustness_test.cpp does for the material-only techniques: grazing,
// edge-on and back-facing views, depths 0 to 10 (each with its own bake), lods from -5 to NaN,
// layer and refinement requests out of range. Fetches: volume reads until the first short one,
// then relief's samples after the point reached (n + 2 in all, n <= MAX_LAYERS), then the
// refinements.
TEST(SphereTrace, EveryInputStaysFiniteBoundedAndInsideTheShell) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const int size = 32;
    std::vector<Texture2D> fields;
    fields.push_back(height_texture(size, [](int, int) { return 0.0f; }));
    fields.push_back(height_texture(size, [](int, int) { return 1.0f; }));
    fields.push_back(height_texture(size, [&](int, int) { return unit(rng); }));
    fields.push_back(height_texture(
        size, [](int x, int y) { return x == 20 ? 1.0f : float((x / 4 + y / 8) % 2); },
        Wrap::clamp_to_edge));
    std::vector<vec3> views;
    for (double e : {90.0, 30.0, 5.0, 1.0, 0.5, 0.0, -0.5, -30.0, -90.0}) {
        for (double a : {0.0, 45.0, 200.0}) {
            views.push_back(view_from_angles(e, a));
        }
    }
    views.push_back(vec3(1, 0, 0));
    views.push_back(vec3(0, 0, -1));
    struct Layers {
        int min, max;
    };
    const Layers layer_requests[] = {{0, 0},   {1, 1},       {256, 256},   {100000, 100000},
                                     {-3, -3}, {-3, 100000}, {100000, -3}, {0, 256}};
    long failures = 0, calls = 0;
    int most = 0;
    std::string first;
    for (const Texture2D& field : fields) {
        for (float s : {0.0f, 1e-6f, 0.05f, 1.0f, 10.0f}) {
            const Volume volume(field, s, 8);
            for (float lod : {-5.0f, 0.0f, 3.0f, nan}) {
                for (const Layers& l : layer_requests) {
                    for (int refinements : {-5, 0, 16, 1000}) {
                        TechniqueParams p = params(s, 0, refinements);
                        p.min_layers = l.min;
                        p.max_layers = l.max;
                        p.lod = p.height_lod = lod;
                        const int lo = std::clamp(l.min, 1, MAX_LAYERS);
                        const int hi = std::clamp(l.max, lo, MAX_LAYERS);
                        const int bound = hi + 2 + std::clamp(refinements, 0, MAX_REFINEMENT_STEPS);
                        for (vec3 v : views) {
                            for (vec2 uv0 : {vec2(0.5f, 0.5f), vec2(0.99f, 0.01f)}) {
                                const TraceResult r =
                                    trace(Technique::sphere_trace, sampler2D{&field}, uv0, v, p,
                                          volume.baked);
                                ++calls;
                                most = std::max(most, r.fetches);
                                // The shell's reach for the view as the shaders bend it.
                                const vec3 bent =
                                    normalize(vec3(v.x, v.y, std::max(v.z, MIN_VIEW_COSINE)));
                                const double reach = double(s) * length(vec2(bent)) / bent.z;
                                const bool inside =
                                    length(dvec2(r.uv) - dvec2(uv0)) <= reach * (1 + 1e-5) + 1e-5;
                                const bool ok = std::isfinite(r.uv.x) && std::isfinite(r.uv.y) &&
                                                r.height >= -1e-6f && r.height <= 1.0f + 1e-6f &&
                                                r.fetches > 0 && r.fetches <= bound && r.hit &&
                                                inside;
                                if (!ok && ++failures == 1) {
                                    first = "s " + std::to_string(s) + " layers " +
                                            std::to_string(l.min) + ".." + std::to_string(l.max) +
                                            " view " + std::to_string(v.z) + " -> height " +
                                            std::to_string(r.height) + " fetches " +
                                            std::to_string(r.fetches);
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    EXPECT_EQ(failures, 0) << first;
    std::printf("%ld traces, most fetches %d\n", calls, most);
}

}  // namespace
}  // namespace parallax::shader
