// `parallax bench`: milliseconds per frame per technique and resolution, the median of N
// frames, on the CPU (wall time) or the GPU (the draw's GL_TIME_ELAPSED, which excludes
// uploads and read-back). docs/performance.md records its output with the renderer string.
#include <algorithm>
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
        FrameRenderer renderer(flags->backend);
        const bool gpu = flags->backend == "gpu";
        std::printf("# %s, %s, median of %d frames, ms per frame (%s)\n",
                    renderer.describe().c_str(), flags->scene.material.c_str(), flags->frames,
                    gpu ? "GPU time of the draw" : "wall time");
        std::printf("%-18s", "technique");
        for (const auto& [w, h] : sizes) {
            std::printf(" %12s", (std::to_string(w) + "x" + std::to_string(h)).c_str());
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
                renderer.render(scene);  // warm-up: program compile, first upload
                std::vector<double> ms;
                for (int i = 0; i < flags->frames; ++i) {
                    const Frame f = renderer.render(scene);
                    ms.push_back(1000.0 * (gpu ? f.stats.gpu_seconds : f.stats.wall_seconds));
                }
                std::printf(" %12.3f", median(ms));
                std::fflush(stdout);
            }
            std::printf("\n");
        }
    };
}

}  // namespace parallax::cli
