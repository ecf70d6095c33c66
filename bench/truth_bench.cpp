// Ground-truth cost (issue 3 targets: BVH for ~2M micro-triangles under 2 s, a 1280x720 truth
// frame with shadow rays under 1 s, both on 2 cores). `truth/build/...`: tessellation,
// displacement and BVH build, with the micro-mesh's triangles and memory (micro-mesh buffers +
// Embree's BVH) as counters. `truth/render/...`: one frame of the default scene (SceneDescription
// defaults: bricks 512 on the plane, 1280x720) with shadows, rays per second counting primary
// and shadow rays. docs/truth.md records the numbers and the command.
#include <benchmark/benchmark.h>

#include "core/scene.hpp"
#include "truth/truth_renderer.hpp"

namespace {

parallax::Scene scene_of(const std::string& mesh, int material_size) {
    parallax::SceneDescription description;
    description.mesh = mesh;
    description.material.builtin_size = material_size;
    description.shadows = true;
    return parallax::build_scene(description);
}

void BM_TruthBuild(benchmark::State& state, std::string mesh, int material_size) {
    const parallax::Scene scene = scene_of(mesh, material_size);
    std::int64_t triangles = 0;
    std::int64_t bytes = 0;
    for (auto _ : state) {
        const parallax::TruthScene truth(scene);
        triangles = truth.triangle_count();
        bytes = truth.memory_bytes();
    }
    state.counters["Mtriangles"] = double(triangles) * 1e-6;
    state.counters["MB"] = double(bytes) / (1024.0 * 1024.0);
}

void BM_TruthRender(benchmark::State& state) {
    const parallax::Scene scene = scene_of("plane", 512);
    const parallax::TruthScene truth(scene);
    parallax::Frame frame;
    for (auto _ : state) {
        parallax::render_truth(scene, truth, frame);
        benchmark::DoNotOptimize(frame.color.samples.data());
    }
    // One primary ray per pixel, one shadow ray per hit.
    const double rays = double(frame.width) * frame.height + double(frame.stats.covered_pixels);
    state.counters["Mrays/s"] =
        benchmark::Counter(rays * 1e-6 * double(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["Mtriangles"] = double(truth.triangle_count()) * 1e-6;
}

void register_all() {
    // The plane with the default 512 material: 1024^2 texels under it, about 2.1M triangles.
    benchmark::RegisterBenchmark("truth/build/plane-512", BM_TruthBuild, "plane", 512)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    // The sphere at 512 (uv [0,6] x [0,3]): about 9M triangles, the memory case.
    benchmark::RegisterBenchmark("truth/build/sphere-512", BM_TruthBuild, "sphere", 512)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1);
    benchmark::RegisterBenchmark("truth/render/default-shadows", BM_TruthRender)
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
