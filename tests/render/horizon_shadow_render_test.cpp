// The horizon map's shadows (--shadows horizon, common/horizon_shadow.glsl) in the renderer
// against truth's shadow rays: bricks, spikes and grates at 64², plane and sphere, a light 23°
// above the plane, the default 16 azimuths. bump, which has no shadow method of its own, gets
// shadows that match truth's far better than none on the sphere (the mismatch of no shadows is
// the share truth shadows); pom and maxmip with the map land near pom's own march at one or two
// fetches instead of tens. Under a 4° disk the map's soft shadows match the disk's truth better
// than its hard ones on every surface.
#include <cstdio>

#include <gtest/gtest.h>

#include "cpu/cpu_renderer.hpp"
#include "eval/metrics.hpp"
#include "support/shadow_view.hpp"
#include "support/small_horizon_map.hpp"
#include "support/small_max_pyramid.hpp"
#include "truth/truth_renderer.hpp"

namespace parallax {
namespace {

double mismatch(Scene& scene, Technique t, ShadowMethod method, bool shadows, const Frame& truth) {
    scene.description.technique = t;
    scene.description.shadow_method = method;
    scene.description.shadows = shadows;
    return compare_frames(render_cpu(scene), truth, {64, 64}).shadow_mismatch;
}

TEST(HorizonShadowRender, TheMapShadowsEveryTechniqueNearItsOwnMethod) {
    for (const std::string material : {"bricks", "spikes", "grates"}) {
        for (const std::string mesh : {"plane", "sphere"}) {
            Scene scene = build_scene(testing::shadow_view(material, mesh));
            testing::attach_max_pyramid(scene);
            testing::attach_horizon_map(scene);
            scene.description.technique = Technique::truth;
            const Frame truth = render_truth(scene, TruthScene(scene));
            const std::string where = material + " " + mesh;
            const double none = mismatch(scene, Technique::bump, ShadowMethod::own, false, truth);
            const double bump =
                mismatch(scene, Technique::bump, ShadowMethod::horizon, true, truth);
            const double pom_map =
                mismatch(scene, Technique::pom, ShadowMethod::horizon, true, truth);
            const double pom_own = mismatch(scene, Technique::pom, ShadowMethod::own, true, truth);
            const double maxmip_map =
                mismatch(scene, Technique::maxmip, ShadowMethod::horizon, true, truth);
            const double maxmip_own =
                mismatch(scene, Technique::maxmip, ShadowMethod::own, true, truth);
            std::printf(
                "%-14s shadow mismatch: bump none %.4f map %.4f; pom map %.4f own %.4f; "
                "maxmip map %.4f own %.4f\n",
                where.c_str(), none, bump, pom_map, pom_own, maxmip_map, maxmip_own);
            // bump shades the texel under the pixel, not the seen one: its shadows are the
            // right shape in the wrong place, which on the plane seen from 40° matches truth no
            // better than none (measured 0.13 against 0.09 on bricks); on the sphere the map
            // darkens its far side as truth does (0.07 to 0.22 against 0.53 to 0.76).
            if (mesh == "sphere") {
                EXPECT_LT(bump, 0.45 * none) << where;
            }
            // With a technique that finds the seen point, the map lands near pom's own march
            // (measured at most 1.6x on the spiked plane, better on the grated one) at one or two
            // fetches; maxmip's exact walk is 6x better than the map on the sharp planes.
            EXPECT_LT(pom_map, 1.7 * pom_own + 0.01) << where;
            EXPECT_LT(maxmip_map, 1.7 * pom_own + 0.01) << where;
        }
    }
}

TEST(HorizonShadowRender, SoftShadowsUnderADiskMatchItsTruthBetterThanHardOnes) {
    for (const std::string material : {"bricks", "spikes", "grates"}) {
        for (const std::string mesh : {"plane", "sphere"}) {
            SceneDescription d = testing::shadow_view(material, mesh);
            d.light.angular_radius_deg = 4.0f;
            Scene scene = build_scene(d);
            testing::attach_max_pyramid(scene);
            testing::attach_horizon_map(scene);
            scene.description.technique = Technique::truth;
            const Frame truth = render_truth(scene, TruthScene(scene));
            const double soft =
                mismatch(scene, Technique::maxmip, ShadowMethod::horizon, true, truth);
            scene.description.light.angular_radius_deg = 0.0f;
            const double hard =
                mismatch(scene, Technique::maxmip, ShadowMethod::horizon, true, truth);
            std::printf(
                "%-14s maxmip with the map against the 4° disk's truth: soft %.4f, hard "
                "%.4f\n",
                (material + " " + mesh).c_str(), soft, hard);
            EXPECT_LT(soft, hard) << material << " " << mesh;
        }
    }
}

}  // namespace
}  // namespace parallax
