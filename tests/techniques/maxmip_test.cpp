// `maxmip` (shaders/techniques/maxmip.glsl) with its real pyramid, through parallax::shader::trace
// as the CPU renderer calls it: the bilinear patch's hit in closed form; the walk's answer equals
// a converged search of the bilinear field (double precision, dense samples per cell and
// bisection) to 1e-4 texel on random fields, odd sizes, one-texel posts and walls, views down to
// 2° and unwrapped uvs; its shadow test agrees with the densely sampled light ray; and every input
// the robustness test gives the other techniques ends finite, on the ray, within MAX_MAXMIP_STEPS
// reads.
//
// Notation as in analytic_test.cpp: the ray from the top at uv0 reaches depth fraction t at
// uv0 + t F, F = -v.xy / v.z * s, height 1 - t; the hit is the first t with 1 - t <= D.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "bake/max_pyramid.hpp"
#include "bake/max_pyramid_textures.hpp"
#include "core/procedural_common.hpp"
#include "core/shared_code.hpp"
#include "core/texture.hpp"
#include "support/height_fields.hpp"

namespace parallax::shader {
namespace {

using testing::height_texture;
using testing::one_texel_posts;
using testing::view_from_angles;

struct Pyramid {
    MaxPyramidTextures textures;
    BakedData baked{};
    explicit Pyramid(const Texture2D& material)
        : textures(make_max_pyramid_textures(bake_max_pyramid(material), 0)) {
        textures.attach(baked);
    }
};

TechniqueParams params(float depth) {
    TechniqueParams p{};
    p.depth_scale = depth;
    return p;
}

// The view as every technique bends it (safe_view), in double.
dvec3 bent_view(vec3 v) {
    return normalize(dvec3(v.x, v.y, std::max(double(v.z), double(MIN_VIEW_COSINE))));
}

// The level-0 bilinear field at cell-space point c (texel centres at integers), wrapped, in
// double: what the truth traces.
double field(const TextureLevel& level, dvec2 c) {
    const double x0 = std::floor(c.x), y0 = std::floor(c.y);
    const auto at = [&](double x, double y) {
        const auto wrap = [](double i, int n) { return int(i - std::floor(i / n) * n); };
        return double(
            level.texels[std::size_t(wrap(y, level.height) * level.width + wrap(x, level.width))]
                .a);
    };
    const double ax = c.x - x0, ay = c.y - y0;
    const double bottom = at(x0, y0) + (at(x0 + 1, y0) - at(x0, y0)) * ax;
    const double top = at(x0, y0 + 1) + (at(x0 + 1, y0 + 1) - at(x0, y0 + 1)) * ax;
    return bottom + (top - bottom) * ay;
}

// Calls visit(t) at 64 points of each cell's part of the ray c0 + t dc, t in (0, 1], in order,
// until it returns true; returns that t, or -1.
template <class Visit>
double sample_ray(dvec2 c0, dvec2 dc, Visit visit) {
    std::vector<double> cuts = {0.0, 1.0};
    for (int axis = 0; axis < 2; ++axis) {
        if (dc[axis] == 0.0) {
            continue;
        }
        const double a = c0[axis], b = c0[axis] + dc[axis];
        for (double g = std::ceil(std::min(a, b)); g <= std::max(a, b); g += 1.0) {
            cuts.push_back(std::clamp((g - a) / dc[axis], 0.0, 1.0));
        }
    }
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        for (int k = 1; k <= 64; ++k) {
            const double t = cuts[i] + (cuts[i + 1] - cuts[i]) * k / 64.0;
            if (visit(t)) {
                return t;
            }
        }
    }
    return -1.0;
}

// The first t in [0, 1] where the view ray meets the field: the samples of sample_ray (the patch
// is quadratic along a cell's part of the ray, so a crossing shorter than 1/64 of it is a graze
// of depth ~1e-4 of the height), then 60 bisections.
double converged_hit(const TextureLevel& level, vec2 uv, vec3 view, double depth) {
    const dvec3 v = bent_view(view);
    const dvec2 size(level.width, level.height);
    const dvec2 c0 = dvec2(uv) * size - 0.5;
    const dvec2 dc = -dvec2(v.x, v.y) / v.z * depth * size;
    const auto f = [&](double t) { return 1.0 - t - field(level, c0 + dc * t); };
    if (f(0.0) <= 0.0) {
        return 0.0;
    }
    double above = 0.0;
    const double first_below = sample_ray(c0, dc, [&](double t) {
        if (f(t) > 0.0) {
            above = t;
            return false;
        }
        return true;
    });
    if (first_below < 0.0) {
        return 1.0;
    }
    double below = first_below;
    for (int b = 0; b < 60; ++b) {
        const double mid = 0.5 * (above + below);
        (f(mid) > 0.0 ? above : below) = mid;
    }
    return below;
}

double t_of(const TraceResult& r) {
    return 1.0 - double(r.height);
}

// Random fields: noise, an odd size, one-texel posts, and grates' one- and two-texel walls.
std::vector<std::pair<std::string, Texture2D>> fields() {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<std::pair<std::string, Texture2D>> out;
    out.emplace_back("noise 32", height_texture(32, [&](int, int) { return unit(rng); }));
    out.emplace_back("posts 48", one_texel_posts(48, rng));
    out.emplace_back("grates 64", make_texture(procedural::generate_grates(64)));
    // 13 x 9: odd on both axes, so levels end in cut nodes and tiles meet inside a node's span.
    ImageF odd(13, 9, 4, 0.5f);
    for (float& s : odd.samples) {
        s = unit(rng);
    }
    out.emplace_back("noise 13x9", make_texture(odd));
    return out;
}

TEST(Maxmip, BilinearPatchHitIsTheFirstRoot) {
    // A flat patch at 0.25, entered at height 0.75 straight down: 0.5 below the entry.
    EXPECT_FLOAT_EQ(bilinear_patch_hit(vec4(0.25f), vec2(0.5f), vec2(0.0f), 0.75f, -1.0f, 1.0f),
                    0.5f);
    // Too short a part of the ray: no hit.
    EXPECT_EQ(bilinear_patch_hit(vec4(0.25f), vec2(0.5f), vec2(0.0f), 0.75f, -1.0f, 0.4f), -1.0f);
    // Entered at or below: the entry.
    EXPECT_EQ(bilinear_patch_hit(vec4(0.8f), vec2(0.5f), vec2(0.0f), 0.75f, -1.0f, 1.0f), 0.0f);
    // A ramp h = a across the cell, entered at a = 0, height 0.9, moving a by 2 per unit tau:
    // 0.9 - tau = 2 tau, tau = 0.3.
    EXPECT_NEAR(bilinear_patch_hit(vec4(0.0f, 1.0f, 0.0f, 1.0f), vec2(0.0f, 0.5f), vec2(2.0f, 0.0f),
                                   0.9f, -1.0f, 1.0f),
                0.3f, 1e-6f);
    // The twisted patch h = a b along the diagonal a = b = tau from height 0.5: 0.5 - tau = tau^2,
    // the quadratic's positive root (sqrt(3) - 1) / 2.
    EXPECT_NEAR(
        bilinear_patch_hit(vec4(0.0f, 0.0f, 0.0f, 1.0f), vec2(0.0f), vec2(1.0f), 0.5f, -1.0f, 1.0f),
        (std::sqrt(3.0f) - 1.0f) / 2.0f, 1e-6f);
    // A ray sinking more slowly than the patch falls away under it never meets it: h = 0.8 (1 - a)
    // with a = 2 tau falls by 1.6 per unit tau, the ray by 1.
    EXPECT_EQ(bilinear_patch_hit(vec4(0.8f, 0.0f, 0.8f, 0.0f), vec2(0.0f, 0.5f), vec2(2.0f, 0.0f),
                                 0.9f, -1.0f, 0.5f),
              -1.0f);
}

// The test: the walk's hit equals the converged search's to 1e-4 texel. One-texel posts
// and walls at views down to 2° are where a search that steps would pass over a feature.
// A graze is the one allowed difference: a ray that passes a post's top closer than float
// rounding of its position (a height of kGraze, ~1e-5 texel at depth 0.05 on 48 texels) may
// touch it in the walk's float arithmetic and pass in the reference's double, or the other way.
// Then the walk's point must still lie on the surface, and where the walk passed on, the field
// must not rise above the ray by more than kGraze before the walk's answer.
constexpr double kGraze = 5e-5;

TEST(Maxmip, HitEqualsTheConvergedSearchOnRandomFieldsAndViews) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    int rays = 0;
    int grazes = 0;
    for (const auto& [name, material] : fields()) {
        const Pyramid pyramid(material);
        const TextureLevel& level = material.levels[0];
        const dvec2 size(level.width, level.height);
        for (float depth : {0.05f, 0.2f}) {
            for (double elevation : {90.0, 60.0, 30.0, 15.0, 5.0, 2.0}) {
                double worst = 0.0;
                for (int i = 0; i < 150; ++i) {
                    const vec3 v = view_from_angles(elevation, 360.0 * unit(rng));
                    const vec2 uv(6.0f * unit(rng) - 3.0f, 6.0f * unit(rng) - 3.0f);
                    const TraceResult r = trace(Technique::maxmip, sampler2D{&material}, uv, v,
                                                params(depth), pyramid.baked);
                    ASSERT_LT(r.fetches, MAX_MAXMIP_STEPS) << name << " ended by the bound";
                    const dvec3 b = bent_view(v);
                    const dvec2 dc = -dvec2(b.x, b.y) / b.z * double(depth) * size;
                    const auto f = [&](double t) {
                        return 1.0 - t - field(level, dvec2(uv) * size - 0.5 + dc * t);
                    };
                    const double t = t_of(r);
                    const double expected = converged_hit(level, uv, v, depth);
                    const double error = std::abs(t - expected) * length(dc);
                    const std::string where = name + " depth " + std::to_string(depth) + " at " +
                                              std::to_string(elevation) + "°: t " +
                                              std::to_string(t) + ", converged " +
                                              std::to_string(expected);
                    EXPECT_LE(std::abs(f(t)), kGraze) << where;
                    ++rays;
                    if (error <= 1e-4) {
                        worst = std::max(worst, error);
                        continue;
                    }
                    ++grazes;
                    for (int k = 0; t > expected && k <= 1000; ++k) {
                        ASSERT_GE(f(expected + (t - expected) * k / 1000.0), -kGraze)
                            << where << ": the walk passed over the field";
                    }
                }
                std::printf("%-10s depth %.2f %4.0f°: worst %.2e texel\n", name.c_str(), depth,
                            elevation, worst);
            }
        }
    }
    EXPECT_EQ(rays, 4 * 2 * 6 * 150);
    std::printf("%d grazes in %d rays\n", grazes, rays);
    EXPECT_LE(grazes, rays / 500) << "grazes are float rounding: a handful at most";
}

