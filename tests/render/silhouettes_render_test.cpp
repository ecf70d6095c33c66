// The curved shell's silhouettes (docs/techniques/silhouettes.md) in the renderer against truth:
// on the curved meshes the flat shell covers the whole coarse mesh, truth's outline lies inside
// it, and the band between them is what --silhouettes 1 has to cut. pom, relief and maxmip (the
// exact walk along the curved ray), the bricks material at 64² (its mortar is a one-texel-deep
// groove net, its bricks flat tops), 320x180.
//
// Truth displaces the tessellated mesh, whose triangles are flat: near the outline its surface
// follows the facets, while the curved shell follows the smooth shape's curvature (the vertices'
// shape operators). Where facets are coarse against the shell's depth the two outlines differ by
// the facets' sagitta: the torus's tube (r = 0.3, 19 segments around at the default 64) measured
// 68 mismatches of a 79-pixel band, 9 of 88 at 256 segments. Its case runs at 256.
#include <cstdio>

#include <gtest/gtest.h>

#include "cpu/cpu_renderer.hpp"
#include "eval/metrics.hpp"
#include "support/small_max_pyramid.hpp"
#include "truth/truth_renderer.hpp"

namespace parallax {
namespace {

struct Coverage {
    std::int64_t flat_covered = 0;
    std::int64_t truth_covered = 0;
    std::int64_t flat_wrong = 0;    // pixels covered by exactly one of flat shell and truth
    std::int64_t curved_wrong = 0;  // the same for the curved shell
    std::int64_t curved_extra = 0;  // of those, covered by the curved shell and not by truth
    double flat_uv_mean = 0.0;      // texels, over pixels both cover
    double curved_uv_mean = 0.0;
};

std::int64_t count(const std::vector<std::uint8_t>& flags) {
    std::int64_t n = 0;
    for (const std::uint8_t f : flags) {
        n += f;
    }
    return n;
}

Coverage measure(const std::string& mesh, int segments, float pitch, Technique technique) {
    SceneDescription d;
    d.material.builtin = "bricks";
    d.material.builtin_size = 64;
    d.mesh = mesh;
    d.mesh_segments = segments;
    d.width = 320;
    d.height = 180;
    d.camera.pitch_deg = pitch;
    d.technique = technique;
    Scene scene = build_scene(d);
    testing::attach_max_pyramid(scene);  // maxmip's
    const Frame flat = render_cpu(scene);
    scene.description.silhouettes = 1;
    const Frame curved = render_cpu(scene);
    scene.description.technique = Technique::truth;
    const TruthScene truth_scene(scene);
    const Frame truth = render_truth(scene, truth_scene);
    Coverage c;
    PixelErrors flat_errors, curved_errors;
    c.flat_uv_mean = compare_frames(flat, truth, {64, 64}, &flat_errors).uv_mean;
    c.curved_uv_mean = compare_frames(curved, truth, {64, 64}, &curved_errors).uv_mean;
    c.flat_covered = flat.stats.covered_pixels;
    c.truth_covered = truth.stats.covered_pixels;
    c.flat_wrong = count(flat_errors.coverage_mismatch);
    c.curved_wrong = count(curved_errors.coverage_mismatch);
    for (std::size_t i = 0; i < truth.mask.size(); ++i) {
        c.curved_extra += curved.mask[i] > 0.5f && truth.mask[i] <= 0.5f;
    }
    return c;
}

TEST(SilhouettesRender, TheCurvedShellCutsTheBandTruthLeavesOut) {
    // most_wrong: the curved shell's mismatches as a fraction of the flat shell's. Measured (pom
    // and relief alike; maxmip one or two fewer on sphere and torus): sphere 28 of 82 and 47 of
    // 121 (0.34, 0.39), torus 9 of 88 (0.10), cylinder 82 of 128 (0.64: 70 of them are the caps'
    // rims, creases whose displaced shells part in truth, which no per-pixel shell sees); the
    // limits leave about a quarter for changes elsewhere.
    const struct {
        const char* mesh;
        int segments;
        float pitch;
        double most_wrong;
    } cases[] = {{"sphere", 64, 25.0f, 0.45},
                 {"sphere", 64, 8.0f, 0.5},
                 {"torus", 256, 25.0f, 0.15},
                 {"cylinder", 64, 25.0f, 0.8}};
    for (const auto& c : cases) {
        for (const Technique t : {Technique::pom, Technique::relief, Technique::maxmip}) {
            const Coverage m = measure(c.mesh, c.segments, c.pitch, t);
            const std::string where = std::string(c.mesh) + " pitch " +
                                      std::to_string(int(c.pitch)) + " " + technique_info(t).name;
            std::printf(
                "%-26s band %lld px; coverage mismatches flat %lld, curved %lld (%lld outside "
                "truth); uv mean flat %.3f curved %.3f texels\n",
                where.c_str(), static_cast<long long>(m.flat_covered - m.truth_covered),
                static_cast<long long>(m.flat_wrong), static_cast<long long>(m.curved_wrong),
                static_cast<long long>(m.curved_extra), m.flat_uv_mean, m.curved_uv_mean);
            EXPECT_GT(m.flat_covered - m.truth_covered, 20) << where << ": a band to cut";
            EXPECT_LE(double(m.curved_wrong), c.most_wrong * double(m.flat_wrong)) << where;
            // Inside, the curved shell moves the hits towards truth's, or leaves them be.
            EXPECT_LE(m.curved_uv_mean, m.flat_uv_mean * 1.05) << where;
        }
    }
}

}  // namespace
}  // namespace parallax
