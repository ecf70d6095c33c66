// `maxmip` (shaders/techniques/maxmip.glsl) with its real pyramid, through parallax::shader::trace
// as the CPU renderer calls it: the bilinear patch's hit in closed form; the walk's answer equals
// a converged search of the bilinear field (double precision, dense samples per cell and
// bisection) to 1e-4 texel on random fields, odd sizes, one-texel posts and walls, views down to
// 2° and unwrapped uvs; its shadow test agrees with the densely sampled light ray; and every input
// the robustness test gives the other techniques ends finite, on the ray, within MAX_MAXMIP_STEPS
// reads. The converged search and both of those checks are support/converged_ray.hpp's.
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
#include "support/converged_ray.hpp"
#include "support/height_fields.hpp"

namespace parallax::shader {
namespace {

using testing::bent_view;
using testing::field;
using testing::height_texture;
using testing::sample_ray;
using testing::view_from_angles;

struct Pyramid {
    MaxPyramidTextures textures;
    BakedData baked{};
    Pyramid(const Pyramid&) = delete;  // baked points at textures: made in place only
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

TEST(Maxmip, BilinearPatchHitIsTheFirstRoot) {
    // A flat patch at 0.25, entered at height 0.75 straight down: 0.5 below the entry.
    EXPECT_FLOAT_EQ(
        bilinear_patch_hit(vec4(0.25f), vec2(0.5f), vec2(0.0f), 0.75f, -1.0f, 0.0f, 1.0f), 0.5f);
    // Too short a part of the ray: no hit.
    EXPECT_EQ(bilinear_patch_hit(vec4(0.25f), vec2(0.5f), vec2(0.0f), 0.75f, -1.0f, 0.0f, 0.4f),
              -1.0f);
    // Entered at or below: the entry.
    EXPECT_EQ(bilinear_patch_hit(vec4(0.8f), vec2(0.5f), vec2(0.0f), 0.75f, -1.0f, 0.0f, 1.0f),
              0.0f);
    // A ramp h = a across the cell, entered at a = 0, height 0.9, moving a by 2 per unit tau:
    // 0.9 - tau = 2 tau, tau = 0.3.
    EXPECT_NEAR(bilinear_patch_hit(vec4(0.0f, 1.0f, 0.0f, 1.0f), vec2(0.0f, 0.5f), vec2(2.0f, 0.0f),
                                   0.9f, -1.0f, 0.0f, 1.0f),
                0.3f, 1e-6f);
    // The twisted patch h = a b along the diagonal a = b = tau from height 0.5: 0.5 - tau = tau^2,
    // the quadratic's positive root (sqrt(3) - 1) / 2.
    EXPECT_NEAR(bilinear_patch_hit(vec4(0.0f, 0.0f, 0.0f, 1.0f), vec2(0.0f), vec2(1.0f), 0.5f,
                                   -1.0f, 0.0f, 1.0f),
                (std::sqrt(3.0f) - 1.0f) / 2.0f, 1e-6f);
    // A ray sinking more slowly than the patch falls away under it never meets it: h = 0.8 (1 - a)
    // with a = 2 tau falls by 1.6 per unit tau, the ray by 1.
    EXPECT_EQ(bilinear_patch_hit(vec4(0.8f, 0.0f, 0.8f, 0.0f), vec2(0.0f, 0.5f), vec2(2.0f, 0.0f),
                                 0.9f, -1.0f, 0.0f, 0.5f),
              -1.0f);
    // A ray that bends up (curved shell, common/curved_shell.glsl) over the flat patch at 0.25:
    // 0.75 - tau + 0.4 tau^2 = 0.25 at tau = (1 - sqrt(0.2)) / 0.8; bent by 0.6 it turns back
    // up before it gets there (no real root).
    EXPECT_NEAR(bilinear_patch_hit(vec4(0.25f), vec2(0.5f), vec2(0.0f), 0.75f, -1.0f, 0.4f, 2.0f),
                (1.0f - std::sqrt(0.2f)) / 0.8f, 1e-6f);
    EXPECT_EQ(bilinear_patch_hit(vec4(0.25f), vec2(0.5f), vec2(0.0f), 0.75f, -1.0f, 0.6f, 2.0f),
              -1.0f);
}

TEST(Maxmip, HitEqualsTheConvergedSearchOnRandomFieldsAndViews) {
    const int grazes = testing::expect_converged_hits(
        Technique::maxmip, MAX_MAXMIP_STEPS, [](const Texture2D& m) { return Pyramid(m); });
    EXPECT_LE(grazes, 7200 / 500) << "grazes are float rounding: a handful at most";
}

TEST(Maxmip, EveryInputEndsFiniteOnTheRayWithinTheBound) {
    testing::expect_finite_on_the_ray(Technique::maxmip, MAX_MAXMIP_STEPS,
                                      [](const Texture2D& m) { return Pyramid(m); });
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
    for (const auto& [name, material] : testing::thin_and_random_fields()) {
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
