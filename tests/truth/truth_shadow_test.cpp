// Truth's shadow rays on a tall block: points on the floor behind it (away from a low light)
// are shadowed, points beside it, in front of it, on its top or beyond the shadow's end are
// not, and with shadows on the colour there drops to ambient. Every point is derived by hand
// from the block's shape and the light.
#include <cmath>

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

}  // namespace
}  // namespace parallax
