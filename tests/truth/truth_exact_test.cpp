// Truth against the exact bilinear field on one- and two-texel features (issue 9): the surface
// truth traces must be the field the techniques sample, bilinear between texel centres, or a
// grazing ray passes over a one-texel wall that the techniques see. The oracle is
// BilinearPlaneCaster, which intersects that field exactly, written apart from src/truth/.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "truth/bilinear_caster.hpp"
#include "truth/truth_renderer.hpp"
#include "truth/truth_scenes.hpp"

namespace parallax {
namespace {

using testing::BilinearPlaneCaster;
using testing::height_field_scene;
using testing::pixel_ray;
using testing::wrapped_texels;

constexpr int kSize = 128;

// Walls one texel wide along v every 16 texels, two texels wide along u, and single-texel
// posts between them, at D = 1 over a floor at 0.15 (the thin-feature field).
float thin_features(glm::vec2 uv) {
    const int i = int(std::floor(uv.x * kSize)) % 16;
    const int j = int(std::floor(uv.y * kSize)) % 16;
    const bool wall = i == 3 || j == 8 || j == 9 || (i == 11 && j == 12);
    return wall ? 1.0f : 0.15f;
}

struct Agreement {
    double mean = 0.0;   // texels, over pixels both hit
    double p99 = 0.0;    // texels
    int compared = 0;    // pixels both hit
    int mismatched = 0;  // pixels exactly one of them hits
    int over = 0;        // pixels both hit more than 0.05 texel apart
};

Agreement against_exact(const Scene& scene, const Frame& f) {
    const BilinearPlaneCaster exact(scene);
    const SceneDescription& d = scene.description;
    std::vector<double> errors;
    Agreement a;
    for (int y = 0; y < d.height; ++y) {
        for (int x = 0; x < d.width; ++x) {
            const std::size_t i = std::size_t(y) * d.width + x;
            const auto hit = exact.cast(pixel_ray(d, x, y));
            if (hit && hit->through_side) {
                continue;  // the open border: not the field's property
            }
            if (!hit || f.mask[i] == 0.0f) {
                a.mismatched += (hit.has_value() != (f.mask[i] > 0.0f)) ? 1 : 0;
                continue;
            }
            errors.push_back(std::max(wrapped_texels(f.u[i], hit->uv.x, kSize),
                                      wrapped_texels(f.v[i], hit->uv.y, kSize)));
        }
    }
    a.compared = int(errors.size());
    for (const double e : errors) {
        a.mean += e / double(errors.size());
        a.over += e > 0.05 ? 1 : 0;
    }
    std::sort(errors.begin(), errors.end());
    a.p99 = errors.empty() ? 0.0 : errors[std::size_t(0.99 * double(errors.size() - 1))];
    return a;
}

SceneDescription grazing_view(float elevation) {
    SceneDescription d;
    d.mesh = "plane";
    d.width = 320;
    d.height = 240;
    d.depth_scale = 0.1f;
    d.camera.yaw_deg = 30.0f;
    d.camera.pitch_deg = elevation;
    d.camera.distance = 2.5f;
    return d;
}

// At 10° a one-texel wall is crossed by rays that descend a texel in about six texels of
// travel: a micro-mesh whose vertices miss the texel centres lowers the wall's top and lets
// them pass (measured at density 1: mean 1.6, p99 15 texels). At the default density the
// vertices lie on the centres and every hit is refined to the exact field (measured: mean
// 0.010, p99 6e-5 texel; the mean is a few pixels whose rays graze a wall's top within float
// rounding and meet the next wall instead).
TEST(TruthExact, OneTexelWallsAtTenDegrees) {
    const Scene scene = height_field_scene(grazing_view(10.0f), kSize, thin_features);
    const Agreement flattened =
        against_exact(scene, render_truth(scene, TruthScene(scene, {1.0f})));
    const Agreement exact = against_exact(scene, render_truth(scene, TruthScene(scene)));
    ASSERT_GT(exact.compared, 20000);
    EXPECT_GT(flattened.p99, 1.0) << "density 1 is expected to flatten the walls";
    EXPECT_LE(exact.p99, 0.05) << "mean " << exact.mean;  // the bound
    EXPECT_LT(exact.mean, 0.05);
    // Coverage agrees but for float rounding where a ray grazes a wall's top.
    EXPECT_LT(exact.mismatched, exact.compared / 2000) << exact.mismatched;
}

// The built-in grates (128², the sweep's view: bench/truth_accuracy_sweep.cpp) at 15° and 5°:
// its posts and wall ends are twisted cells, where a micro-triangle runs above the field and a
// grazing ray can pass between the two. Keeping that micro-hit (no surface is near it for
// Newton's method) made truth hit a wall the ray passes over: measured 118 and 49 pixels more
// than 0.05 texel off, p99 2.51 and 4.24 texels. Passing over such chords
// (truth_renderer.cpp, trace_primary): measured 1 and 0 pixels, p99 under 1e-4.
TEST(TruthExact, GrazingRaysPassOverChordsAboveTheField) {
    for (const float elevation : {15.0f, 5.0f}) {
        SceneDescription d;
        d.material.builtin = "grates";
        d.material.builtin_size = kSize;
        d.mesh = "plane";
        d.width = 320;
        d.height = 180;
        d.camera.pitch_deg = elevation;
        const Scene scene = build_scene(d);
        const Agreement a = against_exact(scene, render_truth(scene, TruthScene(scene)));
        std::printf("%g°: %d of %d pixels more than 0.05 texel off\n", double(elevation), a.over,
                    a.compared);
        ASSERT_GT(a.compared, 3000);  // measured 8155 and 3414
        // A few pixels for rays that graze a top within float rounding (measured 1 and 0);
        // keeping chord hits gave 118 and 49.
        EXPECT_LE(a.over, 5) << elevation << "°";
    }
}

}  // namespace
}  // namespace parallax
