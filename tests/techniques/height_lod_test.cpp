// The height level-of-detail policies (shaders/common/footprint.glsl, pixel_height_lod) on
// footprints and views whose levels are known in closed form, and their table
// (src/core/height_lod.hpp). Tolerance 1e-5 levels: float log2 of exact inputs.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/height_lod.hpp"
#include "core/shared_code.hpp"

namespace parallax {
namespace {

using namespace shader;

constexpr float kTolerance = 1e-5f;
const vec2 kSize(256.0f, 256.0f);

TechniqueParams params(HeightLod policy, int layers = 8) {
    TechniqueParams p{};
    p.depth_scale = 0.05f;
    p.lod = 0.0f;
    p.height_lod = 0.0f;
    p.height_lod_policy = height_lod_info(policy).glsl_constant;
    p.min_layers = layers;
    p.max_layers = layers;
    p.iterations = 4;
    p.silhouettes = 0;
    return p;
}

// The level under `policy` of a footprint given in texels per pixel, for a view straight down
// (so `step` sees no offset).
float level(HeightLod policy, vec2 dx_texels, vec2 dy_texels) {
    return pixel_height_lod(kSize, dx_texels / kSize, dy_texels / kSize, vec3(0.0f, 0.0f, 1.0f),
                            params(policy), true);
}

// A polar angle from the normal, in the xz-plane.
vec3 view_at(float polar_deg) {
    const float a = polar_deg * 3.14159265f / 180.0f;
    return vec3(std::sin(a), 0.0f, std::cos(a));
}

TEST(HeightLod, TableNamesEveryPolicyOnceWithItsGlslConstant) {
    EXPECT_EQ(height_lod_names(), "level0, minor, step, major");
    const int constants[] = {HEIGHT_LOD_LEVEL0, HEIGHT_LOD_MINOR, HEIGHT_LOD_STEP,
                             HEIGHT_LOD_MAJOR};
    int i = 0;
    for (const HeightLodInfo& h : all_height_lods()) {
        EXPECT_EQ(h.glsl_constant, constants[i++]) << h.name;
        EXPECT_EQ(height_lod_from_name(h.name, "x"), h.id);
        EXPECT_GT(std::string(h.description).size(), 10u) << h.name;
    }
    try {
        height_lod_from_name("blurry", "--height-lod");
        FAIL() << "an unknown policy was accepted";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(),
                     "--height-lod: expected one of level0, minor, step, major, got 'blurry'");
    }
}

// A 2:1 footprint along the axes: 8 texels across the pixel in x, 4 in y. The major level is
// log2 8 = 3 (today's level, footprint_lod), the minor log2 4 = 2: one level apart.
TEST(HeightLod, AnisotropicFootprintAlongTheAxes) {
    const vec2 dx(8.0f, 0.0f), dy(0.0f, 4.0f);
    EXPECT_NEAR(level(HeightLod::major, dx, dy), 3.0f, kTolerance);
    EXPECT_NEAR(level(HeightLod::minor, dx, dy), 2.0f, kTolerance);
    EXPECT_NEAR(level(HeightLod::major, dx, dy) - level(HeightLod::minor, dx, dy), 1.0f,
                kTolerance);
    EXPECT_EQ(level(HeightLod::level0, dx, dy), 0.0f);
    EXPECT_NEAR(footprint_lod(kSize, dx / kSize, dy / kSize), 3.0f, kTolerance);
}

// The minor semi-axis is that of the footprint ellipse, whatever the footprint's orientation:
// the same 8:4 footprint turned 45 degrees on the pixel grid (J = diag(8, 4) R(45)) has
// |dx| = |dy| = sqrt(40), which min(|dx|, |dy|) would take for the minor axis (2.66 levels),
// and turned in texture space (R(30) diag(8, 4)) keeps its derivative lengths.
TEST(HeightLod, MinorAxisIsTheEllipsesWhateverTheOrientation) {
    const float c = std::sqrt(0.5f);
    EXPECT_NEAR(level(HeightLod::minor, vec2(8.0f * c, 4.0f * c), vec2(-8.0f * c, 4.0f * c)), 2.0f,
                kTolerance);
    EXPECT_NEAR(level(HeightLod::major, vec2(8.0f * c, 4.0f * c), vec2(-8.0f * c, 4.0f * c)),
                std::log2(std::sqrt(40.0f)), kTolerance);
    const float cs = std::cos(0.5235988f), sn = std::sin(0.5235988f);
    EXPECT_NEAR(level(HeightLod::minor, vec2(8.0f * cs, 8.0f * sn), vec2(-4.0f * sn, 4.0f * cs)),
                2.0f, kTolerance);
    // Isotropic: both axes are the same level.
    EXPECT_NEAR(level(HeightLod::minor, vec2(3.0f, 0.0f), vec2(0.0f, 3.0f)), std::log2(3.0f),
                kTolerance);
    EXPECT_NEAR(level(HeightLod::major, vec2(3.0f, 0.0f), vec2(0.0f, 3.0f)), std::log2(3.0f),
                kTolerance);
}

// Degenerate footprints never give NaN or a negative level: none (0), a line (det 0), one
// under a texel (magnified), NaN or infinite derivatives all read level 0 or a finite level.
TEST(HeightLod, DegenerateFootprintsGiveFiniteLevelsAtLeastZero) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    for (const HeightLodInfo& h : all_height_lods()) {
        EXPECT_EQ(level(h.id, vec2(0.0f), vec2(0.0f)), 0.0f) << h.name;
        EXPECT_EQ(level(h.id, vec2(0.25f, 0.0f), vec2(0.0f, 0.5f)), 0.0f) << h.name;
        EXPECT_EQ(level(h.id, vec2(nan), vec2(nan)), 0.0f) << h.name;
        const float l = level(h.id, vec2(inf, 0.0f), vec2(0.0f, 1.0f));
        EXPECT_FALSE(std::isnan(l)) << h.name;
        EXPECT_GE(l, 0.0f) << h.name;
    }
    EXPECT_EQ(level(HeightLod::minor, vec2(16.0f, 0.0f), vec2(32.0f, 0.0f)), 0.0f);  // a line
    EXPECT_NEAR(level(HeightLod::major, vec2(16.0f, 0.0f), vec2(32.0f, 0.0f)), 5.0f, kTolerance);
    // A zero view vector (an unnormalisable input) still gives a level.
    EXPECT_FALSE(std::isnan(pixel_height_lod(kSize, vec2(0.0f), vec2(0.0f), vec3(0.0f),
                                             params(HeightLod::step), true)));
}

