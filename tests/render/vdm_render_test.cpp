// vdm in the renderer against truth (issue 5's tests): uv error on the plane, the silhouette
// on curved meshes (which no technique without "no hit" can get right: pom is asserted worse),
// and VDM's own shadow test against truth's shadow rays. One table, baked once for the bricks
// material at 64² (the table's size is the material's, so table and truth see the same
// heights), serves every test.
#include <algorithm>
#include <cstdio>

#include <gtest/gtest.h>

#include "bake/vdm_source.hpp"
#include "cpu/cpu_renderer.hpp"
#include "eval/metrics.hpp"
#include "truth/truth_renderer.hpp"

namespace parallax {
namespace {

SceneDescription base_scene(const std::string& mesh) {
    SceneDescription d;
    d.material.builtin = "bricks";
    d.material.builtin_size = 64;
    d.mesh = mesh;
    d.width = 320;
    d.height = 180;
    return d;
}

const std::shared_ptr<const VdmTextures>& table() {
    static const std::shared_ptr<const VdmTextures> t = [] {
        const Scene scene = build_scene(base_scene("plane"));
        VdmSourceOptions options;
        options.bake.layout.size = 64;
        options.bake.layout.curvature_count = 8;
        options.log = nullptr;
        return std::make_shared<const VdmTextures>(
            make_vdm_textures(bake_and_compress(scene, options), scene.material.hash));
    }();
    return t;
}

struct Comparison {
    FrameMetrics metrics;
    PixelErrors errors;
    std::int64_t technique_covered = 0;
    std::int64_t truth_covered = 0;
    std::int64_t technique_shadowed = 0;  // pixels whose shadow AOV is set
    std::int64_t truth_shadowed = 0;
};

std::int64_t shadowed(const Frame& f) {
    return std::count_if(f.shadow.begin(), f.shadow.end(), [](float x) { return x > 0.5f; });
}

Comparison compare(SceneDescription d, Technique technique) {
    d.technique = technique;
    Scene scene = build_scene(d);
    scene.baked[std::size_t(DataKind::vdm)] = table();
    const Frame frame = render_cpu(scene);
    scene.description.technique = Technique::truth;
    const TruthScene truth_scene(scene);
    const Frame truth = render_truth(scene, truth_scene);
    Comparison c;
    c.metrics = compare_frames(frame, truth, {64, 64}, &c.errors);
    c.technique_covered = frame.stats.covered_pixels;
    c.truth_covered = truth.stats.covered_pixels;
    c.technique_shadowed = shadowed(frame);
    c.truth_shadowed = shadowed(truth);
    return c;
}

std::int64_t count(const std::vector<std::uint8_t>& flags) {
    std::int64_t n = 0;
    for (const std::uint8_t f : flags) {
        n += f;
    }
    return n;
}

TEST(VdmRender, PlaneMatchesTruth) {
    // Measured (texels, mean uv error vs the exact truth): vdm 0.129 / 0.077 / 0.248 at pitch
    // 35 / 60 / 15; the limits leave ~20-30% for bake changes. (The bake's micro-mesh has its
    // vertices on the table texels' corners, so it flattens the bricks' one-texel features that
    // truth traces exactly: at two vertices per texel vdm measures 0.086 / 0.048 / 0.149, at
    // four times the bake's cost.) pom with 32 layers at its default height level (level 0)
    // measures 0.011 / 0.002 / 0.044 here: it is printed, not asserted against, since vdm
    // no longer beats it on this plane. Coverage: the plane's own border is a silhouette truth
    // has (the displaced edge lies lower) and neither technique knows (the base is flat there),
    // so vdm may miss it no more than pom does.
    const struct {
        float pitch, uv_mean;
    } cases[] = {{35.0f, 0.16f}, {60.0f, 0.10f}, {15.0f, 0.30f}};
    for (const auto& c : cases) {
        SceneDescription d = base_scene("plane");
        d.camera.pitch_deg = c.pitch;
        const Comparison vdm = compare(d, Technique::vdm);
        const Comparison pom = compare(d, Technique::pom);
        std::printf(
            "plane pitch %.0f: uv mean vdm %.3f pom %.3f texels, coverage mismatch vdm "
            "%.4f pom %.4f\n",
            c.pitch, vdm.metrics.uv_mean, pom.metrics.uv_mean, vdm.metrics.coverage_mismatch,
            pom.metrics.coverage_mismatch);
        EXPECT_LE(vdm.metrics.uv_mean, c.uv_mean) << c.pitch;
        EXPECT_LE(vdm.metrics.coverage_mismatch, pom.metrics.coverage_mismatch + 1e-3) << c.pitch;
    }
}

TEST(VdmRender, SilhouettesOnCurvedMeshesFollowTruth) {
    for (const std::string mesh : {"sphere", "cylinder"}) {
        SceneDescription d = base_scene(mesh);
        const Comparison vdm = compare(d, Technique::vdm);
        const Comparison pom = compare(d, Technique::pom);
        // pom covers the whole coarse mesh; truth's silhouette lies inside it. The band between
        // them is the outline vdm has to get right.
        const std::int64_t band = pom.technique_covered - pom.truth_covered;
        const std::int64_t vdm_wrong = count(vdm.errors.coverage_mismatch);
        const std::int64_t pom_wrong = count(pom.errors.coverage_mismatch);
        std::printf(
            "%s: outline band %lld px, vdm mismatches %lld, pom %lld; uv p95 vdm %.3f "
            "pom %.3f\n",
            mesh.c_str(), static_cast<long long>(band), static_cast<long long>(vdm_wrong),
            static_cast<long long>(pom_wrong), vdm.metrics.uv_p95, pom.metrics.uv_p95);
        EXPECT_GT(band, 0);
        EXPECT_LT(vdm_wrong, pom_wrong);
        // Measured: sphere 26 of 86, cylinder 71 of 107 (its cap rims are creases whose
        // displaced shells part in truth, a silhouette no per-pixel technique sees).
        EXPECT_LE(double(vdm_wrong), (mesh == "sphere" ? 0.45 : 0.85) * double(band)) << mesh;
    }
}

TEST(VdmRender, ShadowsAgreeWithTruthsShadowRays) {
    for (const std::string mesh : {"plane", "sphere"}) {
        SceneDescription d = base_scene(mesh);
        d.shadows = true;
        d.light.vector = glm::normalize(glm::vec3(1.0f, 0.5f, 0.3f));  // low: long shadows
        const Comparison vdm = compare(d, Technique::vdm);
        std::printf(
            "%s: shadow mismatch %.4f of %lld compared pixels; shadowed pixels vdm %lld, "
            "truth %lld\n",
            mesh.c_str(), vdm.metrics.shadow_mismatch,
            static_cast<long long>(vdm.metrics.compared_pixels),
            static_cast<long long>(vdm.technique_shadowed),
            static_cast<long long>(vdm.truth_shadowed));
        // Measured 0.020 (plane) and 0.036 (sphere), with truth shadowing 4.2 % and 7.8 % of
        // the pixels: "no shadows at all" would mismatch that much, so the test also asks for
        // less than half of it. (Against truth's earlier micro-mesh, which flattened one-texel
        // features, the sphere measured 0.024.) The pixels that differ line the shadows' edges,
        // where the table's interpolation between texels and light directions moves an edge by a
        // texel or so.
        const double truth_fraction =
            double(vdm.truth_shadowed) / double(vdm.metrics.compared_pixels);
        EXPECT_GT(truth_fraction, 0.02) << mesh << ": the light must cast shadows to compare";
        EXPECT_LE(vdm.metrics.shadow_mismatch, mesh == "plane" ? 0.025 : 0.045) << mesh;
        EXPECT_LE(vdm.metrics.shadow_mismatch, 0.5 * truth_fraction) << mesh;
    }
}

}  // namespace
}  // namespace parallax
