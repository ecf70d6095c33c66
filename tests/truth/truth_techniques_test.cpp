// Truth against the shared techniques where a technique is exact: on a constant height every
// intersecting technique finds the displaced plane, and on a planar ramp one parallax-slope
// iteration finds the tilted plane. The two renderers share only the scene and the coarse
// fragment's inputs, so agreement checks truth's rays, micro-mesh and uv against the
// rasterizer's pixels, frames and techniques.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "cpu/cpu_renderer.hpp"
#include "eval/frame_renderer.hpp"
#include "truth/truth_renderer.hpp"
#include "truth/truth_scenes.hpp"

namespace parallax {
namespace {

using testing::height_field_scene;
using testing::wrapped_texels;

constexpr int kSize = 64;

struct Agreement {
    int compared = 0;
    double worst_texels = 0.0;
};

// Pixels covered by both frames (and, where `keep` says so, only those), wrap-aware.
template <typename Keep>
Agreement compare_uv(const Frame& technique, const Frame& truth, Keep keep) {
    Agreement a;
    for (std::size_t i = 0; i < truth.mask.size(); ++i) {
        if (technique.mask[i] == 0.0f || truth.mask[i] == 0.0f || !keep(i)) {
            continue;
        }
        a.worst_texels =
            std::max({a.worst_texels, wrapped_texels(technique.u[i], truth.u[i], kSize),
                      wrapped_texels(technique.v[i], truth.v[i], kSize)});
        ++a.compared;
    }
    return a;
}

SceneDescription plane_view(float yaw, float pitch) {
    SceneDescription d;
    d.mesh = "plane";
    d.width = 96;
    d.height = 64;
    d.camera.yaw_deg = yaw;
    d.camera.pitch_deg = pitch;
    d.depth_scale = 0.1f;
    return d;
}

// D = 0.5 with 8 layers: the height lies exactly on a layer (1 - 4 / 8), so steep's answer is
// exact too, and pom's last segment ends on the surface. `scene` is that height field.
void expect_every_intersecting_technique_exact(Scene scene, const std::string& where) {
    const Frame truth_frame = render_truth(scene, TruthScene(scene));
    for (const Technique t :
         {Technique::parallax, Technique::parallax_slope, Technique::steep, Technique::pom}) {
        scene.description.technique = t;
        const Agreement a =
            compare_uv(render_cpu(scene), truth_frame, [](std::size_t) { return true; });
        EXPECT_GT(a.compared, 1500) << technique_info(t).name;
        // 0.05 texel (the bound; measured 5e-5): both are exact here, so
        // only float rounding of two different computations of one point separates them.
        EXPECT_LT(a.worst_texels, 0.05) << technique_info(t).name << " " << where;
    }
}

Scene constant_half_height(float yaw) {
    SceneDescription d = plane_view(yaw, 35.0f);
    d.min_layers = d.max_layers = 8;
    return height_field_scene(d, kSize, [](glm::vec2) { return 0.5f; });
}

TEST(TruthTechniques, ConstantHeightAgreesWithEveryIntersectingTechnique) {
    for (const float yaw : {30.0f, 200.0f}) {
        expect_every_intersecting_technique_exact(constant_half_height(yaw),
                                                  "yaw " + std::to_string(yaw));
    }
}

// D(u) = u (clamp wrap): linear between the first and last texel centres, at every mip level
// (a box average of a linear ramp is the same ramp), so parallax-slope's tangent plane is the
// surface itself and one iteration lands on it. Pixels whose coarse uv or hit lies within 10
// texels of the clamped border are left out: there the fragment's mip level (up to 2.5 in the
// far part of this view) has its last texel centres, and the central differences (one texel of
// that level either side, up to 5.7 level-0 texels) reach the flat clamp region.
TEST(TruthTechniques, PlanarRampAgreesWithOneParallaxSlopeIteration) {
    SceneDescription d = plane_view(30.0f, 35.0f);
    d.technique = Technique::parallax_slope;
    d.iterations = 1;
    const Scene scene = height_field_scene(
        d, kSize, [](glm::vec2 uv) { return uv.x; }, Wrap::clamp_to_edge);
    const Frame truth_frame = render_truth(scene, TruthScene(scene));
    d.technique = Technique::none;  // the coarse uv under each pixel
    Scene coarse_scene = scene;
    coarse_scene.description = d;
    const Frame coarse = render_cpu(coarse_scene);
    const auto inside = [](float u) { return u > 10.0f / kSize && u < 1.0f - 10.0f / kSize; };
    const Agreement a = compare_uv(render_cpu(scene), truth_frame, [&](std::size_t i) {
        return inside(coarse.u[i]) && inside(truth_frame.u[i]);
    });
    EXPECT_GT(a.compared, 300);
    // 0.05 texel (the bound; measured 5e-5): one exact plane intersection each.
    EXPECT_LT(a.worst_texels, 0.05);
}

// A tiling that differs per axis (core/uv_tiling.hpp) stretches the texels: a u unit spans
// another world length than a v unit, so the techniques must trace in uv space. Without that the
// constant height's hit would be off by the view's offset times sqrt(2) - 1 along each axis
// (many texels at 35 degrees). The same bound as above: both are exact.
Scene tiled(Scene scene, glm::vec2 tiling) {
    scene.description.uv_tiling = tiling;
    scene.uv_transform = glm::mat3(1.0f);
    scene.uv_transform[0][0] = tiling.x;
    scene.uv_transform[1][1] = tiling.y;
    return scene;
}

TEST(TruthTechniques, TilingThatDiffersPerAxisKeepsTheExactHits) {
    for (const glm::vec2& tiling : {glm::vec2(1.0f, 2.0f), glm::vec2(2.0f, 1.0f)}) {
        expect_every_intersecting_technique_exact(
            tiled(constant_half_height(30.0f), tiling),
            "tiling " + std::to_string(tiling.x) + "," + std::to_string(tiling.y));
    }
    // The ramp D = u along the stretched axes: one parallax-slope iteration still lands on it.
    for (const glm::vec2& tiling : {glm::vec2(1.0f, 2.0f), glm::vec2(1.0f, 0.5f)}) {
        SceneDescription d = plane_view(30.0f, 35.0f);
        d.technique = Technique::parallax_slope;
        d.iterations = 1;
        const Scene scene =
            tiled(height_field_scene(
                      d, kSize, [](glm::vec2 uv) { return uv.x; }, Wrap::clamp_to_edge),
                  tiling);
        const Frame truth_frame = render_truth(scene, TruthScene(scene));
        Scene coarse_scene = scene;
        coarse_scene.description.technique = Technique::none;
        const Frame coarse = render_cpu(coarse_scene);
        const auto inside = [](float u) { return u > 10.0f / kSize && u < 1.0f - 10.0f / kSize; };
        const Agreement a = compare_uv(render_cpu(scene), truth_frame, [&](std::size_t i) {
            return inside(coarse.u[i]) && inside(truth_frame.u[i]);
        });
        EXPECT_GT(a.compared, 300) << tiling.y;
        EXPECT_LT(a.worst_texels, 0.05) << tiling.y;
    }
}

// One-texel walls under a tiling that differs per axis: the plane's base edges then need
// different segment counts, and truth's rows once spaced their points evenly between ends that
// drifted off the texel grid, so the micro-mesh cut the walls' tops and truth saw through them
// where maxmip, exact on the bilinear field, hit them. The rows' points now sit on the texel
// grid there (truth/micro_mesh.cpp), and a tiling that differs per axis is measured as well as
// a uniform one. The share of pixels more than a texel apart (64² grates, 15°, 320×180) under
// 1,4 and 4,1 against 2,2's: before 2.05 % and 2.19 % against 1.05 %; with the rows on the
// grid 0.01 % and 0.76 %; since truth also passes over the chords that grazing rays skim
// (docs/truth.md, "Passing over chords": 2,2's 1.05 % were those) 0.01 % and 0.01 % against
// 0.00 %.
double share_over_a_texel(glm::vec2 tiling) {
    SceneDescription d = plane_view(30.0f, 15.0f);
    d.width = 320;
    d.height = 180;
    d.depth_scale = 0.05f;
    d.material.builtin = "grates";
    d.material.builtin_size = 64;
    d.uv_tiling = tiling;
    d.technique = Technique::maxmip;
    FrameRenderer renderer(Backend::cpu, {}, BakeSettings{.log = nullptr});
    Scene scene = build_scene(d);
    renderer.attach_baked_data(scene);
    const Frame maxmip = renderer.render(scene);
    Scene truth_scene = scene;
    truth_scene.description.technique = Technique::truth;
    const Frame truth = renderer.render(truth_scene);
    int compared = 0;
    int over = 0;
    for (std::size_t i = 0; i < truth.mask.size(); ++i) {
        if (truth.mask[i] == 0.0f || maxmip.mask[i] == 0.0f) {
            continue;
        }
        const double du = wrapped_texels(maxmip.u[i], truth.u[i], 64);
        const double dv = wrapped_texels(maxmip.v[i], truth.v[i], 64);
        over += std::sqrt(du * du + dv * dv) > 1.0 ? 1 : 0;
        ++compared;
    }
    EXPECT_GT(compared, 5000) << tiling.x << "," << tiling.y;  // measured 7300
    return double(over) / compared;
}

TEST(TruthTechniques, OneTexelWallsUnderATilingThatDiffersPerAxis) {
    const double uniform = share_over_a_texel({2.0f, 2.0f});
    for (const glm::vec2 tiling : {glm::vec2(1.0f, 4.0f), glm::vec2(4.0f, 1.0f)}) {
        const double share = share_over_a_texel(tiling);
        std::printf("%g,%g: %.2f %% over a texel (2,2: %.2f %%)\n", tiling.x, tiling.y,
                    100.0 * share, 100.0 * uniform);
        // Half a percentage point over the uniform tiling's: the drifting rows added 1.0-1.1.
        EXPECT_LT(share, uniform + 0.005) << tiling.x << "," << tiling.y;
    }
}

}  // namespace
}  // namespace parallax
