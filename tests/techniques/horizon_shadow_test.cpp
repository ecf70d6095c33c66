// The shadow method `horizon` (shaders/common/horizon_shadow.glsl) on its baked map: a floor
// point before a one-texel wall reads the wall's elevation back to the map's 8-bit step at the
// reference depth and at twice it; the light just above it is lit, just below hidden; a disk
// centred on it is half hidden; the azimuth blend reads one layer or two (also across 360°);
// no light direction gives a share outside [0, 1], a NaN or more than two fetches.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "bake/horizon_map.hpp"
#include "bake/horizon_map_textures.hpp"
#include "core/shared_code.hpp"
#include "support/height_fields.hpp"

namespace parallax::shader {
namespace {

using testing::kPi;
const auto light_from = testing::view_from_angles;

constexpr int kSize = 64;
constexpr int kWall = 40;   // the wall's column: height 1, the floor 0
constexpr int kPoint = 30;  // the floor point's column: 10 texels before the wall

struct WallMap {
    Texture2D material =
        testing::height_texture(kSize, [](int x, int) { return x == kWall ? 1.0f : 0.0f; });
    HorizonMapTextures map = make_horizon_map_textures(bake_horizon_map(material, 8), 0);
    BakedData baked{};
    WallMap() { map.attach(baked); }
};

TraceResult floor_hit() {
    TraceResult hit{};
    hit.uv = vec2((kPoint + 0.5f) / kSize, 20.5f / kSize);
    hit.height = 0.0f;
    hit.hit = true;
    return hit;
}

TechniqueParams at_depth(float depth) {
    TechniqueParams p{};
    p.depth_scale = depth;
    return p;
}

double degrees(double radians) {
    return radians * 180.0 / kPi;
}

TEST(HorizonShadow, AWallsElevationReadsBackToTheMapsStep) {
    const WallMap w;
    for (const float depth : {0.05f, 0.1f}) {
        // The wall's top is 10 texels = 10/64 uv away and `depth` above the floor.
        const double exact = degrees(std::atan(depth / (10.0 / kSize)));
        int fetches = 0;
        const double read = degrees(horizon_elevation(w.baked.horizon, floor_hit().uv,
                                                      light_from(10.0, 0.0), depth, fetches));
        // Half of the 8-bit step (90°/255) at the reference depth; at twice the depth the
        // decoding's slope (d/dA atan(2 tan A) = 1.56 at 17.7°) stretches it to 0.28°.
        EXPECT_NEAR(read, exact, depth == 0.05f ? 0.18 : 0.28) << depth;
        EXPECT_EQ(fetches, 1);
        const TechniqueParams p = at_depth(depth);
        EXPECT_EQ(horizon_shadow_hidden(w.baked.horizon, floor_hit(), light_from(exact + 1.0, 0.0),
                                        0.0f, p, fetches),
                  0.0f);
        EXPECT_EQ(horizon_shadow_hidden(w.baked.horizon, floor_hit(), light_from(exact - 1.0, 0.0),
                                        0.0f, p, fetches),
                  1.0f);
        // A 3° disk centred on the wall's edge: half, to the step's share of the disk (0.28° of
        // 3° moves the chord 0.09 radii: 0.06 of the area).
        const float half =
            horizon_shadow_hidden(w.baked.horizon, floor_hit(), light_from(exact, 0.0),
                                  float(3.0 * kPi / 180), p, fetches);
        EXPECT_NEAR(half, 0.5f, 0.06f) << depth;
    }
}

TEST(HorizonShadow, TheAzimuthBlendReadsOneLayerOrTwo) {
    const WallMap w;
    const vec2 uv = floor_hit().uv;
    for (const auto& [azimuth, expected] :
         {std::pair{20.0, 1}, std::pair{100.0, 1}, std::pair{150.0, 2}, std::pair{330.0, 2},
          std::pair{200.0, 1}}) {
        int fetches = 0;
        const float h =
            horizon_elevation(w.baked.horizon, uv, light_from(30.0, azimuth), 0.05f, fetches);
        EXPECT_EQ(fetches, expected) << azimuth;
        EXPECT_GE(h, 0.0f);
    }
    // Between 0° and 45° the blend lies between the two stored horizons.
    int f = 0;
    const float at0 = horizon_elevation(w.baked.horizon, uv, light_from(30.0, 0.0), 0.05f, f);
    const float at45 = horizon_elevation(w.baked.horizon, uv, light_from(30.0, 45.0), 0.05f, f);
    const float between = horizon_elevation(w.baked.horizon, uv, light_from(30.0, 20.0), 0.05f, f);
    EXPECT_LE(between, std::max(at0, at45));
    EXPECT_GE(between, std::min(at0, at45));
    EXPECT_GT(at0, at45);  // the wall is nearest straight along +u
}

TEST(HorizonShadow, NoLightGivesAShareOutsideTheUnitIntervalOrANaN) {
    const WallMap w;
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    int fetches = 0;
    // Below the tangent plane: hidden without a fetch; straight up: lit.
    EXPECT_EQ(horizon_shadow_hidden(w.baked.horizon, floor_hit(), vec3(0.0f, 0.6f, -0.8f), 0.0f,
                                    at_depth(0.05f), fetches),
              1.0f);
    EXPECT_EQ(fetches, 0);
    EXPECT_EQ(horizon_shadow_hidden(w.baked.horizon, floor_hit(), vec3(0.0f, 0.0f, 1.0f), 0.0f,
                                    at_depth(0.05f), fetches),
              0.0f);
    for (int n = 0; n < 2000; ++n) {
        const vec3 light =
            normalize(vec3(unit(rng), unit(rng), unit(rng)) + vec3(0.0f, 0.0f, 0.0f));
        TraceResult hit = floor_hit();
        hit.uv = vec2(unit(rng), unit(rng)) * 3.0f;
        const float radius = n % 2 == 0 ? 0.0f : 0.3f * (unit(rng) + 1.0f);
        int f = 0;
        const float share = horizon_shadow_hidden(w.baked.horizon, hit, light, radius,
                                                  at_depth(0.2f * (unit(rng) + 1.0f)), f);
        ASSERT_TRUE(share >= 0.0f && share <= 1.0f) << n;
        ASSERT_LE(f, 2);
    }
}

}  // namespace
}  // namespace parallax::shader