// Every view from straight down to edge-on and below, depths from 0 to 10, uvs far from the
// first tile: the answer is finite, on the ray, between the top and the bottom of the shell,
// within MAX_MAXMIP_STEPS reads.
TEST(Maxmip, EveryInputEndsFiniteOnTheRayWithinTheBound) {
    std::mt19937 rng(3);
    const Texture2D grates = make_texture(procedural::generate_grates(64));
    const Texture2D posts = one_texel_posts(32, rng);
    // Flat at the bottom: the longest walks (over whole tiles at the top level), which the bound
    // ends at edge-on views of deep shells.
    const Texture2D floor = height_texture(32, [](int, int) { return 0.0f; });
    for (const Texture2D* material : {&grates, &posts, &floor}) {
        const Pyramid pyramid(*material);
        for (double elevation : {90.0, 30.0, 5.0, 1.0, 0.5, 0.0, -0.5, -30.0, -90.0}) {
            for (double azimuth : {0.0, 45.0, 200.0}) {
                for (float depth : {0.0f, 0.05f, 1.0f, 10.0f}) {
                    for (vec2 uv : {vec2(0.3f, 0.7f), vec2(-1234.5f, 77.25f), vec2(1e6f, -1e6f)}) {
                        const vec3 v = view_from_angles(elevation, azimuth);
                        const TraceResult r = trace(Technique::maxmip, sampler2D{material}, uv, v,
                                                    params(depth), pyramid.baked);
                        ASSERT_TRUE(std::isfinite(r.uv.x) && std::isfinite(r.uv.y) &&
                                    std::isfinite(r.height))
                            << elevation << "° depth " << depth;
                        EXPECT_GE(r.height, 0.0f);
                        EXPECT_LE(r.height, 1.0f);
                        EXPECT_TRUE(r.hit);
                        EXPECT_GE(r.fetches, 1);
                        EXPECT_LE(r.fetches, MAX_MAXMIP_STEPS);
                        const dvec3 b = bent_view(v);
                        const dvec2 on_ray =
                            dvec2(uv) - dvec2(b.x, b.y) / b.z * double(depth) * t_of(r);
                        const double scale = std::max(1.0, length(dvec2(uv)));
                        EXPECT_NEAR(r.uv.x, on_ray.x, 1e-5 * scale + 1e-3 * depth / b.z);
                        EXPECT_NEAR(r.uv.y, on_ray.y, 1e-5 * scale + 1e-3 * depth / b.z);
                    }
                }
            }
        }
    }
}

