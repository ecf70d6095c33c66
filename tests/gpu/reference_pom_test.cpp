// The reference POM shader (shaders/glsl/reference_pom.glsl), the yardstick of issue 4's
// performance goal, must be pom written another way, or the timing comparison in
// docs/performance.md means nothing; and GpuRenderer's hook that swaps it in must really swap.
// It follows pom's rules exactly but fetches with texture(), whose level of detail comes from
// the implicit derivatives of the marched uv rather than the one footprint level pom is given.
// Tolerances and why are at each check.
#include <algorithm>
#include <cstdio>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/scene.hpp"
#include "eval/metrics.hpp"
#include "gpu/gpu_renderer.hpp"

namespace parallax {
namespace {

const GpuRenderer::TechniqueSource kReference = {"glsl/reference_pom.glsl", "trace_reference_pom"};

GpuRenderer& gpu() {
    static GpuRenderer renderer;
    return renderer;
}

SceneDescription pom_scene(const std::string& mesh, float pitch) {
    SceneDescription d;
    d.technique = Technique::pom;
    d.mesh = mesh;
    d.material.builtin_size = 256;
    d.width = 320;
    d.height = 180;
    d.camera.pitch_deg = pitch;
    d.min_layers = d.max_layers = 32;  // the performance goal's setting
    // The reference's texture() takes its level from the footprint, as `major` does; at our
    // default (level 0) the two fetch from different levels everywhere, by design.
    d.height_lod = HeightLod::major;
    return d;
}

Frame render_with(const GpuRenderer::TechniqueSource& source, const Scene& scene) {
    gpu().set_technique_source(source);
    Frame frame = gpu().render(scene);
    gpu().set_technique_source({});
    return frame;
}

glm::ivec2 texels(const Scene& scene) {
    return {scene.texture.levels[0].width, scene.texture.levels[0].height};
}

// Pixel by pixel the two differ more than CPU and GPU pom do (tests/gpu/parity_test.cpp): in a
// 2x2 quad whose pixels leave the loop after different numbers of steps, the implicit
// derivatives of the marched uv are those of unrelated rays (this is why our techniques take
// their level of detail from outside the loop), so the reference fetches from another (mostly
// coarser) level there and may stop a layer earlier or later. On these views 7-18 % of pixels move
// by more than a texel. Against the ray-traced truth neither is consistently the more accurate
// (`parallax bench --reference-pom` prints both errors; docs/performance.md records them). What
// must agree exactly or closely is checked here.
TEST(ReferencePom, SameCoverageAndCostAsPom) {
    struct View {
        const char* mesh;
        float pitch;
    };
    for (const View view : {View{"plane", 35.0f}, View{"plane", 12.0f}, View{"sphere", 25.0f}}) {
        const Scene scene = build_scene(pom_scene(view.mesh, view.pitch));
        const Frame ours = render_with({}, scene);
        const Frame reference = render_with(kReference, scene);
        PixelErrors errors;
        const FrameMetrics m = compare_frames(reference, ours, texels(scene), &errors);
        const auto close =
            std::count_if(errors.uv_error_texels.begin(), errors.uv_error_texels.end(),
                          [](float e) { return e >= 0.0f && e <= 0.05f; });
        const std::string where = fmt::format("{} at {:g} degrees", view.mesh, view.pitch);
        std::printf(
            "%-22s reference vs pom: uv within 0.05 texel %.4f, > 1 texel %.4f, PSNR "
            "%.1f dB, fetches %.3f vs %.3f\n",
            where.c_str(), double(close) / double(m.compared_pixels), m.uv_over_1_texel,
            m.color_psnr, reference.stats.mean_fetches, ours.stats.mean_fetches);
        // Same triangles, same glue, and neither discards: exactly the same pixels.
        EXPECT_EQ(m.coverage_mismatch, 0.0) << where;
        // The same layer count and stopping rule: only pixels where the other level of detail
        // flips the stopping layer differ, by about one fetch (measured: 0.8-2.1 % fewer).
        EXPECT_NEAR(reference.stats.mean_fetches, ours.stats.mean_fetches,
                    0.05 * ours.stats.mean_fetches)
            << where;
        // The two differ from each other less than either differs from the truth (26-35 dB on
        // these views); measured 37.6-49.7 dB.
        EXPECT_GE(m.color_psnr, 35.0) << where;
    }
}

// The same rules as pom, exactly: with its one difference undone, every texture() call made a
// textureLod() at pom's footprint level (a macro; no other code in the program calls texture()),
// the reference must draw pom's frame bit for bit: the same layer count, steps, stopping test,
// final segment and fetch count. So the timing compares two ways of writing one algorithm.
TEST(ReferencePom, IsPomWhenItsFetchesUsePomsLevel) {
    GpuRenderer::TechniqueSource probe = kReference;
    probe.defines = "#define texture(sampler, uv) textureLod(sampler, uv, p.height_lod)\n";
    for (const float pitch : {35.0f, 12.0f}) {
        const Scene scene = build_scene(pom_scene("sphere", pitch));
        const Frame ours = render_with({}, scene);
        const Frame reference = render_with(probe, scene);
        EXPECT_EQ(reference.mask, ours.mask) << pitch;
        EXPECT_EQ(reference.u, ours.u) << pitch;
        EXPECT_EQ(reference.v, ours.v) << pitch;
        EXPECT_EQ(reference.depth, ours.depth) << pitch;
        EXPECT_EQ(reference.fetches, ours.fetches) << pitch;
        EXPECT_EQ(reference.color.samples, ours.color.samples) << pitch;
    }
}

TEST(ReferencePom, TechniqueSourceReallyReplacesTheFunction) {
    const Scene scene = build_scene(pom_scene("plane", 35.0f));
    // A function the file does not define: the fragment pipeline's call of it fails to link,
    // so the replacement is what the pipeline calls.
    gpu().set_technique_source({kReference.file, "trace_not_in_that_file"});
    try {
        gpu().render(scene);
        ADD_FAILURE() << "an undefined replacement function compiled";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("trace_not_in_that_file"), std::string::npos)
            << e.what();
    }
    gpu().set_technique_source({"glsl/no_such_file.glsl", kReference.function});
    try {
        gpu().render(scene);
        ADD_FAILURE() << "a missing file was not reported";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("glsl/no_such_file.glsl"), std::string::npos)
            << e.what();
    }
    // Back to the shared technique, with a reference draw in between: the very same frame, so
    // alternating (as parallax bench does) leaves nothing behind.
    gpu().set_technique_source({});
    const Frame before = gpu().render(scene);
    render_with(kReference, scene);
    const Frame after = gpu().render(scene);
    EXPECT_EQ(before.u, after.u);
    EXPECT_EQ(before.v, after.v);
    EXPECT_EQ(before.color.samples, after.color.samples);
}

}  // namespace
}  // namespace parallax
