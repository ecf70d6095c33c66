// The vdm technique (shaders/techniques/vdm.glsl) on tables baked here: the closed forms of a
// constant height field on a flat and on a convex base, and the robustness sweep every
// technique gets (tests/techniques/robustness_test.cpp), with vdm's own inputs: curvature and
// the table.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "bake/vdm_bake.hpp"
#include "bake/vdm_compress.hpp"
#include "bake/vdm_textures.hpp"
#include "core/shared_code.hpp"
#include "support/small_vdm.hpp"

namespace parallax {
namespace {

using namespace shader;

constexpr float kPi = 3.14159265f;

Texture2D constant_field(float height) {
    return make_texture(ImageF(16, 16, 4, height));
}

vec3 view_at(float polar_deg, float azimuth_deg) {
    const float p = polar_deg * kPi / 180.0f;
    const float a = azimuth_deg * kPi / 180.0f;
    return vec3(std::sin(p) * std::cos(a), std::sin(p) * std::sin(a), std::cos(p));
}

TechniqueParams params(float depth_scale) {
    TechniqueParams p;
    p.depth_scale = depth_scale;
    p.lod = 0.0f;
    p.height_lod = 0.0f;
    p.min_layers = 8;
    p.max_layers = 32;
    p.iterations = 4;
    p.silhouettes = 0;
    return p;
}

VdmTextures bake_table(const Texture2D& field, float depth_scale, int rank) {
    VdmBakeOptions bake;
    bake.layout = testing::small_vdm_layout(depth_scale);
    VdmCompressOptions compress;
    compress.rank = rank;
    compress.silhouette_rank = 4;
    // float16: the tolerances below are its 2^-11 relative rounding (unorm8's error depends on
    // each component's range instead).
    compress.quantization = VdmQuantization::float16;
    return make_vdm_textures(compress_vdm(bake_vdm(field, bake), compress), 1);
}

TEST(Vdm, ConstantHeightOnAFlatBaseIsTheClosedForm) {
    // D = 0.4 everywhere: every ray meets the surface 0.6 s below the top, so the table is the
    // constant t = 0.6 and uv' = uv + 0.6 * full_depth_offset(v, s) at every view, sampled or
    // not, beyond max_polar too (the normalised t is what makes that hold). The compressed
    // constant is exact up to float16 (2^-11 relative): tolerance 1e-3 of the offset.
    const float s = 0.05f;
    const VdmTextures table = bake_table(constant_field(0.4f), s, 4);
    BakedData baked;
    table.attach(baked);
    double worst = 0.0;
    for (float polar : {0.0f, 10.0f, 26.6f, 45.0f, 60.0f, 75.0f, 80.0f, 85.0f, 88.0f}) {
        for (float azimuth : {0.0f, 22.5f, 33.0f, 90.0f, 200.0f, 359.0f}) {
            const vec3 v = view_at(polar, azimuth);
            const vec2 uv0(0.37f, 0.81f);
            const TraceResult r = trace(Technique::vdm, sampler2D{}, uv0, v, params(s), baked);
            ASSERT_TRUE(r.hit) << polar << " " << azimuth;
            // safe_view and full_depth_offset (shaders/common/view.glsl) by hand.
            const vec3 bent = normalize(vec3(v.x, v.y, std::max(v.z, MIN_VIEW_COSINE)));
            const vec2 expected = uv0 - 0.6f * s * vec2(bent.x, bent.y) / bent.z;
            const double offset = 0.6 * s * std::tan(polar * kPi / 180.0f);
            const double error = length(dvec2(r.uv) - dvec2(expected));
            EXPECT_LE(error, 1e-3 * offset + 1e-6) << polar << " " << azimuth;
            EXPECT_NEAR(r.height, 0.4f, 1e-3f);
            worst = std::max(worst, error);
        }
    }
    std::printf("worst uv error %.3g\n", worst);
}

TEST(Vdm, ConvexBaseHasTheClosedFormSilhouette) {
    // D = 0.5, s = 0.05 on a base of curvature 4/uv (the table's most convex sample: R = 0.25):
    // the surface is the circle of radius R - h, h = 0.025, so a ray from the top meets it
    // iff R sin(θ) <= R - h: θ_max = asin(0.9) = 64.16°. Beyond it vdm must say "no hit" (a
    // silhouette), below it "hit"; 3° either side covers the bisection step (≈ 0.3°) and the
    // rank-4 silhouette map's error.
    const float s = 0.05f;
    const VdmTextures table = bake_table(constant_field(0.5f), s, 4);
    BakedData baked;
    table.attach(baked);
    TechniqueParams p = params(s);
    p.shape_ts = vec3(4.0f, 0.0f, 4.0f);  // a sphere-like base: 4/uv along every direction
    const float theta_max = std::asin(0.9f) * 180.0f / kPi;
    for (float azimuth : {0.0f, 45.0f, 100.0f, 270.0f}) {
        const vec2 uv0(0.5f, 0.5f);
        EXPECT_TRUE(
            trace(Technique::vdm, sampler2D{}, uv0, view_at(theta_max - 3.0f, azimuth), p, baked)
                .hit)
            << azimuth;
        EXPECT_FALSE(
            trace(Technique::vdm, sampler2D{}, uv0, view_at(theta_max + 3.0f, azimuth), p, baked)
                .hit)
            << azimuth;
    }
    // On the flat base (shape 0) the same views all hit.
    p.shape_ts = vec3(0.0f);
    EXPECT_TRUE(
        trace(Technique::vdm, sampler2D{}, vec2(0.5f), view_at(85.0f, 10.0f), p, baked).hit);
}

TEST(Vdm, EveryInputStaysFiniteAndBounded) {
    // The robustness sweep of every technique, with vdm's extra inputs: curvature far outside
    // the table (clamped), back-facing and grazing views, depth scales 0 to 10, uv far off the
    // tile, and lights from every side for the shadow test. The fetch count is exact: 3 per
    // depth group and 2 per silhouette group, the depth groups only when the ray hits.
    const Texture2D bumpy = [] {
        ImageF image(16, 16, 4, 0.5f);
        for (int y = 0; y < 16; ++y) {
            for (int x = 0; x < 16; ++x) {
                image.at(x, y, 3) = (x * 7 + y * 3) % 5 == 0 ? 1.0f : 0.2f * float(x % 3);
            }
        }
        return make_texture(image);
    }();
    const VdmTextures table = bake_table(bumpy, 0.05f, 8);
    BakedData baked;
    table.attach(baked);
    const int hit_fetches = 3 * table.params.groups + 2 * table.params.silhouette_groups;
    const int miss_fetches = 2 * table.params.silhouette_groups;
    long calls = 0;
    int misses = 0;
    for (const vec3& shape : {vec3(0.0f), vec3(4.0f, 0.0f, 1.0f), vec3(-1e6f, 3.0f, 1e6f),
                              vec3(1e6f, 0.0f, 1e6f), vec3(0.5f, 2.0f, -0.5f)}) {
        for (float s : {0.0f, 1e-6f, 0.05f, 1.0f, 10.0f}) {
            for (float polar : {0.0f, 30.0f, 79.9f, 89.9f, 89.999f, 90.0f, 120.0f, 180.0f}) {
                for (float azimuth : {0.0f, 45.0f, 180.0f, 300.0f}) {
                    for (const vec2& uv0 : {vec2(0.5f), vec2(-123.4f, 5678.9f)}) {
                        const vec3 v = view_at(polar, azimuth);
                        TechniqueParams p = params(s);
                        p.shape_ts = shape;
                        const TraceResult r = trace(Technique::vdm, sampler2D{}, uv0, v, p, baked);
                        ++calls;
                        ASSERT_TRUE(std::isfinite(r.uv.x) && std::isfinite(r.uv.y) &&
                                    std::isfinite(r.height))
                            << polar << " " << azimuth << " s " << s;
                        EXPECT_EQ(r.fetches, r.hit ? hit_fetches : miss_fetches);
                        misses += r.hit ? 0 : 1;
                        for (const vec3& light : {vec3(0, 0, 1), normalize(vec3(1, 1, 0.05f)),
                                                  vec3(1, 0, 0), vec3(0, 0, -1)}) {
                            int fetches = 0;
                            vdm_in_shadow(sampler2D{}, baked, r, light, p, fetches);
                            EXPECT_LE(fetches, hit_fetches);
                        }
                    }
                }
            }
        }
    }
    // The sweep reaches both outcomes, so the fetch counts of both are checked.
    EXPECT_GT(misses, 0);
    EXPECT_LT(misses, calls);
    std::printf("%ld traces, %d silhouettes\n", calls, misses);
}

}  // namespace
}  // namespace parallax
