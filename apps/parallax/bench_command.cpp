// `parallax bench`: milliseconds per frame per technique and resolution, the median of N
// frames. CPU: the frame's wall time. GPU: the draw alone (uploads are cached and nothing is
// read back), as the GL_TIME_ELAPSED query reports it and as wall time until the query's
// result is available; the two agree on real GPUs, while llvmpipe's timer query is not
// meaningful (it renders at the flush), so there the wall time is the number to read.
// With --reference-pom it also times pom against a textbook POM shader (issue 4's performance
// goal) and compares their images. docs/performance.md records the output with the renderer
// string.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/parse.hpp"
#include "core/scene_validation.hpp"
#include "eval/metrics.hpp"
#include "gpu/gl_context.hpp"
#include "render_flags.hpp"
#include "truth/truth_renderer.hpp"

namespace parallax::cli {
namespace {

struct BenchFlags {
    SceneFlags scene;
    std::string backend = "cpu";  // as in every other command
    std::vector<std::string> techniques;
    std::vector<std::string> sizes = {"1280x720", "3840x2160"};
    int frames = 10;
    bool reference_pom = false;
};

// The yardstick of issue 4's performance goal: POM written the textbook way (a loop with
// texture() in it), GLSL only, not a technique (shaders/glsl/reference_pom.glsl).
const GpuRenderer::TechniqueSource kReferencePom = {"glsl/reference_pom.glsl",
                                                    "trace_reference_pom"};

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double wall_ms_of_draw(GpuRenderer& gpu, const Scene& scene) {
    const auto start = std::chrono::steady_clock::now();
    gpu.draw(scene);
    return 1000.0 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The fraction of the pixels both frames cover where uv differs by more than `texels`.
double uv_differs(const PixelErrors& errors, const FrameMetrics& m, float texels) {
    const auto n = std::count_if(errors.uv_error_texels.begin(), errors.uv_error_texels.end(),
                                 [&](float e) { return e > texels; });
    return m.compared_pixels > 0 ? double(n) / double(m.compared_pixels) : 0.0;
}

// pom against the reference shader with the same parameters, per size. Their frames alternate,
// so both see the same load on a shared machine (llvmpipe's timer query reads ~0, so this is
// wall time until the draw's query result is available). Then one frame of each is read back
// and compared with the other and with the ray-traced truth: "the same quality" is the same
// error against the truth.
void bench_reference_pom(GpuRenderer& gpu, SceneDescription description,
                         const std::vector<std::pair<int, int>>& sizes, int frames) {
    description = with_technique(description, Technique::pom);
    std::printf(
        "# pom vs the reference POM shader (%s, not a technique), layers %d-%d, frames "
        "alternating, median wall ms of %d each\n",
        kReferencePom.file.c_str(), description.min_layers, description.max_layers, frames);
    std::unique_ptr<TruthScene> truth;  // one micro-mesh for every size: the surface is the same
    for (const auto& [w, h] : sizes) {
        description.width = w;
        description.height = h;
        const Scene scene = build_scene(description);
        std::vector<double> ours, reference, ratios;
        for (int i = -1; i < frames; ++i) {  // i = -1: warm-up (compile, first upload)
            gpu.set_technique_source({});
            const double a = wall_ms_of_draw(gpu, scene);
            gpu.set_technique_source(kReferencePom);
            const double b = wall_ms_of_draw(gpu, scene);
            if (i >= 0) {
                ours.push_back(a);
                reference.push_back(b);
                ratios.push_back(a / b);
            }
        }
        // The median of the per-pair ratios too: a pair's two frames ran back to back, so a
        // change of load between pairs cancels out of it.
        std::printf(
            "%dx%d: pom %.3f ms, reference %.3f ms, pom/reference %.3f (median of the "
            "frame pairs' ratios %.3f)\n",
            w, h, median(ours), median(reference), median(ours) / median(reference),
            median(ratios));
        std::fflush(stdout);

        const Frame reference_frame = gpu.render(scene);
        gpu.set_technique_source({});
        const Frame pom_frame = gpu.render(scene);
        if (!truth) {
            truth = std::make_unique<TruthScene>(scene);
        }
        const Frame truth_frame = render_truth(scene, *truth);
        const glm::ivec2 texels(scene.texture.levels[0].width, scene.texture.levels[0].height);
        PixelErrors errors;
        const FrameMetrics m = compare_frames(reference_frame, pom_frame, texels, &errors);
        const FrameMetrics pom_truth = compare_frames(pom_frame, truth_frame, texels);
        const FrameMetrics reference_truth = compare_frames(reference_frame, truth_frame, texels);
        std::printf(
            "  reference against pom: uv differs by > 0.05 texel on %.2f %% and > 1 texel "
            "on %.2f %% of pixels, coverage mismatch %.3f %%, PSNR %.1f dB, fetches per "
            "pixel %.2f vs %.2f\n",
            100.0 * uv_differs(errors, m, 0.05f), 100.0 * m.uv_over_1_texel,
            100.0 * m.coverage_mismatch, m.color_psnr, reference_truth.mean_fetches,
            pom_truth.mean_fetches);
        std::printf(
            "  against the truth: mean uv error pom %.3f, reference %.3f texels; PSNR pom "
            "%.2f, reference %.2f dB\n",
            pom_truth.uv_mean, reference_truth.uv_mean, pom_truth.color_psnr,
            reference_truth.color_psnr);
        std::fflush(stdout);
    }
}

}  // namespace

Action add_bench_command(CLI::App& app) {
    auto flags = std::make_shared<BenchFlags>();
    CLI::App* bench = app.add_subcommand(
        "bench", "Time techniques: median milliseconds per frame over --frames, per resolution");
    flags->scene.add_to(*bench, false);
    flags->scene.remove_from(*bench, "--size");  // it times every size of --sizes
    add_backend_flag(*bench, flags->backend);
    bench
        ->add_option("--techniques", flags->techniques,
                     "Techniques, comma-separated, each once (default: all shader techniques)")
        ->delimiter(',')
        ->allow_extra_args(false);  // `a,b` as compare's lists, not `a b`
    bench
        ->add_option("--sizes", flags->sizes,
                     "Resolutions WxH, comma-separated, each once, W and H in [1, 16384] and "
                     "within the memory bound of docs/reliability.md")
        ->delimiter(',')
        ->allow_extra_args(false)
        ->capture_default_str();
    bench->add_option("--frames", flags->frames, "Frames per measurement (the median is printed)")
        ->capture_default_str();
    bench->add_flag("--reference-pom", flags->reference_pom,
                    "GPU only: also time pom against a textbook POM shader (a loop with "
                    "texture(); shaders/glsl/reference_pom.glsl, not a technique), frames "
                    "alternating, and compare their images with each other and with the truth");
    return [flags] {
        if (flags->frames < 1 || flags->frames > 10000) {
            throw Error("--frames: expected an integer in [1, 10000], got " +
                        std::to_string(flags->frames));
        }
        std::vector<TechniqueInfo> chosen;
        for (const Technique t : parse_techniques(flags->techniques, "--techniques")) {
            chosen.push_back(technique_info(t));
        }
        if (flags->techniques.empty()) {
            chosen = shader_techniques();
        }
        std::vector<std::pair<int, int>> sizes;
        for (const std::string& size : flags->sizes) {
            sizes.push_back(parse_size(size));
            if (std::count(sizes.begin(), sizes.end(), sizes.back()) > 1) {
                throw Error("--sizes: '" + size + "' is listed twice (each size is timed once)");
            }
        }
        if (chosen.empty() || sizes.empty()) {
            throw Error("bench: nothing to time (empty --techniques or --sizes)");
        }
        // The GPU path times draw() alone (no read-back); the CPU path the whole frame.
        FrameRenderer renderer(parse_backend(flags->backend), {}, flags->scene.bake_settings());
        GpuRenderer* const gpu_renderer = renderer.gpu();
        const bool gpu = gpu_renderer != nullptr;
        if (flags->reference_pom && !gpu) {
            throw Error("--reference-pom: needs --backend gpu (the reference shader is GLSL only)");
        }
        std::vector<Technique> ids;
        for (const TechniqueInfo& t : chosen) {
            ids.push_back(t.id);
        }
        const SceneDescription base = flags->scene.describe(ids);
        for (const auto& [w, h] : sizes) {  // each size against the memory bound, before timing
            check_frame_memory(w, h, frame_memory_budget(), "--sizes");
        }
        SceneDescription description = base;
        const bool timed = gpu && timer_measures_draws(gpu_renderer->renderer());
        std::printf("# %s, %s, height LOD %s, median of %d frames, ms per frame (%s)\n",
                    gpu ? ("gpu (" + gpu_renderer->renderer() + ")").c_str() : "cpu",
                    material_source_name(base.material).c_str(),
                    height_lod_info(description.height_lod).name, flags->frames,
                    timed ? "the draw: GPU timer / wall"
                    : gpu ? "wall time of the draw; a software rasterizer's GPU timer measures "
                            "nothing, so it is left out"
                          : "wall time");
        std::printf("%-18s", "technique");
        for (const auto& [w, h] : sizes) {
            std::printf(" %20s", (std::to_string(w) + "x" + std::to_string(h)).c_str());
        }
        std::printf("\n");
        for (const TechniqueInfo& t : chosen) {
            std::printf("%-18s", t.name);
            for (const auto& [w, h] : sizes) {
                description = with_technique(base, t.id);
                description.width = w;
                description.height = h;
                Scene scene = build_scene(description);
                renderer.attach_baked_data(scene);  // loaded or baked before timing
                std::vector<double> timer_ms;
                std::vector<double> wall_ms;
                if (gpu) {
                    gpu_renderer->draw(scene);  // warm-up: program compile, first upload
                    for (int i = 0; i < flags->frames; ++i) {
                        const auto start = std::chrono::steady_clock::now();
                        timer_ms.push_back(1000.0 * gpu_renderer->draw(scene));
                        wall_ms.push_back(1000.0 * std::chrono::duration<double>(
                                                       std::chrono::steady_clock::now() - start)
                                                       .count());
                    }
                    if (timed) {
                        std::printf(" %9.3f / %8.3f", median(timer_ms), median(wall_ms));
                    } else {
                        std::printf(" %20.3f", median(wall_ms));
                    }
                } else {
                    for (int i = 0; i < flags->frames; ++i) {
                        wall_ms.push_back(1000.0 * renderer.render(scene).stats.wall_seconds);
                    }
                    std::printf(" %20.3f", median(wall_ms));
                }
                std::fflush(stdout);
            }
            std::printf("\n");
        }
        if (flags->reference_pom) {
            bench_reference_pom(*gpu_renderer, description, sizes, flags->frames);
        }
    };
}

}  // namespace parallax::cli
