// The CPU renderer against closed forms: coverage and uv of a plane seen straight down, the
// seen point of a constant-height shell at an oblique view (which checks the whole chain of
// tangent frame, view vector, technique and depth AOV), and a sphere's projected disc.
#include <cmath>

#include <gtest/gtest.h>

#include "core/scene.hpp"
#include "cpu/cpu_renderer.hpp"

namespace parallax {
namespace {

// A scene around an in-memory material whose height is `height` everywhere.
Scene constant_height_scene(const SceneDescription& description, float height) {
    Scene scene;
    scene.description = description;
    scene.material.name = "constant";
    scene.material.rgba = ImageF(64, 64, 4, 0.5f);
    for (std::size_t i = 3; i < scene.material.rgba.samples.size(); i += 4) {
        scene.material.rgba.samples[i] = height;
    }
    scene.texture = make_texture(scene.material.rgba);
    scene.mesh = make_mesh(description.mesh);
    return scene;
}

// The plane is 2x2 at y = 0 with u = x + 1 and v = 1 - z (docs/meshes.md).
glm::vec3 plane_point(glm::vec2 uv) {
    return glm::vec3(uv.x - 1.0f, 0.0f, 1.0f - uv.y);
}

TEST(CpuRenderer, PlaneStraightDownCentreAndCoverage) {
    SceneDescription d;
    d.mesh = "plane";
    d.technique = Technique::none;
    d.width = d.height = 65;  // odd: the centre pixel's centre is the image centre
    d.camera.pitch_deg = 90.0f;
    d.camera.distance = 3.0f;
    const Scene scene = constant_height_scene(d, 1.0f);
    const Frame f = render_cpu(scene);
    const std::size_t centre = 32 * 65 + 32;
    ASSERT_EQ(f.mask[centre], 1.0f);
    // 1e-4 uv: float interpolation across a 2-unit quad, nothing else.
    EXPECT_NEAR(f.u[centre], 1.0f, 1e-4f);
    EXPECT_NEAR(f.v[centre], 1.0f, 1e-4f);
    EXPECT_NEAR(f.depth[centre], 3.0f, 1e-4f);
    // Coverage: pixel centres whose ray hits |x|, |z| <= 1. Exact count, except that centres
    // within float rounding of the square's edge may go either way (at most the 4 x 65 border).
    const float half = 3.0f * std::tan(glm::radians(d.camera.fov_y_deg) * 0.5f);
    int expected = 0;
    for (int y = 0; y < 65; ++y) {
        for (int x = 0; x < 65; ++x) {
            const float nx = ((x + 0.5f) / 65.0f * 2.0f - 1.0f) * half;
            const float ny = ((y + 0.5f) / 65.0f * 2.0f - 1.0f) * half;
            expected += std::fabs(nx) <= 1.0f && std::fabs(ny) <= 1.0f;
        }
    }
    EXPECT_NEAR(double(f.stats.covered_pixels), double(expected), 4.0 * 65.0);
    EXPECT_EQ(f.stats.mean_fetches, 0.0);  // `none` fetches nothing to find its texel
}

// On a constant-height shell, `parallax` is exact: its seen point must be where the pixel's
// ray meets the plane y = -(1 - c) s. The `none` frame gives each pixel's ray (through its
// seen point on y = 0), from which the expected uv and eye distance follow in closed form.
TEST(CpuRenderer, ConstantHeightSeenPointMatchesRayPlaneIntersection) {
    for (const float yaw : {0.0f, 70.0f, 200.0f}) {
        SceneDescription d;
        d.mesh = "plane";
        d.width = 96;
        d.height = 64;
        d.camera.yaw_deg = yaw;
        d.camera.pitch_deg = 40.0f;
        d.depth_scale = 0.1f;
        const float c = 0.25f;
        d.technique = Technique::none;
        const Frame flat = render_cpu(constant_height_scene(d, c));
        d.technique = Technique::parallax;
        const Frame deep = render_cpu(constant_height_scene(d, c));
        const glm::vec3 eye = d.camera.eye();
        const float plane_y = -(1.0f - c) * d.depth_scale;  // plane uv_scale is 1
        int checked = 0;
        for (std::size_t i = 0; i < flat.mask.size(); ++i) {
            if (flat.mask[i] == 0.0f) {
                continue;
            }
            const glm::vec3 ray = glm::normalize(plane_point({flat.u[i], flat.v[i]}) - eye);
            const float t = (plane_y - eye.y) / ray.y;
            const glm::vec3 hit = eye + t * ray;
            // 1e-3 uv = 0.06 texel of a 64-texel map: float rounding of v.xy / v.z at 40 deg.
            ASSERT_NEAR(deep.u[i], hit.x + 1.0f, 1e-3f) << "yaw " << yaw << " pixel " << i;
            ASSERT_NEAR(deep.v[i], 1.0f - hit.z, 1e-3f) << "yaw " << yaw << " pixel " << i;
            ASSERT_NEAR(deep.depth[i], t, 1e-3f) << "yaw " << yaw << " pixel " << i;
            ++checked;
        }
        EXPECT_GT(checked, 1000);
    }
}

TEST(CpuRenderer, SphereCoversItsProjectedDisc) {
    SceneDescription d;
    d.mesh = "sphere";
    d.technique = Technique::none;
    d.width = d.height = 200;
    d.camera.distance = 3.0f;
    const Frame f = render_cpu(constant_height_scene(d, 1.0f));
    // The unit sphere at distance 3 subtends a cone of half-angle asin(1/3); on the image plane
    // that is a disc (at the image centre) of radius tan(asin(1/3)) / tan(fov/2) half-heights.
    const double r_px = std::tan(std::asin(1.0 / 3.0)) /
                        std::tan(glm::radians(double(d.camera.fov_y_deg)) / 2.0) * 100.0;
    const double disc = M_PI * r_px * r_px;
    // 1 %: the 64-segment tessellation's polygon is inscribed in the circle (area deficit
    // about (2 pi / 64)^2 / 6 = 0.16 %), plus the outline pixels' rounding.
    EXPECT_NEAR(double(f.stats.covered_pixels), disc, 0.01 * disc);
}

}  // namespace
}  // namespace parallax
