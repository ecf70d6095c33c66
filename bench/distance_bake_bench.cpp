// The distance bake's cost (issue 11 target: 512² x 64 slices under 2 s on the 2 cores) and its
// linear scaling: the built-in grates material (one-texel walls) at 128², 256² and 512², 64
// slices, and 512² at the default 32. The transform is O(texels x slices); the time per voxel
// ("ns/voxel") should stay flat across sizes. docs/performance.md records the numbers and the
// command.
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>
#include <utility>

#include "bake/distance_bake.hpp"
#include "core/procedural_materials.hpp"
#include "core/texture.hpp"

namespace {

void BM_DistanceBake(benchmark::State& state, int size, int slices) {
    const parallax::Material material = parallax::builtin_material("grates", size);
    const parallax::Texture2D texture = parallax::make_texture(material.rgba);
    parallax::DistanceBakeOptions options;
    options.slices = slices;
    double seconds = 0.0;
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        const parallax::DistanceVolume volume =
            parallax::bake_distance_volume(texture, 0.05f, options);
        benchmark::DoNotOptimize(volume.codes.data());
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    const double voxels = double(size) * double(size) * double(slices);
    state.counters["ns_per_voxel"] = seconds * 1e9 / (voxels * double(state.iterations()));
    state.counters["Mvoxels"] = voxels * 1e-6;
}

void register_all() {
    for (const auto& [size, slices] :
         {std::pair{128, 64}, std::pair{256, 64}, std::pair{512, 64}, std::pair{512, 32}}) {
        benchmark::RegisterBenchmark(
            ("distance/bake/grates-" + std::to_string(size) + "x" + std::to_string(slices)).c_str(),
            BM_DistanceBake, size, slices)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    }
}

}  // namespace

int main(int argc, char** argv) {
    register_all();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
