// `parallax bench`: milliseconds per frame per technique and resolution, the median of N
// frames. CPU: the frame's wall time. GPU: the draw alone (uploads are cached and nothing is
// read back), as the GL_TIME_ELAPSED query reports it and as wall time until the query's
// result is available; the two agree on real GPUs, while llvmpipe's timer query is not
// meaningful (it renders at the flush), so there the wall time is the number to read.
// docs/performance.md records the output with the renderer string.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/parse.hpp"
#include "frame_renderer.hpp"

namespace parallax::cli {
namespace {

struct BenchFlags {
    SceneFlags scene;
    std::string backend = "gpu";
    std::vector<std::string> techniques;
    std::vector<std::string> sizes = {"1280x720", "3840x2160"};
    int frames = 10;
};

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

Action add_bench_command(CLI::App& app) {
    auto flags = std::make_shared<BenchFlags>();
    CLI::App* bench = app.add_subcommand(
        "bench", "Time techniques: median milliseconds per frame over --frames, per resolution");
    flags->scene.add_to(*bench, false);
    add_backend_flag(*bench, flags->backend);
    bench->add_option("--techniques", flags->techniques, "Techniques (default: all shader techniques)")
        ->delimiter(',');
    bench->add_option("--sizes", flags->sizes, "Resolutions WxH")->delimiter(',')->capture_default_str();
    bench->add_option("--frames", flags->frames, "Frames per measurement (the median is printed)")
        ->capture_default_str();
    return [flags] {
        if (flags->frames < 1 || flags->frames > 10000) {
            throw Error("--frames: expected an integer in [1, 10000], got " +
                        std::to_string(flags->frames));
        }
        std::vector<TechniqueInfo> chosen;
        if (flags->techniques.empty()) {
            chosen = shader_techniques();
        } else {
            for (const std::string& name : flags->techniques) {
                chosen.push_back(technique_info(technique_from_name(name)));
            }
        }
        std::vector<std::pair<int, int>> sizes;
        for (const std::string& size : flags->sizes) {
            sizes.push_back(parse_size(size));
        }
        if (chosen.empty() || sizes.empty()) {
            throw Error("bench: nothing to time (empty --techniques or --sizes)");
        }
        const bool gpu = flags->backend == "gpu";
        // The GPU path draws through its own renderer (draw() without read-back); the CPU path
        // through the CLI's, which also rejects a --backend that is neither.
        std::unique_ptr<GpuRenderer> gpu_renderer;
        std::unique_ptr<FrameRenderer> renderer;
        if (gpu) {
            gpu_renderer = std::make_unique<GpuRenderer>();
        } else {
            renderer = std::make_unique<FrameRenderer>(flags->backend);
        }
        std::printf("# %s, %s, median of %d frames, ms per frame (%s)\n",
                    gpu ? ("gpu (" + gpu_renderer->renderer() + ")").c_str() : "cpu",
                    flags->scene.material.c_str(), flags->frames,
                    gpu ? "the draw: GPU timer / wall" : "wall time");
        std::printf("%-18s", "technique");
        for (const auto& [w, h] : sizes) {
            std::printf(" %20s", (std::to_string(w) + "x" + std::to_string(h)).c_str());
        }
        std::printf("\n");
        SceneDescription description = flags->scene.describe();
        for (const TechniqueInfo& t : chosen) {
            std::printf("%-18s", t.name);
            for (const auto& [w, h] : sizes) {
                description.technique = t.id;
                description.width = w;
                description.height = h;
                const Scene scene = build_scene(description);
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
                    std::printf(" %9.3f / %8.3f", median(timer_ms), median(wall_ms));
                } else {
                    for (int i = 0; i < flags->frames; ++i) {
                        wall_ms.push_back(1000.0 * renderer->render(scene).stats.wall_seconds);
                    }
                    std::printf(" %20.3f", median(wall_ms));
                }
                std::fflush(stdout);
            }
            std::printf("\n");
        }
    };
}

}  // namespace parallax::cli
