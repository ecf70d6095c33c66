// Truth's antialiased colour (TruthRenderOptions::spp): one ray keeps today's frame exactly;
// more rays leave a smooth field's colour where it was and smooth a high-contrast field's edges;
// the AOVs always come from the pixel-centre ray.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "truth/truth_renderer.hpp"
#include "truth/truth_scenes.hpp"

namespace parallax {
namespace {

using testing::height_field_scene;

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

float luminance(const Frame& f, std::size_t i) {
    return 0.2126f * f.color.samples[i * 3] + 0.7152f * f.color.samples[i * 3 + 1] +
           0.0722f * f.color.samples[i * 3 + 2];
}

// Walls 4 texels wide and 4 apart along u on a 16-texel material (two walls across the plane,
// each over a dozen pixels wide on screen), D = 1 on the walls and 0 between, with a bright
// albedo on the walls and a dark one on the floor: hard edges where a wall's top meets the
// floor seen past it.
Scene walls_scene(const SceneDescription& d) {
    Scene scene = height_field_scene(
        d, 16, [](glm::vec2 uv) { return int(std::floor(uv.x * 16.0f)) % 8 < 4 ? 1.0f : 0.0f; });
    ImageF& rgba = scene.material.rgba;
    for (std::size_t i = 0; i < rgba.samples.size(); i += 4) {
        const float albedo = rgba.samples[i + 3] == 1.0f ? 0.9f : 0.02f;
        rgba.samples[i] = rgba.samples[i + 1] = rgba.samples[i + 2] = albedo;
    }
    scene.material.hash = material_hash(rgba);
    scene.texture = make_texture(rgba, Wrap::repeat);
    return scene;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](float x, float y) {
               return std::memcmp(&x, &y, sizeof x) == 0;
           });
}

// spp 1 is the default and the frame truth rendered before there was a choice: the centre ray,
// shaded at the coarse fragment's LOD. Every plane is the same to the bit, and the AOVs of an
// antialiased frame are the centre ray's, also to the bit (only the colour gets more rays).
TEST(TruthAntialias, OneRayIsTheDefaultFrameAndAovsComeFromTheCentreRay) {
    const Scene scene = walls_scene(plane_view(90.0f, 30.0f));
    const TruthScene truth(scene);
    const Frame plain = render_truth(scene, truth);
    const Frame one = render_truth(scene, truth, {1});
    const Frame three = render_truth(scene, truth, {3});
    EXPECT_TRUE(same_bits(plain.color.samples, one.color.samples));
    for (const auto plane :
         {&Frame::u, &Frame::v, &Frame::depth, &Frame::mask, &Frame::fetches, &Frame::shadow}) {
        EXPECT_TRUE(same_bits(plain.*plane, one.*plane));
        EXPECT_TRUE(same_bits(plain.*plane, three.*plane));
    }
    EXPECT_FALSE(same_bits(plain.color.samples, three.color.samples));
}

// D = 0.6 everywhere with a constant albedo: every mip level holds the same colour and the
// bump normal is flat, so the centre ray's footprint LOD and the sub-rays' level 0 shade alike;
// what differs is the view direction across the pixel, on which Blinn-Phong depends smoothly,
// so the 3 x 3 mean differs from the centre value only by the second-order term of a smooth
// function over a pixel, plus float rounding: measured 3.3e-7 (linear) on this view. The bound,
// 1e-5, is 30 times that and still 1/30 of the smallest 8-bit step (1/255/12.92 = 3e-4 linear).
// Pixels whose neighbourhood is only partly covered are left out: there the 9 rays see the
// background too, as they should.
TEST(TruthAntialias, ConstantHeightKeepsItsColour) {
    const SceneDescription d = plane_view(35.0f, 40.0f);
    const Scene scene = testing::constant_height_scene(d, 0.6f);
    const TruthScene truth(scene);
    const Frame one = render_truth(scene, truth, {1});
    const Frame three = render_truth(scene, truth, {3});
    double worst = 0.0;
    int compared = 0;
    for (int y = 1; y + 1 < d.height; ++y) {
        for (int x = 1; x + 1 < d.width; ++x) {
            bool interior = true;
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    interior = interior && one.mask[std::size_t(y + dy) * d.width + x + dx] > 0.5f;
                }
            }
            if (!interior) {
                continue;
            }
            ++compared;
            const std::size_t i = std::size_t(y) * d.width + x;
            for (int c = 0; c < 3; ++c) {
                worst = std::max(worst, double(std::fabs(three.color.samples[i * 3 + c] -
                                                         one.color.samples[i * 3 + c])));
            }
        }
    }
    std::printf("%d pixels, largest |3 x 3 - 1 ray| %.3g\n", compared, worst);
    EXPECT_GT(compared, 1000);
    EXPECT_LT(worst, 1e-5);
}