// The shadow walk against the light ray sampled densely in double, from points on the surface
// (the view walk's hits) towards lights from 5° to 85°: where the sampled ray dips clearly below
// the field (by 2 epsilon) the walk shadows, where it never comes within epsilon / 2 of dipping
// the walk lights, and the cases in between (a light ray that grazes the field) are few.
TEST(Maxmip, ShadowsWhereTheConvergedLightRayDips) {
    std::mt19937 rng(8);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const double epsilon = MAXMIP_SHADOW_EPSILON;
    int shadowed = 0, lit = 0, between = 0;
    for (const auto& [name, material] : fields()) {
        const Pyramid pyramid(material);
        const TextureLevel& level = material.levels[0];
        const dvec2 size(level.width, level.height);
        for (int i = 0; i < 600; ++i) {
            const vec2 uv(unit(rng), unit(rng));
            const TechniqueParams p = params(0.05f + 0.15f * unit(rng));
            const TraceResult hit = trace(
                Technique::maxmip, sampler2D{&material}, uv,
                view_from_angles(10.0 + 80.0 * unit(rng), 360.0 * unit(rng)), p, pyramid.baked);
            const vec3 light = view_from_angles(5.0 + 80.0 * unit(rng), 360.0 * unit(rng));
            int fetches = 0;
            const bool walk =
                maxmip_in_shadow(sampler2D{&material}, pyramid.baked, hit, light, p, fetches);
            ASSERT_LE(fetches, MAX_MAXMIP_STEPS);
            const dvec3 l = bent_view(light);
            const double above = 1.0 - double(hit.height);
            const dvec2 c0 = dvec2(hit.uv) * size - 0.5;
            const dvec2 dc = dvec2(l.x, l.y) / l.z * double(p.depth_scale) * above * size;
            double least = 0.0;
            sample_ray(c0, dc, [&](double t) {
                least = std::min(least, double(hit.height) + t * above - field(level, c0 + dc * t));
                return false;
            });
            if (least < -2.0 * epsilon) {
                EXPECT_TRUE(walk) << name << " point " << i << ": the light ray dips " << least;
                ++shadowed;
            } else if (least > -0.5 * epsilon) {
                EXPECT_FALSE(walk)
                    << name << " point " << i << ": the light ray clears by " << least;
                ++lit;
            } else {
                ++between;
            }
        }
    }
    std::printf("shadowed %d, lit %d, grazing %d\n", shadowed, lit, between);
    EXPECT_GT(shadowed, 300);
    EXPECT_GT(lit, 300);
    EXPECT_LE(between, (shadowed + lit) / 100);
}

