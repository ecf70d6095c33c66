// The height level of detail against the truth (issue 9, item 6): on a grazing view of the
// built-in `spikes` (cones a few texels wide on a 128² map), POM-128 fetching its heights at
// level 0 finds the surface the truth traces (the level-0 bilinear field), while fetching at
// the footprint's longer axis (`major`, the level before the policies existed) intersects a
// field blurred over several texels and lands texels away.
#include <cstdio>

#include <gtest/gtest.h>

#include "core/scene.hpp"
#include "cpu/cpu_renderer.hpp"
#include "eval/metrics.hpp"
#include "truth/truth_renderer.hpp"

namespace parallax {
namespace {

// Measured at 320x180: level0 0.44 against major 3.15 texels at 15 degrees (7.2x), 0.51
// against 4.71 at 12 degrees (9.3x). Required: 3x, the bar. The margin is for the
// truth: at its density 1 it flattens one-texel features (being made exact separately), which
// adds error to level0's frames that the exact truth removes, while major's blur stays.
constexpr double kFactor = 3.0;

SceneDescription spikes_view(float pitch) {
    SceneDescription d;
    d.material.builtin = "spikes";
    d.material.builtin_size = 128;
    d.mesh = "plane";
    d.technique = Technique::pom;
    d.min_layers = d.max_layers = 128;
    d.width = 320;
    d.height = 180;
    d.camera.yaw_deg = 30.0f;
    d.camera.pitch_deg = pitch;
    d.camera.distance = 3.2f;
    return d;
}

TEST(HeightLodRender, LevelZeroBeatsTheFootprintLevelAtGrazingViews) {
    Scene scene = build_scene(spikes_view(15.0f));
    const TruthScene truth(scene);
    const glm::ivec2 texels(scene.material.rgba.width, scene.material.rgba.height);
    for (const float pitch : {15.0f, 12.0f}) {
        scene.description = spikes_view(pitch);
        const Frame reference = render_truth(scene, truth);
        double error[2] = {};
        double fetches[2] = {};
        int i = 0;
        for (const HeightLod policy : {HeightLod::level0, HeightLod::major}) {
            scene.description.height_lod = policy;
            const FrameMetrics m = compare_frames(render_cpu(scene), reference, texels);
            ASSERT_GT(m.compared_pixels, 1000) << pitch;
            error[i] = m.uv_mean;
            fetches[i++] = m.mean_fetches;
        }
        std::printf(
            "spikes/plane %g deg, pom 128 layers: mean uv error level0 %.3f, major %.3f "
            "texels; fetches %.1f, %.1f\n",
            double(pitch), error[0], error[1], fetches[0], fetches[1]);
        EXPECT_LT(error[0] * kFactor, error[1]) << pitch << " degrees";
    }
}

}  // namespace
}  // namespace parallax
