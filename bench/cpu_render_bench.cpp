// CPU renderer throughput per technique on the default 1280x720 scene (the defaults of
// SceneDescription: bricks on the plane, POM 8-32 layers). Counters: megapixels per second of
// the whole frame (Mpix/s) and of covered pixels only (covered_Mpix/s), and the mean technique
// fetches per covered pixel. docs/performance.md records the numbers and the command.
#include <benchmark/benchmark.h>

#include "core/scene.hpp"
#include "cpu/cpu_renderer.hpp"

namespace {

// `stress`: the spikes material seen from 15 degrees above the plane, where every pixel
// marches far (the grazing worst case), instead of the default scene.
void BM_RenderCpu(benchmark::State& state, parallax::Technique technique, int layers, bool stress) {
    parallax::SceneDescription description;
    description.technique = technique;
    if (stress) {
        description.material.builtin = "spikes";
        description.camera.pitch_deg = 15.0f;
        description.camera.distance = 2.2f;
    }
    if (layers > 0) {
        description.min_layers = description.max_layers = layers;
    }
    const parallax::Scene scene = parallax::build_scene(description);
    parallax::Frame frame;
    for (auto _ : state) {
        parallax::render_cpu(scene, frame);
        benchmark::DoNotOptimize(frame.color.samples.data());
    }
    const parallax::FrameStats& stats = frame.stats;
    const double pixels = double(description.width) * description.height;
    state.counters["Mpix/s"] =
        benchmark::Counter(pixels * 1e-6 * double(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["covered_Mpix/s"] =
        benchmark::Counter(double(stats.covered_pixels) * 1e-6 * double(state.iterations()),
                           benchmark::Counter::kIsRate);
    state.counters["fetches/px"] = stats.mean_fetches;
}

void register_all() {
    for (const parallax::TechniqueInfo& t : parallax::all_techniques()) {
        benchmark::RegisterBenchmark((std::string("cpu/") + t.name).c_str(), BM_RenderCpu, t.id, 0,
                                     false)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    }
    // The target case: POM with a fixed 32 layers.
    benchmark::RegisterBenchmark("cpu/pom-32-layers", BM_RenderCpu, parallax::Technique::pom, 32,
                                 false)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark("cpu/pom-32-layers/spikes-grazing", BM_RenderCpu,
                                 parallax::Technique::pom, 32, true)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
}

}  // namespace

int main(int argc, char** argv) {
    register_all();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
