// Truth on every built-in mesh with a built-in material: no NaN or Inf in any plane of the
// frame, and no coverage beyond the coarse mesh's but a thin outline.
#include <cmath>

#include <gtest/gtest.h>

#include "cpu/cpu_renderer.hpp"
#include "truth/truth_renderer.hpp"

namespace parallax {
namespace {

bool all_finite(const std::vector<float>& plane) {
    for (const float x : plane) {
        if (!std::isfinite(x)) {
            return false;
        }
    }
    return true;
}

// Whether the coarse frame covers pixel (x, y) or one of its 8 neighbours.
bool near_coverage(const Frame& coarse, int x, int y) {
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx;
            const int ny = y + dy;
            if (nx >= 0 && ny >= 0 && nx < coarse.width && ny < coarse.height &&
                coarse.mask[std::size_t(ny) * coarse.width + nx] > 0.0f) {
                return true;
            }
        }
    }
    return false;
}

TEST(TruthMeshes, EveryMeshIsFiniteAndInsideTheCoarseOutline) {
    for (const std::string& mesh : mesh_names()) {
        SceneDescription d;
        d.mesh = mesh;
        d.material.builtin_size = 64;
        d.width = 96;
        d.height = 64;
        d.shadows = true;
        const Scene scene = build_scene(d);
        const TruthScene truth(scene);
        const Frame f = render_truth(scene, truth);
        for (const std::vector<float>* plane :
             {&f.color.samples, &f.u, &f.v, &f.depth, &f.mask, &f.fetches, &f.shadow}) {
            EXPECT_TRUE(all_finite(*plane)) << mesh;
        }
        // The micro-mesh lies inside the coarse surface (displaced inwards along the normal by
        // at most the shell depth), so a ray that misses the coarse mesh can hit it only at the
        // mesh's open border (the plane's near edges: the shell's open side, seen from just
        // outside the polygon, at most the shell's projected depth deep, under a pixel here)
        // or where the two meshes' edges round differently: next to a coarse-covered pixel
        // (exact: 0 pixels further out).
        const Frame coarse = render_cpu(scene);
        int outside = 0;
        int truth_only = 0;
        for (int y = 0; y < d.height; ++y) {
            for (int x = 0; x < d.width; ++x) {
                const std::size_t i = std::size_t(y) * d.width + x;
                if (f.mask[i] > 0.0f && coarse.mask[i] == 0.0f) {
                    ++truth_only;
                    outside += near_coverage(coarse, x, y) ? 0 : 1;
                }
            }
        }
        EXPECT_EQ(outside, 0) << mesh << ": " << truth_only << " pixels only truth covers";
        // Truth covers the coarse mesh but where rays graze the shell's border (the displaced
        // surface lies deeper, and a grazing ray meets it beyond the coarse edge): at least
        // 95 % of the coarse coverage (measured at least 96.9 %, the cube, whose faces' shells
        // open at the creases).
        EXPECT_GT(f.stats.covered_pixels, coarse.stats.covered_pixels * 95 / 100) << mesh;
    }
}

}  // namespace
}  // namespace parallax