TEST(Maxmip, FlatFieldsAreLitAndLightsBelowTheHorizonShadow) {
    const Texture2D flat = height_texture(16, [](int, int) { return 0.4f; });
    const Pyramid pyramid(flat);
    TraceResult on_floor = trace(Technique::maxmip, sampler2D{&flat}, vec2(0.3f, 0.6f),
                                 view_from_angles(40.0, 10.0), params(0.1f), pyramid.baked);
    EXPECT_NEAR(on_floor.height, 0.4f, 1e-6f);
    for (double elevation : {1.0, 5.0, 45.0, 90.0}) {
        int fetches = 0;
        EXPECT_FALSE(maxmip_in_shadow(sampler2D{&flat}, pyramid.baked, on_floor,
                                      view_from_angles(elevation, 70.0), params(0.1f), fetches));
    }
    int fetches = 0;
    EXPECT_TRUE(maxmip_in_shadow(sampler2D{&flat}, pyramid.baked, on_floor,
                                 vec3(0.6f, 0.8f, -0.01f), params(0.1f), fetches));
}

// Straight down the walk reads the one cell under the pixel: one fetch, the exact height.
TEST(Maxmip, StraightDownReadsOneCell) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const Texture2D noise = height_texture(16, [&](int, int) { return unit(rng); });
    const Pyramid pyramid(noise);
    for (int i = 0; i < 100; ++i) {
        const vec2 uv(unit(rng), unit(rng));
        const TraceResult r = trace(Technique::maxmip, sampler2D{&noise}, uv, vec3(0, 0, 1),
                                    params(0.1f), pyramid.baked);
        EXPECT_EQ(r.fetches, 1);
        EXPECT_NEAR(r.height, field(noise.levels[0], dvec2(uv) * 16.0 - 0.5), 1e-6);
    }
}

}  // namespace
}  // namespace parallax::shader
