// Truth on the plane against closed forms: a constant height (the displaced plane), a planar
// ramp (a tilted plane) and a step (a vertical wall), each hit computed from the pixel's ray
// independently of the renderer.
#include <cmath>

#include <gtest/gtest.h>

#include "truth/truth_renderer.hpp"
#include "truth/truth_scenes.hpp"

namespace parallax {
namespace {

using testing::height_field_scene;
using testing::pixel_ray;
using testing::plane_uv;
using testing::Ray;

constexpr int kSize = 64;  // material texels per side

SceneDescription plane_view(float yaw, float pitch, float depth_scale) {
    SceneDescription d;
    d.mesh = "plane";
    d.width = 96;
    d.height = 64;
    d.camera.yaw_deg = yaw;
    d.camera.pitch_deg = pitch;
    d.depth_scale = depth_scale;
    return d;
}

// D = c everywhere: the micro-mesh is the plane y = -(1 - c) s (uv_scale 1), so every ray that
// meets that plane inside the 2 x 2 square hits it there, and every other ray misses.
TEST(TruthPlane, ConstantHeightHitsTheDisplacedPlane) {
    double worst_texels = 0.0;
    double worst_depth = 0.0;
    for (const float yaw : {0.0f, 70.0f, 200.0f}) {
        for (const float c : {0.25f, 1.0f}) {
            const SceneDescription d = plane_view(yaw, 40.0f, 0.1f);
            const Scene scene = height_field_scene(d, kSize, [c](glm::vec2) { return c; });
            const Frame f = render_truth(scene, TruthScene(scene));
            const double plane_y = -(1.0 - c) * d.depth_scale;
            int hits = 0;
            for (int y = 0; y < d.height; ++y) {
                for (int x = 0; x < d.width; ++x) {
                    const std::size_t i = std::size_t(y) * d.width + x;
                    const Ray ray = pixel_ray(d, x, y);
                    const double t = testing::ray_plane_distance(ray, plane_y);
                    const glm::dvec3 p = ray.origin + t * ray.direction;
                    // Centres within 1e-3 of the square's edge may go either way.
                    const double edge = std::max(std::fabs(p.x), std::fabs(p.z));
                    if (std::fabs(edge - 1.0) < 1e-3) {
                        continue;
                    }
                    ASSERT_EQ(f.mask[i], edge < 1.0 ? 1.0f : 0.0f) << "pixel " << x << "," << y;
                    if (edge > 1.0) {
                        continue;
                    }
                    const glm::dvec2 uv = plane_uv(p);
                    worst_texels = std::max({worst_texels, std::fabs(f.u[i] - uv.x) * kSize,
                                             std::fabs(f.v[i] - uv.y) * kSize});
                    worst_depth = std::max(worst_depth, std::fabs(f.depth[i] - t));
                    ++hits;
                }
            }
            EXPECT_GT(hits, 1000) << "yaw " << yaw;
        }
    }
    // 2e-4 texel (3e-6 world units; measured 4e-5): float rounding of the ray, of Embree's
    // barycentrics and of their blend, at an eye 3.2 units away; a wrong plane height or
    // pixel centre would be off by a good fraction of a texel.
    EXPECT_LT(worst_texels, 2e-4);
    EXPECT_LT(worst_depth, 5e-6);  // world units (measured 6e-7): the same rounding
}

// D(u) = u (clamp wrap): the bilinear field is exactly linear between the first and last texel
// centres, and so is the micro-mesh between the grid points there (u in [1/64, 63/64]): the
// plane y = -(1 - u) s = s x. Rays whose closed-form hit lies in [2/64, 62/64] meet nothing
// before it (the surface outside the window is lower, or, beyond u = 1, passed above).
TEST(TruthPlane, PlanarRampHitsTheTiltedPlane) {
    const SceneDescription d = plane_view(30.0f, 35.0f, 0.1f);
    const Scene scene = height_field_scene(
        d, kSize, [](glm::vec2 uv) { return uv.x; }, Wrap::clamp_to_edge);
    const Frame f = render_truth(scene, TruthScene(scene));
    const double s = d.depth_scale;
    double worst_texels = 0.0;
    int checked = 0;
    for (int y = 0; y < d.height; ++y) {
        for (int x = 0; x < d.width; ++x) {
            const Ray ray = pixel_ray(d, x, y);
            // o.y + t d.y = s (o.x + t d.x)
            const double t =
                (ray.origin.y - s * ray.origin.x) / (s * ray.direction.x - ray.direction.y);
            const glm::dvec2 uv = plane_uv(ray.origin + t * ray.direction);
            if (uv.x < 2.0 / kSize || uv.x > 62.0 / kSize || uv.y < 0.02 || uv.y > 1.98) {
                continue;
            }
            const std::size_t i = std::size_t(y) * d.width + x;
            ASSERT_EQ(f.mask[i], 1.0f);
            worst_texels = std::max(
                {worst_texels, std::fabs(f.u[i] - uv.x) * kSize, std::fabs(f.v[i] - uv.y) * kSize});
            ++checked;
        }
    }
    EXPECT_GT(checked, 500);
    // 2e-4 texel (measured 5e-5): float rounding only (the micro-mesh is exact on this field),
    // as on the flat plane.
    EXPECT_LT(worst_texels, 2e-4);
}

// A step: D = 1 for u < 0.5, 0.2 beyond (clamp wrap). Seen from +x, rays that reach u = 0.5
// between the floor and the top hit the step's wall there. The bilinear field the techniques
// sample ramps from 1 to 0.2 between the texel centres 31.5 / 64 and 32.5 / 64: a planar ramp
// one texel wide centred on the wall. Truth's micro-vertices lie on those centres and its hits
// are exact, so every wall hit lies within half a texel of u = 0.5, on that ramp up to
// rounding.
TEST(TruthPlane, StepWallIsHitOnTheBilinearRamp) {
    const SceneDescription d = plane_view(90.0f, 30.0f, 0.2f);
    const Scene scene = height_field_scene(
        d, kSize, [](glm::vec2 uv) { return uv.x < 0.5f ? 1.0f : 0.2f; }, Wrap::clamp_to_edge);
    const Frame f = render_truth(scene, TruthScene(scene));
    const double s = d.depth_scale;
    const double wall_x = 0.5 - 1.0;  // u = 0.5
    // The ramp: D(u) = 1 - 0.8 (64 u - 31.5), so y = -(1 - D) s = -0.8 s (64 (x + 1) - 31.5).
    const double ramp_slope = -0.8 * s * kSize;  // dy/dx
    const double ramp_y0 = -0.8 * s * (kSize - 31.5);
    double worst_wall_u = 0.0;
    double worst_ramp = 0.0;
    int checked = 0;
    for (int y = 0; y < d.height; ++y) {
        for (int x = 0; x < d.width; ++x) {
            const Ray ray = pixel_ray(d, x, y);
            const double t_wall = (wall_x - ray.origin.x) / ray.direction.x;
            const glm::dvec3 at_wall = ray.origin + t_wall * ray.direction;
            const double t_ramp = (ramp_y0 + ramp_slope * ray.origin.x - ray.origin.y) /
                                  (ray.direction.y - ramp_slope * ray.direction.x);
            const glm::dvec2 ramp_uv = plane_uv(ray.origin + t_ramp * ray.direction);
            // Rays meeting the ramp strictly inside its texel, away from the plane's edge.
            if (std::fabs(ramp_uv.x * kSize - 32.0) > 0.45 || ramp_uv.y < 0.05 ||
                ramp_uv.y > 1.95) {
                continue;
            }
            const std::size_t i = std::size_t(y) * d.width + x;
            ASSERT_EQ(f.mask[i], 1.0f);
            // The wall: u within the ramp's half-width of 0.5, v where the ray crosses it.
            const double v_slack = std::fabs(ray.direction.z / ray.direction.x) / kSize;
            EXPECT_NEAR(f.u[i], 0.5, 0.5 / kSize) << "pixel " << x << "," << y;
            EXPECT_NEAR(f.v[i], plane_uv(at_wall).y, v_slack) << "pixel " << x << "," << y;
            worst_wall_u = std::max(worst_wall_u, std::fabs(f.u[i] - 0.5) * kSize);
            worst_ramp = std::max({worst_ramp, std::fabs(f.u[i] - ramp_uv.x) * kSize,
                                   std::fabs(f.v[i] - ramp_uv.y) * kSize});
            ++checked;
        }
    }
    EXPECT_GT(checked, 50);
    EXPECT_LE(worst_wall_u, 0.5);  // texels: the ramp's half-width
    // 2e-4 texel from the bilinear ramp: rounding, as on the flat plane.
    EXPECT_LT(worst_ramp, 2e-4);
}

}  // namespace
}  // namespace parallax
