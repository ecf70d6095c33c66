// A disk light's soft shadows (shaders/common/soft_shadow.glsl) in the renderer against truth's
// (64 shadow rays over the disk, docs/truth.md): bricks and spikes at 64², plane and sphere, a
// light 23° above the plane of radius 4°. pom and relief, whose own method is the light march,
// run the soft method under the disk: their shadow mismatch (the mean |difference| of the shares)
// falls below that of their hard shadows of the disk's centre, but on the spiked sphere, where
// the horizon model takes each spike for a wall across the disk (measured soft 0.158 against hard
// 0.146: 8 % worse; the bound allows 12 %). maxmip keeps its exact hard walk under a disk light,
// which beats the soft march here (0.0032 against 0.0074 on the bricked plane): its frame is
// the same with or without the disk.
#include <cstdio>

#include <gtest/gtest.h>

#include "cpu/cpu_renderer.hpp"
#include "eval/metrics.hpp"
#include "support/shadow_view.hpp"
#include "support/small_max_pyramid.hpp"
#include "truth/truth_renderer.hpp"

namespace parallax {
namespace {

TEST(SoftShadowRender, SoftShadowsMatchTheAreaLightTruthBetterThanHardOnes) {
    double soft_sum = 0.0, hard_sum = 0.0;
    for (const std::string material : {"bricks", "spikes"}) {
        for (const std::string mesh : {"plane", "sphere"}) {
            SceneDescription d = testing::shadow_view(material, mesh);
            d.light.angular_radius_deg = 4.0f;
            Scene scene = build_scene(d);
            testing::attach_max_pyramid(scene);
            scene.description.technique = Technique::truth;
            const Frame truth = render_truth(scene, TruthScene(scene));
            for (const Technique t : {Technique::pom, Technique::relief, Technique::maxmip}) {
                scene.description.technique = t;
                scene.description.light.angular_radius_deg = 4.0f;
                const double soft =
                    compare_frames(render_cpu(scene), truth, {64, 64}).shadow_mismatch;
                scene.description.light.angular_radius_deg = 0.0f;
                const double hard =
                    compare_frames(render_cpu(scene), truth, {64, 64}).shadow_mismatch;
                const std::string where = material + " " + mesh + " " + technique_info(t).name;
                std::printf(
                    "%-20s shadow mismatch against the 4° disk's truth: under the disk "
                    "%.4f, the centre's hard shadows %.4f\n",
                    where.c_str(), soft, hard);
                if (t == Technique::maxmip) {
                    EXPECT_EQ(soft, hard) << where << ": the exact walk under any light";
                    continue;
                }
                if (material == "spikes" && mesh == "sphere") {
                    EXPECT_LT(soft, 1.12 * hard) << where;
                } else {
                    EXPECT_LT(soft, hard) << where;
                }
                soft_sum += soft;
                hard_sum += hard;
            }
        }
    }
    std::printf("pom and relief, summed: soft %.4f, hard %.4f\n", soft_sum, hard_sum);
    EXPECT_LT(soft_sum, hard_sum);
}

}  // namespace
}  // namespace parallax
