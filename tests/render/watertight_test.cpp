// The CPU rasterizer is watertight (issue 15, item 6): triangles that share an edge cover every
// pixel centre along it exactly once, as GL requires, at any angle — no holes (which showed as
// uncovered pixels on the plane's diagonal) and no pixel drawn twice.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "cpu/cpu_renderer.hpp"
#include "cpu/rasterizer.hpp"

namespace parallax {
namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 48;

// The screen triangles of a fan of `spokes` triangles around `centre` (pixels), its rim a
// regular polygon of radius `radius` turned by `turn` radians: every inner edge is shared by
// two triangles, the rim polygon is convex.
std::vector<ScreenTriangle> fan(glm::dvec2 centre, double radius, int spokes, double turn) {
    const auto clip_at = [](glm::dvec2 p) {  // pixels -> clip space with w = 1
        return glm::vec4(float(p.x / kWidth * 2.0 - 1.0), float(1.0 - p.y / kHeight * 2.0), 0.0f,
                         1.0f);
    };
    std::vector<ScreenTriangle> out;
    const Varyings none[3] = {};
    for (int k = 0; k < spokes; ++k) {
        // Counter-clockwise in NDC (y up) is clockwise on the screen (y down).
        const double a0 = turn - 2.0 * M_PI * k / spokes;
        const double a1 = turn - 2.0 * M_PI * (k + 1) / spokes;
        const glm::dvec2 p0 = centre + radius * glm::dvec2(std::cos(a0), std::sin(a0));
        const glm::dvec2 p1 = centre + radius * glm::dvec2(std::cos(a1), std::sin(a1));
        const glm::vec4 clip[3] = {clip_at(centre), clip_at(p0), clip_at(p1)};
        setup_triangle(clip, none, kWidth, kHeight, k, out);
    }
    return out;
}

// Fans at many angles, sizes and centres, some centred on a pixel centre with spokes through
// other pixel centres (every tie of the top-left rule): each pixel centre well inside the rim
// is covered exactly once, none more than once anywhere.
TEST(Watertight, SharedEdgesCoverEveryPixelExactlyOnce) {
    std::mt19937 random(3);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int cases = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const bool on_centre = trial % 3 == 0;
        const glm::dvec2 centre =
            on_centre ? glm::dvec2(31.5, 23.5)
                      : glm::dvec2(20.0 + 24.0 * unit(random), 14.0 + 20.0 * unit(random));
        const int spokes = on_centre ? 8 : 3 + int(random() % 29);
        const double turn = on_centre ? M_PI / 4.0 * double(trial % 2) : 2.0 * M_PI * unit(random);
        const double radius = 6.0 + 10.0 * unit(random);
        const std::vector<ScreenTriangle> triangles = fan(centre, radius, spokes, turn);
        ASSERT_EQ(int(triangles.size()), spokes);
        // The rim polygon's inradius: centres closer than it (less a margin for the snapping to
        // 1/256 pixel) are inside every way one rounds.
        const double inside = radius * std::cos(M_PI / spokes) - 0.02;
        for (int y = 0; y < kHeight; ++y) {
            for (int x = 0; x < kWidth; ++x) {
                int count = 0;
                for (const ScreenTriangle& t : triangles) {
                    count += covers(t, x, y) ? 1 : 0;
                }
                ASSERT_LE(count, 1) << "pixel " << x << "," << y << " trial " << trial;
                if (glm::length(glm::dvec2(x + 0.5, y + 0.5) - centre) < inside) {
                    ASSERT_EQ(count, 1) << "pixel " << x << "," << y << " trial " << trial;
                }
            }
        }
        ++cases;
    }
    EXPECT_EQ(cases, 300);
}

// The views: the plane seen straight down, whose two triangles share the diagonal. Every
// pixel between two covered pixels of its row or column is covered (with the float edge test
// before: 8 such holes at distance 2.4, 17 at 3.2).
TEST(Watertight, ThePlaneSeenFromAboveHasNoHoles) {
    for (const float distance : {2.4f, 3.2f}) {
        SceneDescription d;
        d.technique = Technique::none;
        d.camera.yaw_deg = 0.0f;
        d.camera.pitch_deg = 90.0f;
        d.camera.distance = distance;
        d.width = 320;
        d.height = 240;
        d.material.builtin_size = 64;
        const Frame f = render_cpu(build_scene(d));
        const auto covered = [&](int x, int y) { return f.mask[std::size_t(y) * d.width + x] > 0; };
        int holes = 0;
        int covered_pixels = 0;
        for (int y = 1; y + 1 < d.height; ++y) {
            for (int x = 1; x + 1 < d.width; ++x) {
                covered_pixels += covered(x, y) ? 1 : 0;
                const bool between = (covered(x - 1, y) && covered(x + 1, y)) ||
                                     (covered(x, y - 1) && covered(x, y + 1));
                holes += !covered(x, y) && between ? 1 : 0;
            }
        }
        EXPECT_GT(covered_pixels, 10000) << distance;
        EXPECT_EQ(holes, 0) << "distance " << distance;
    }
}

}  // namespace
}  // namespace parallax
