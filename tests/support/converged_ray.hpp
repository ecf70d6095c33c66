// The bilinear field in double and the view ray's converged first hit on it, for the tests of the
// techniques that claim the exact hit (maxmip_test.cpp, cone_test.cpp); the fields they are tested
// on (random noise, an odd size, one-texel posts, grates' one- and two-texel walls); and the two
// checks both run: hits equal to the converged ones, and every input ending finite on the ray.
//
// Notation as in analytic_test.cpp: the ray from the top at uv0 reaches depth fraction t at
// uv0 + t F, F = -v.xy / v.z * s, height 1 - t; the hit is the first t with 1 - t <= D.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/procedural_common.hpp"
#include "core/shared_code.hpp"
#include "core/texture.hpp"
#include "support/height_fields.hpp"

#include <gtest/gtest.h>

namespace parallax::testing {

// The shared code's vector types (glsl_compat.hpp) and the view's bend.
using shader::dvec2;
using shader::dvec3;
using shader::MIN_VIEW_COSINE;
using shader::TraceResult;
using shader::vec2;
using shader::vec3;

// The view as every technique bends it (safe_view), in double.
inline dvec3 bent_view(vec3 v) {
    return normalize(dvec3(v.x, v.y, std::max(double(v.z), double(MIN_VIEW_COSINE))));
}

// The level-0 bilinear field at cell-space point c (texel centres at integers), wrapped, in
// double: what the truth traces.
inline double field(const TextureLevel& level, dvec2 c) {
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

// How far in t the view ray stays in a shell bent by c (common/curved_shell.glsl's
// shell_ray_length, in double): out through the top at 1/c, else to the bottom.
inline double shell_length(double bend) {
    return bend > 0.25 ? 1.0 / bend : 2.0 / (1.0 + std::sqrt(1.0 - 4.0 * bend));
}

// The first t where the view ray meets the field in a shell bent by c (common/curved_shell.glsl:
// at t the ray is at uv0 + t F and height 1 - t + c t^2, for t up to shell_length): the samples
// of sample_ray over the ray's stay (along a cell's part of it the gap to the patch is quadratic,
// so a crossing shorter than 1/64 of it is a graze of depth ~1e-4 of the height), then 60
// bisections. The end of the stay where no sample was at or below: -1 where the ray comes out
// through the top (it missed), else the bottom. c = 0 is the flat shell: t in [0, 1].
inline double converged_shell_hit(const TextureLevel& level, vec2 uv, vec3 view, double depth,
                                  double bend) {
    const dvec3 v = bent_view(view);
    const dvec2 size(level.width, level.height);
    const double length = shell_length(bend);
    const dvec2 c0 = dvec2(uv) * size - 0.5;
    const dvec2 dc = -dvec2(v.x, v.y) / v.z * depth * size * length;
    // u: the fraction of the stay, t = u L.
    const auto f = [&](double u) {
        const double t = u * length;
        return 1.0 - t + bend * t * t - field(level, c0 + dc * u);
    };
    if (f(0.0) <= 0.0) {
        return 0.0;
    }
    double above = 0.0;
    const double first_below = sample_ray(c0, dc, [&](double u) {
        if (f(u) > 0.0) {
            above = u;
            return false;
        }
        return true;
    });
    if (first_below < 0.0) {
        return bend > 0.25 ? -1.0 : length;
    }
    double below = first_below;
    for (int b = 0; b < 60; ++b) {
        const double mid = 0.5 * (above + below);
        (f(mid) > 0.0 ? above : below) = mid;
    }
    return below * length;
}

// The flat shell's: the first t in [0, 1].
inline double converged_hit(const TextureLevel& level, vec2 uv, vec3 view, double depth) {
    return converged_shell_hit(level, uv, view, depth, 0.0);
}

inline double t_of(const TraceResult& r) {
    return 1.0 - double(r.height);
}

// Random fields: noise, an odd size, one-texel posts, and grates' one- and two-texel walls.
inline std::vector<std::pair<std::string, Texture2D>> thin_and_random_fields() {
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

// The test for a technique that claims the exact hit (maxmip, cone): its hit equals the
// converged search's to 1e-4 texel, on thin_and_random_fields at depths 0.05 and 0.2 from 90° to
// 2°, uvs from -3 to 3 (150 rays per field, depth and elevation). One-texel posts and walls at
// views down to 2° are where a search that steps would pass over a feature.
// A graze is the one allowed difference: a ray that passes a post's top closer than float
// rounding of its position (a height of kGraze, ~1e-5 texel at depth 0.05 on 48 texels) may
// touch it in the technique's float arithmetic and pass in the reference's double, or the other
// way. Then the technique's point must still lie on the surface, and where it passed on, the
// field must not rise above the ray by more than kGraze before its answer. Returns the grazes.
inline constexpr double kGraze = 5e-5;

template <class Bake>
int expect_converged_hits(Technique technique, int bound, Bake bake_for) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    int rays = 0;
    int grazes = 0;
    for (const auto& [name, material] : thin_and_random_fields()) {
        const auto baked_data = bake_for(material);
        const shader::BakedData& baked = baked_data.baked;
        const TextureLevel& level = material.levels[0];
        const dvec2 size(level.width, level.height);
        for (float depth : {0.05f, 0.2f}) {
            for (double elevation : {90.0, 60.0, 30.0, 15.0, 5.0, 2.0}) {
                double worst = 0.0;
                for (int i = 0; i < 150; ++i) {
                    const vec3 v = view_from_angles(elevation, 360.0 * unit(rng));
                    const vec2 uv(6.0f * unit(rng) - 3.0f, 6.0f * unit(rng) - 3.0f);
                    shader::TechniqueParams p{};
                    p.depth_scale = depth;
                    const TraceResult r =
                        shader::trace(technique, shader::sampler2D{&material}, uv, v, p, baked);
                    EXPECT_LT(r.fetches, bound) << name << " ended by the bound";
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
                        EXPECT_GE(f(expected + (t - expected) * k / 1000.0), -kGraze)
                            << where << ": the technique passed over the field";
                    }
                }
                std::printf("%-10s depth %.2f %4.0f°: worst %.2e texel\n", name.c_str(), depth,
                            elevation, worst);
            }
        }
    }
    EXPECT_EQ(rays, 4 * 2 * 6 * 150);
    std::printf("%d grazes in %d rays\n", grazes, rays);
    return grazes;
}

// Every view from straight down to edge-on and below, depths from 0 to 10, uvs far from the
// first tile, on grates, one-texel posts and a flat floor at the bottom (the longest walks, which
// the bound ends at edge-on views of deep shells): the answer is finite, on the ray, between the
// top and the bottom of the shell, within `bound` fetches.
template <class Bake>
void expect_finite_on_the_ray(Technique technique, int bound, Bake bake_for) {
    std::mt19937 rng(3);
    const Texture2D grates = make_texture(procedural::generate_grates(64));
    const Texture2D posts = one_texel_posts(32, rng);
    const Texture2D floor = height_texture(32, [](int, int) { return 0.0f; });
    for (const Texture2D* material : {&grates, &posts, &floor}) {
        const auto baked_data = bake_for(*material);
        for (double elevation : {90.0, 30.0, 5.0, 1.0, 0.5, 0.0, -0.5, -30.0, -90.0}) {
            for (double azimuth : {0.0, 45.0, 200.0}) {
                for (float depth : {0.0f, 0.05f, 1.0f, 10.0f}) {
                    for (vec2 uv : {vec2(0.3f, 0.7f), vec2(-1234.5f, 77.25f), vec2(1e6f, -1e6f)}) {
                        const vec3 v = view_from_angles(elevation, azimuth);
                        shader::TechniqueParams p{};
                        p.depth_scale = depth;
                        const TraceResult r = shader::trace(technique, shader::sampler2D{material},
                                                            uv, v, p, baked_data.baked);
                        ASSERT_TRUE(std::isfinite(r.uv.x) && std::isfinite(r.uv.y) &&
                                    std::isfinite(r.height))
                            << elevation << "° depth " << depth;
                        EXPECT_GE(r.height, 0.0f);
                        EXPECT_LE(r.height, 1.0f);
                        EXPECT_TRUE(r.hit);
                        EXPECT_GE(r.fetches, 1);
                        EXPECT_LE(r.fetches, bound);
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

}  // namespace parallax::testing