// `step`: the full depth offset is s tan(theta) uv; a layered march (steep, pom) steps it in
// layer_count layers, the others in one. At 60 degrees from the normal, s = 0.05, 256 texels:
// 22.17 texels in all, 2.77 per step at 8 layers: levels log2 22.17 = 4.47 and log2 2.77 = 1.47.
TEST(HeightLod, StepLevelFromTheSearchStep) {
    const vec3 v = view_at(60.0f);
    const float offset_texels = 0.05f * std::tan(60.0f * 3.14159265f / 180.0f) * 256.0f;
    const vec2 none(0.0f);
    EXPECT_NEAR(pixel_height_lod(kSize, none, none, v, params(HeightLod::step, 8), true),
                std::log2(offset_texels / 8.0f), kTolerance);
    EXPECT_NEAR(pixel_height_lod(kSize, none, none, v, params(HeightLod::step, 8), false),
                std::log2(offset_texels), kTolerance);
    // 128 layers: 0.17 texel per step, finer than level 0's texels: level 0.
    EXPECT_EQ(pixel_height_lod(kSize, none, none, v, params(HeightLod::step, 128), true), 0.0f);
    // Layers by view angle (Tatarchuk): 8 to 32 at cos 0.5 is mix(32, 8, 0.5) = 20 layers.
    TechniqueParams p = params(HeightLod::step);
    p.max_layers = 32;
    EXPECT_NEAR(pixel_height_lod(kSize, none, none, v, p, true), std::log2(offset_texels / 20.0f),
                kTolerance);
    // In a curved shell a layer spans the ray's stay over n: on a convex base that bends the ray
    // by c = s (w^T II w) / 2 = 0.2 (w = tan 60° along x), L = 2 / (1 + sqrt(1 - 4c)).
    TechniqueParams curved = params(HeightLod::step, 8);
    curved.silhouettes = 1;
    curved.shape_ts = vec3(2.0f * 0.2f / (0.05f * 3.0f), 0.0f, 0.0f);
    const float stay = 2.0f / (1.0f + std::sqrt(1.0f - 0.8f));
    EXPECT_NEAR(pixel_height_lod(kSize, none, none, v, curved, true),
                std::log2(offset_texels * stay / 8.0f), kTolerance);
    // Straight down the ray does not move: level 0. The footprint does not enter.
    EXPECT_EQ(pixel_height_lod(kSize, vec2(0.1f), vec2(0.1f), vec3(0.0f, 0.0f, 1.0f),
                               params(HeightLod::step), true),
              0.0f);
}

}  // namespace
}  // namespace parallax
