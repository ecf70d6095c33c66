// Truth's shadow rays on a tall block: points on the floor behind it (away from a low light)
// are shadowed, points beside it, in front of it, on its top or beyond the shadow's end are
// not, and with shadows on the colour there drops to ambient. A disk light hides the share of
// the disk behind the horizon or the block's edge. Every point and share is derived by hand from
// the block's shape and the light.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "truth/truth_renderer.hpp"
#include "truth/truth_scenes.hpp"

namespace parallax {
namespace {

constexpr int kSize = 64;
constexpr float kDepth = 0.25f;  // shell depth: the block is 0.25 world units tall

// A block D = 1 over the texels [24, 40)^2, i.e. uv in [0.375, 0.625]^2, world
// x in [-0.625, -0.375], z in [0.375, 0.625]; D = 0 elsewhere (clamp wrap: also beyond uv 1).
// The micro-mesh's grid points sit at texel corners, so its walls are ramps from 23 / 64 to
// 25 / 64 and from 39 / 64 to 41 / 64: the points below keep more than 3 texels from them.
Scene block_scene(const Light& light, bool shadows) {
    SceneDescription d;
    d.mesh = "plane";
    d.width = 96;
    d.height = 64;
    d.camera.pitch_deg = 90.0f;  // straight down: every floor point is seen directly
    d.camera.distance = 3.0f;
    d.depth_scale = kDepth;
    d.light = light;
    d.shadows = shadows;
    return testing::height_field_scene(
        d, kSize,
        [](glm::vec2 uv) {
            const bool inside = uv.x > 0.375f && uv.x < 0.625f && uv.y > 0.375f && uv.y < 0.625f;
            return inside ? 1.0f : 0.0f;
        },
        Wrap::clamp_to_edge);
}

// The pixel whose area holds world point p.
std::size_t pixel_of(const SceneDescription& d, glm::vec3 p) {
    const glm::vec4 clip = d.camera.projection(float(d.width) / float(d.height)) * d.camera.view() *
                           glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip.x, clip.y) / clip.w;
    const int x = int(std::floor((ndc.x * 0.5f + 0.5f) * float(d.width)));
    const int y = int(std::floor((0.5f - ndc.y * 0.5f) * float(d.height)));
    return std::size_t(y) * d.width + x;
}

Light directional(glm::vec3 towards_light) {
    Light light;
    light.vector = glm::normalize(towards_light);
    return light;
}

constexpr float kFloor = -kDepth;

// Light from -x at elevation atan(1/2) = 26.6 degrees: the block's top edge at
// x = 39 / 64 - 1 = -0.391 casts the shadow 0.25 / 0.5 = 0.5 further, to x = 0.109, within
// the block's z band.
TEST(TruthShadow, LowDirectionalLightShadowsTheFloorBehindTheBlock) {
    const Scene scene = block_scene(directional({-1.0f, 0.5f, 0.0f}), false);
    const Frame f = render_truth(scene, TruthScene(scene));
    const SceneDescription& d = scene.description;
    const struct {
        glm::vec3 point;
        float shadow;
    } expected[] = {
        {{-0.1f, kFloor, 0.5f}, 1.0f},   // behind the block, mid-shadow
        {{0.05f, kFloor, 0.45f}, 1.0f},  // 0.06 before the shadow's end
        {{0.3f, kFloor, 0.5f}, 0.0f},    // 0.19 beyond the shadow's end
        {{-0.1f, kFloor, 0.85f}, 0.0f},  // beside the block (its z band ends at 0.641)
        {{-0.5f, 0.0f, 0.5f}, 0.0f},     // on top of the block
        {{-0.8f, kFloor, 0.5f}, 0.0f},   // in front of the block, facing the light
    };
    for (const auto& e : expected) {
        const std::size_t i = pixel_of(d, e.point);
        ASSERT_EQ(f.mask[i], 1.0f);
        // Exact: the shadow AOV is 0 or 1, and each point is far from any shadow edge.
        EXPECT_EQ(f.shadow[i], e.shadow) << e.point.x << "," << e.point.z;
    }
}

// With shadows on, a shadowed point keeps only the ambient term, ambient * albedo =
// 0.12 * 0.5; without them it gets the diffuse term as a lit point does. On the flat floor (no
// bump) with light_ts.z = sin(26.6 deg) = 0.447 that is 0.06 + 0.5 * 0.447 = 0.284, plus a
// Blinn-Phong highlight below 2e-4 (0.25 * (n.h)^48 with n.h <= 0.86 for a near-vertical view).
TEST(TruthShadow, ShadowsDropTheColourToAmbient) {
    const glm::vec3 shadowed(-0.1f, kFloor, 0.5f);
    const glm::vec3 lit(0.3f, kFloor, 0.5f);
    const float ambient = 0.12f * 0.5f;
    const float diffuse = 0.5f * std::sin(std::atan(0.5f));
    for (const bool shadows : {false, true}) {
        const Scene scene = block_scene(directional({-1.0f, 0.5f, 0.0f}), shadows);
        const Frame f = render_truth(scene, TruthScene(scene));
        const std::size_t s = pixel_of(scene.description, shadowed);
        const std::size_t l = pixel_of(scene.description, lit);
        for (int c = 0; c < 3; ++c) {
            // 1e-5: float rounding of one multiply-add chain; 1e-3: the highlight, above.
            EXPECT_NEAR(f.color.samples[s * 3 + c], shadows ? ambient : ambient + diffuse,
                        shadows ? 1e-5f : 1e-3f);
            EXPECT_NEAR(f.color.samples[l * 3 + c], ambient + diffuse, 1e-3f);
        }
        EXPECT_EQ(f.shadow[s], 1.0f);  // the AOV does not depend on the flag
    }
}

// A point light in front of the block's +x wall, 0.1 above the floor: a floor point on the far
// side of the block is shadowed (the block is between), and a floor point at x = 0.05 is lit,
// although its ray, continued past the light, would run into the wall: shadow rays stop at
// the light.
TEST(TruthShadow, PointLightShadowRaysStopAtTheLight) {
    Light light;
    light.kind = Light::Kind::point;
    light.vector = glm::vec3(-0.2f, kFloor + 0.1f, 0.5f);
    const Scene scene = block_scene(light, false);
    const Frame f = render_truth(scene, TruthScene(scene));
    const std::size_t behind = pixel_of(scene.description, {-0.8f, kFloor, 0.5f});
    const std::size_t before_light = pixel_of(scene.description, {0.05f, kFloor, 0.5f});
    EXPECT_EQ(f.shadow[behind], 1.0f);        // exact: 0 or 1
    EXPECT_EQ(f.shadow[before_light], 0.0f);  // exact: 0 or 1
}

// A disk light (angular radius α, Light::angular_radius_deg) whose centre stands e above the
// horizon of a flat floor: the floor itself hides the part of the disk below the horizon, for a
// disk (α small) the segment below a chord x = e / α radii from its centre,
// (acos x - x sqrt(1 - x^2)) / pi of it. truth's 64 rays (32 opposite pairs on Vogel's spiral)
// give any straight edge's share to within 0.05 (measured over every offset and direction of
// the edge; 0.011 on average), an edge through the centre exactly.
double hidden_below_chord(double x) {
    x = std::clamp(x, -1.0, 1.0);
    return (std::acos(x) - x * std::sqrt(1.0 - x * x)) / std::numbers::pi;
}

Light disk_light(double elevation_deg, float radius_deg) {
    const double e = elevation_deg * std::numbers::pi / 180.0;
    Light light = directional({float(-std::cos(e)), float(std::sin(e)), 0.0f});
    light.angular_radius_deg = radius_deg;
    return light;
}

TEST(TruthShadow, ADiskLightHalfBelowTheHorizonHidesTheSegmentBelowIt) {
    SceneDescription d;
    d.mesh = "plane";
    d.width = 32;
    d.height = 24;
    d.camera.pitch_deg = 90.0f;
    d.camera.distance = 3.0f;
    d.depth_scale = kDepth;
    for (const double e : {0.0, 5.0, -5.0, 2.0, 9.0, 12.0, -12.0}) {
        d.light = disk_light(e, 10.0f);
        const Scene scene = testing::constant_height_scene(d, 0.5f);
        const Frame f = render_truth(scene, TruthScene(scene));
        const double expected = hidden_below_chord(e / 10.0);
        const double tolerance = e == 0.0 ? 1e-3 : 0.05;
        const std::size_t centre = pixel_of(d, {0.0f, -0.5f * kDepth, 0.0f});
        ASSERT_EQ(f.mask[centre], 1.0f);
        std::printf("disk 10° at %5.1f°: hidden %.4f, segment %.4f\n", e, f.shadow[centre],
                    expected);
        EXPECT_NEAR(f.shadow[centre], expected, tolerance) << "elevation " << e;
    }
}

// The block's shadow under a disk of radius 5° at the centre's elevation 26.6° (tan = 1/2): the
// block's top edge, where the bilinear field starts to fall at its last full texel's centre
// (x_e = 39.5 / 64 - 1, 0.25 above the floor), stands at elevation β = atan(0.25 / (x - x_e))
// seen from floor point x and hides the part of the disk below it, the segment of
// (centre - β) / α radii. The edge is a straight line across the disk up to its turn over ±5° of
// azimuth (0.4 % of the height): the same 0.05 as above.
TEST(TruthShadow, ADiskLightsPenumbraFollowsTheBlocksEdge) {
    const double centre = std::atan(0.5);
    const double radius = 5.0 * std::numbers::pi / 180.0;
    const Light light = disk_light(centre * 180.0 / std::numbers::pi, 5.0f);
    const Scene scene = block_scene(light, true);
    const Frame f = render_truth(scene, TruthScene(scene));
    const double edge = 39.5 / 64.0 - 1.0;
    // Floor points in the hard shadow, out of it, where the edge crosses the disk's centre, and
    // where it stands half a radius below it; each is judged at its pixel's own seen point
    // (a pixel is 0.034 wide here: 0.8° of the edge's elevation).
    int penumbra = 0;
    for (const float x :
         {-0.1f, 0.3f, float(edge + 0.5), float(edge + 0.25 / std::tan(centre - 0.5 * radius))}) {
        const std::size_t i = pixel_of(scene.description, {x, kFloor, 0.5f});
        ASSERT_EQ(f.mask[i], 1.0f);
        const double seen_x = double(f.u[i]) - 1.0;  // the plane's u = x + 1
        const double edge_elevation = std::atan(0.25 / (seen_x - edge));
        const double expected = hidden_below_chord((centre - edge_elevation) / radius);
        std::printf("block, disk 5°, floor x %6.3f: hidden %.4f, segment %.4f\n", seen_x,
                    f.shadow[i], expected);
        EXPECT_NEAR(f.shadow[i], expected, 0.05) << "x " << seen_x;
        penumbra += expected > 0.05 && expected < 0.95;
        // The colour keeps the visible share of the light's diffuse term.
        const float ambient = 0.12f * 0.5f;
        const float diffuse = 0.5f * std::sin(std::atan(0.5f));
        EXPECT_NEAR(f.color.samples[i * 3], ambient + (1.0f - f.shadow[i]) * diffuse, 1e-3f);
    }
    EXPECT_EQ(penumbra, 2) << "two of the points must lie in the penumbra";
}

}  // namespace
}  // namespace parallax