// Seen across the walls, the centre ray makes every wall edge a step between neighbouring
// pixels; 3 x 3 rays turn the pixel that straddles the edge into a mix of both sides, so across
// the hard edges of the 1-ray frame the antialiased frame's steps are smaller (measured: 0.75 of
// the 1-ray steps on this view; a step kept whole would be 1) and the straddling pixel's colour
// lies between its neighbours' (measured: 77 % of the edges; an edge within 1/6 pixel of a
// pixel border passes between two rows of rays and stays hard, up to a third of them). The
// yaw of 70 degrees slants the edges across the pixel grid, so their offsets vary.
TEST(TruthAntialias, HighContrastEdgesAreSmoothed) {
    const SceneDescription d = plane_view(70.0f, 30.0f);
    const Scene scene = walls_scene(d);
    const TruthScene truth(scene);
    const Frame one = render_truth(scene, truth, {1});
    const Frame three = render_truth(scene, truth, {3});
    float low = 1e9f, high = -1e9f;
    for (std::size_t i = 0; i < one.mask.size(); ++i) {
        if (one.mask[i] > 0.5f) {
            low = std::min(low, luminance(one, i));
            high = std::max(high, luminance(one, i));
        }
    }
    const float hard = 0.5f * (high - low);
    ASSERT_GT(hard, 0.2f) << "the scene must have contrast";
    // The camera looks along -x, across the walls (lines of constant u): their edges run
    // across the image, so the steps are between vertical neighbours, p and q = p + one row.
    const std::size_t row = std::size_t(d.width);
    double step_one = 0.0, step_three = 0.0;
    int edges = 0, smoothed = 0;
    for (int y = 1; y + 2 < d.height; ++y) {
        for (int x = 0; x < d.width; ++x) {
            const std::size_t p = std::size_t(y) * row + x, q = p + row;
            const bool covered = one.mask[p - row] > 0.5f && one.mask[p] > 0.5f &&
                                 one.mask[q] > 0.5f && one.mask[q + row] > 0.5f;
            if (!covered || std::fabs(luminance(one, q) - luminance(one, p)) < hard) {
                continue;
            }
            ++edges;
            step_one += std::fabs(luminance(one, q) - luminance(one, p));
            step_three += std::fabs(luminance(three, q) - luminance(three, p));
            // The edge lies in pixel p or q: the one whose colour the 3 x 3 rays moved more
            // straddles it. It is smoothed where its colour lies between its two neighbours'
            // along the column (1e-3 absorbs the shading's own variation) and moved by at least
            // a tenth of the step towards the other side.
            const float moved_p = std::fabs(luminance(three, p) - luminance(one, p));
            const float moved_q = std::fabs(luminance(three, q) - luminance(one, q));
            const std::size_t k = moved_p > moved_q ? p : q;
            const float a = luminance(three, k - row), b = luminance(three, k + row);
            const float c = luminance(three, k);
            smoothed += c >= std::min(a, b) - 1e-3f && c <= std::max(a, b) + 1e-3f &&
                        std::max(moved_p, moved_q) > 0.1f * hard;
        }
    }
    ASSERT_GE(edges, 40) << "the view must cross many wall edges";
    std::printf("%d edges: mean step %.4f at 1 ray, %.4f at 3 x 3; %d smoothed\n", edges,
                step_one / edges, step_three / edges, smoothed);
    EXPECT_LT(step_three, 0.85 * step_one) << edges << " edges";
    EXPECT_GE(smoothed, int(0.6 * edges)) << edges << " edges";
}

TEST(TruthAntialias, SppOutsideTheRangeIsAnError) {
    const Scene scene = testing::constant_height_scene(plane_view(0.0f, 60.0f), 1.0f);
    const TruthScene truth(scene);
    for (const int spp : {0, -1, kMaxTruthSpp + 1}) {
        try {
            render_truth(scene, truth, {spp});
            ADD_FAILURE() << "expected an Error for spp " << spp;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(std::to_string(spp)), std::string::npos)
                << e.what();
        }
    }
}

}  // namespace
}  // namespace parallax
