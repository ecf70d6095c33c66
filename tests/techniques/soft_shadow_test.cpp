// The soft shadows of a disk light (shaders/common/soft_shadow.glsl) against the closed forms
// truth is held to (tests/truth/truth_shadow_test.cpp): a flat field hides the disk's segment
// below the tangent plane; a floor point before a full-height wall the segment below the wall's
// top edge, whose elevation falls with the distance to the wall (the penumbra widens away from
// the blocker: contact hardening); no input reads more than MAX_LAYERS - 1 heights or leaves
// [0, 1].
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/shared_code.hpp"
#include "core/texture.hpp"
#include "support/height_fields.hpp"

namespace parallax::shader {
namespace {

using testing::height_texture;
using testing::kPi;

// The unit vector towards the light, elevation and azimuth in degrees.
const auto light_from = testing::view_from_angles;

constexpr int kSize = 128;

TechniqueParams params(float depth, int layers) {
    TechniqueParams p{};
    p.depth_scale = depth;
    p.min_layers = layers;
    p.max_layers = layers;
    return p;
}

float hidden(const Texture2D& t, vec2 uv, float height, vec3 light, double radius_deg,
             const TechniqueParams& p, int* fetches = nullptr) {
    TraceResult hit{};
    hit.uv = uv;
    hit.height = height;
    hit.hit = true;
    int f = 0;
    const float h =
        soft_shadow_hidden(sampler2D{&t}, hit, light, float(radius_deg * kPi / 180), p, f);
    if (fetches != nullptr) {
        *fetches = f;
    }
    return h;
}

TEST(SoftShadow, TheDisksShareBelowAChordIsTheSegmentsArea) {
    EXPECT_NEAR(disk_share_below(0.0f), 0.5f, 1e-6f);
    EXPECT_NEAR(disk_share_below(1.0f), 0.0f, 1e-6f);
    EXPECT_NEAR(disk_share_below(-1.0f), 1.0f, 1e-6f);
    // (acos 0.5 - 0.5 sqrt(0.75)) / pi = (pi / 3 - sqrt(3) / 4) / pi.
    EXPECT_NEAR(disk_share_below(0.5f), (kPi / 3 - std::sqrt(3.0) / 4) / kPi, 1e-6);
    EXPECT_NEAR(disk_share_below(-0.5f) + disk_share_below(0.5f), 1.0f, 1e-6f);
    EXPECT_EQ(disk_share_below(7.0f), 0.0f);  // clamped: no NaN beyond the disk
    EXPECT_EQ(disk_share_below(-7.0f), 1.0f);
}

// A flat field hides only what the tangent plane does: the segment below e / α radii.
TEST(SoftShadow, AFlatFieldHidesTheDiskBelowTheTangentPlane) {
    for (const float c : {0.0f, 0.4f, 1.0f}) {
        const Texture2D flat = height_texture(kSize, [&](int, int) { return c; });
        for (const double radius : {2.0, 10.0}) {
            for (const double e : {-15.0, -9.0, -3.0, 0.0, 1.0, 5.0, 9.5, 30.0, 90.0}) {
                for (const double a : {0.0, 100.0, 250.0}) {
                    const float expected = disk_share_below(float(e / radius));
                    EXPECT_NEAR(hidden(flat, vec2(0.3f, 0.6f), c, light_from(e, a), radius,
                                       params(0.05f, 32)),
                                expected, 1e-5f)
                        << "height " << c << " elevation " << e << " radius " << radius;
                }
            }
        }
    }
}

// A wall of full height over texels x in [64, 80) on a floor at 0: the bilinear field reaches 1
// at x = 64 (a texel centre). From a floor point at texel x0 the wall's top edge stands at
// H = atan(s / ((64 - x0) / kSize)) towards +x, and hides the segment below (e - H) / α radii of
// a disk at elevation e. 256 layers sample the ramp finely (a step is below a texel); 0.03 allows
// for the last sample before the edge. The penumbra is where 0 < share < 1: it must be there,
// and be wider (in texels) at a lower light, whose rays run further per height.
TEST(SoftShadow, AWallHidesTheSegmentBelowItsEdge) {
    const Texture2D wall =
        height_texture(kSize, [](int x, int) { return x >= 64 && x < 80 ? 1.0f : 0.0f; });
    const float s = 0.05f;
    for (const double radius : {2.0, 5.0}) {
        int previous_width = 0;
        for (const double e : {35.0, 20.0, 10.0}) {
            int penumbra = 0;
            for (int x0 = 0; x0 < 63; ++x0) {
                const vec2 uv((float(x0) + 0.5f) / kSize, 0.5f);
                const double edge = std::atan(s / ((64.0 - x0) / kSize)) * 180 / kPi;
                const float expected = disk_share_below(float((e - edge) / radius));
                const float h = hidden(wall, uv, 0.0f, light_from(e, 0.0), radius, params(s, 256));
                EXPECT_NEAR(h, expected, 0.03f)
                    << "elevation " << e << " radius " << radius << " x0 " << x0;
                penumbra += expected > 0.02f && expected < 0.98f;
            }
            EXPECT_GT(penumbra, previous_width) << "elevation " << e << " radius " << radius;
            previous_width = penumbra;
        }
        // The light behind the point (away from the wall): only its own disk's part below the
        // tangent plane, none at 20°.
        EXPECT_EQ(hidden(wall, vec2(60.5f / kSize, 0.5f), 0.0f, light_from(20.0, 180.0), radius,
                         params(s, 256)),
                  0.0f);
    }
}

// Any field, point, light (below the horizon, edge-on, overhead), radius and depth: a share in
// [0, 1] within MAX_LAYERS - 1 fetches.
TEST(SoftShadow, EveryInputIsAShareWithinTheBound) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const Texture2D noise = height_texture(kSize, [&](int, int) { return unit(rng); });
    for (const double e : {-90.0, -30.0, -1.0, 0.0, 0.5, 5.0, 45.0, 89.9, 90.0}) {
        for (const double radius : {1e-4, 1.0, 30.0}) {
            for (const float depth : {0.0f, 0.05f, 10.0f}) {
                for (const float h : {0.0f, 0.5f, 1.0f, 2.0f, -1.0f}) {
                    int fetches = 0;
                    const float share = hidden(noise, vec2(0.37f, -5.2f), h, light_from(e, 77.0),
                                               radius, params(depth, 256), &fetches);
                    EXPECT_TRUE(share >= 0.0f && share <= 1.0f)
                        << e << " " << radius << " " << depth << " " << h << ": " << share;
                    EXPECT_LE(fetches, MAX_LAYERS - 1);
                }
            }
        }
    }
}

}  // namespace
}  // namespace parallax::shader
