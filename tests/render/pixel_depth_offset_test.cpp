// Pixel depth offset (issue 13, item 4; docs/renderer.md, "Pixel depth offset"): a sphere of
// radius 0.5 sunk halfway into the plane, two displaced surfaces that meet. With visibility by the
// seen point's depth the line where they meet lies within a pixel of truth's (measured: mean
// 0.07-0.12 px, p95 0.71 px, the step between neighbouring midpoints); by the coarse surfaces'
// depth it lies where the coarse sphere crosses the coarse plane, 0.9-1.4 px off on average and
// 2-4.3 px at p95, since both displaced surfaces lie up to a shell's depth below their coarse
// ones. Bricks (sharp brick edges: the line jumps at every mortar groove) and cobbles (smooth), at
// 35° and a grazing 15°, with pom's linear search and relief's refined one.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "cpu/cpu_renderer.hpp"
#include "truth/truth_renderer.hpp"

namespace parallax {
namespace {

constexpr const char* kSunkSphere = "plane+sphere@0:0:0:0.5";

// The points of the line where two shapes meet: the midpoint of each pair of neighbouring pixels
// (right or below) that are both covered and see different shapes at nearly the same depth. Where
// surfaces meet, depth is continuous across the line; where one shape hides another (the sphere's
// outline over the plane behind it) it jumps by far more than 3 %.
std::vector<glm::vec2> meeting_line(const Frame& f) {
    std::vector<glm::vec2> points;
    const auto meet = [&](std::size_t a, std::size_t b) {
        return f.mask[a] > 0.5f && f.mask[b] > 0.5f && f.part[a] != f.part[b] &&
               std::fabs(f.depth[a] - f.depth[b]) < 0.03f * std::min(f.depth[a], f.depth[b]);
    };
    for (int y = 0; y + 1 < f.height; ++y) {
        for (int x = 0; x + 1 < f.width; ++x) {
            const std::size_t i = std::size_t(y) * f.width + x;
            if (meet(i, i + 1)) {
                points.emplace_back(float(x) + 1.0f, float(y) + 0.5f);
            }
            if (meet(i, i + f.width)) {
                points.emplace_back(float(x) + 0.5f, float(y) + 1.0f);
            }
        }
    }
    return points;
}

// How far apart two lines are, in pixels: over the points of each, the distance to the nearest
// point of the other (both ways, so that a line missing where the other has one counts).
struct LineDistance {
    double mean = 0.0;
    double p95 = 0.0;  // nearest rank
};

LineDistance line_distance(const std::vector<glm::vec2>& a, const std::vector<glm::vec2>& b) {
    std::vector<double> d;
    const auto nearest = [&](const std::vector<glm::vec2>& from, const std::vector<glm::vec2>& to) {
        for (const glm::vec2 p : from) {
            double closest = std::numeric_limits<double>::infinity();
            for (const glm::vec2 q : to) {
                closest = std::min(closest, double(glm::length(p - q)));
            }
            d.push_back(closest);
        }
    };
    nearest(a, b);
    nearest(b, a);
    LineDistance r;
    for (const double x : d) {
        r.mean += x / double(d.size());
    }
    std::sort(d.begin(), d.end());
    r.p95 = d[(d.size() * 95 + 99) / 100 - 1];
    return r;
}

TEST(PixelDepthOffset, WhereASunkSphereMeetsThePlaneIsWithinAPixelOfTruth) {
    for (const std::string material : {"bricks", "cobbles"}) {
        for (const float pitch : {35.0f, 15.0f}) {
            SceneDescription d;
            d.material.builtin = material;
            d.material.builtin_size = 64;
            d.mesh = kSunkSphere;
            d.width = 240;
            d.height = 160;
            d.camera.pitch_deg = pitch;
            d.camera.distance = 2.2f;
            d.depth_scale = 0.08f;  // a deep shell: the coarse line lies pixels off
            d.max_layers = 64;
            Scene scene = build_scene(d);
            scene.description.technique = Technique::truth;
            const Frame truth = render_truth(scene, TruthScene(scene));
            const std::vector<glm::vec2> truth_line = meeting_line(truth);
            const std::string view = material + " " + std::to_string(int(pitch)) + "°";
            // The line is long: the near half of the sphere's outline, over a hundred points.
            ASSERT_GT(truth_line.size(), 100u) << view;
            for (const Technique t : {Technique::pom, Technique::relief}) {
                scene.description.technique = t;
                scene.description.pixel_depth_offset = true;
                const LineDistance offset =
                    line_distance(meeting_line(render_cpu(scene)), truth_line);
                scene.description.pixel_depth_offset = false;
                const LineDistance coarse =
                    line_distance(meeting_line(render_cpu(scene)), truth_line);
                std::printf(
                    "%-12s %-6s line to truth's: depth offset mean %.2f px, p95 %.2f px; "
                    "coarse depth mean %.2f px, p95 %.2f px\n",
                    view.c_str(), technique_info(t).name, offset.mean, offset.p95, coarse.mean,
                    coarse.p95);
                EXPECT_LE(offset.mean, 0.5) << view << " " << technique_info(t).name;
                EXPECT_LE(offset.p95, 1.0) << view << " " << technique_info(t).name;
                // Without it the test fails: the coarse line is 2-4 px off at p95.
                EXPECT_GE(coarse.mean, 2.0 * offset.mean + 0.5)
                    << view << " " << technique_info(t).name;
                EXPECT_GT(coarse.p95, 1.5) << view << " " << technique_info(t).name;
            }
        }
    }
}

}  // namespace
}  // namespace parallax
