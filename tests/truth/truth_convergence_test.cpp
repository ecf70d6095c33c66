// Truth converges with its density: on a smooth height field, doubling the micro-mesh's
// vertices per texel moves the hits by a small fraction of a texel, so truth at the default
// density is already as good as it gets for the techniques' errors (which are texels).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "truth/truth_renderer.hpp"
#include "truth/truth_scenes.hpp"

namespace parallax {
namespace {

constexpr int kSize = 64;

// How far (texels, the larger of u and v, wrap-aware) each pixel both frames hit moved.
std::vector<double> moved_texels(const Frame& coarse, const Frame& fine) {
    std::vector<double> moved;
    for (std::size_t i = 0; i < coarse.mask.size(); ++i) {
        if (coarse.mask[i] > 0.0f && fine.mask[i] > 0.0f) {
            moved.push_back(std::max(testing::wrapped_texels(coarse.u[i], fine.u[i], kSize),
                                     testing::wrapped_texels(coarse.v[i], fine.v[i], kSize)));
        }
    }
    return moved;
}

TEST(TruthConvergence, DoublingTheDensityMovesHitsByLittle) {
    SceneDescription d;
    d.mesh = "plane";
    d.width = 96;
    d.height = 64;
    d.depth_scale = 0.1f;
    // One period per uv unit in u and v: smooth at the texel scale (64 texels a period).
    const Scene scene = testing::height_field_scene(d, kSize, [](glm::vec2 uv) {
        return 0.5f + 0.25f * (std::sin(6.2831853f * uv.x) + std::sin(6.2831853f * uv.y));
    });
    std::vector<double> moved =
        moved_texels(render_truth(scene, TruthScene(scene, TruthOptions{1.0f})),
                     render_truth(scene, TruthScene(scene, TruthOptions{2.0f})));
    ASSERT_GT(moved.size(), 1500u);
    double mean = 0.0;
    for (const double m : moved) {
        mean += m / double(moved.size());
    }
    std::sort(moved.begin(), moved.end());
    const double p99 = moved[moved.size() * 99 / 100];
    // The grid's linear pieces miss the bilinear field by at most h / 4 of its slope change
    // across a texel centre (h = grid spacing in texels; the change is the field's second
    // difference, here at most 0.25 (2 pi / 64)^2 = 2.4e-3): 6e-4 of the shell depth at h = 1,
    // i.e. 6e-5 uv = 0.004 texel of height, which a ray 35 degrees above the plane turns into
    // 0.0055 texel along it. Tolerances: mean 0.005 (measured 0.002), p99 0.02 (measured
    // 0.0075), room for the far pixels, whose rays are lower and turn height error into more.
    EXPECT_LT(mean, 0.005);
    EXPECT_LT(p99, 0.02);
}

// One-texel walls on a curved mesh whose base quads do not span whole texels (the torus: 64 x 20
// quads, each 6 x 6.4 texels of the 64² material), at a grazing 15°. The micro-vertices must
// sit on the texel grid, the edges' points included (micro_mesh.cpp, edge_point), or the rows
// run between the texel centres, cut the walls' tops and let rays through that a finer mesh
// stops:
// with evenly spaced edge points 1.7 % of the pixels were more than a texel apart between
// densities 2 and 6 (77 of 4440; 64 before rays passed over chords), on the grid 0.09 %
// (4 of 4456).
TEST(TruthConvergence, OneTexelWallsOnTheTorusAgreeAcrossDensities) {
    SceneDescription d;
    d.material.builtin = "grates";
    d.material.builtin_size = kSize;
    d.mesh = "torus";
    d.width = 160;
    d.height = 120;
    d.camera.pitch_deg = 15.0f;
    const Scene scene = build_scene(d);
    const std::vector<double> moved =
        moved_texels(render_truth(scene, TruthScene(scene, TruthOptions{2.0f})),
                     render_truth(scene, TruthScene(scene, TruthOptions{6.0f})));
    const int compared = int(moved.size());
    const int over =
        int(std::count_if(moved.begin(), moved.end(), [](double m) { return m > 1.0; }));
    std::printf("%d of %d pixels more than a texel apart\n", over, compared);
    ASSERT_GT(compared, 3000);
    EXPECT_LT(double(over) / compared, 0.005);
}

}  // namespace
}  // namespace parallax
