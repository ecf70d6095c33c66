// The VDM bake's cost (issue 5 target: the default bake under 60 s on 2 cores): the default
// layout (128^2 texels, 8 polar x 32 azimuths x 16 curvatures, max curvature 4/uv, s = 0.05)
// over the built-in bricks material at its default size (512^2, read at mip level 2, where one
// material texel is one table texel). Counters: rays per second (every ray cast, bisection
// included), BVH builds, micro-triangles over all builds. docs/techniques/vdm_bake.md records
// the numbers and the command.
#include <benchmark/benchmark.h>

#include "bake/vdm_bake.hpp"
#include "core/procedural_materials.hpp"
#include "core/texture.hpp"

namespace {

void BM_VdmBake(benchmark::State& state, int azimuths) {
    const parallax::Material material = parallax::builtin_material("bricks");
    const parallax::Texture2D texture = parallax::make_texture(material.rgba);
    parallax::VdmBakeOptions options;  // the default layout
    options.layout.azimuth_count = azimuths;
    parallax::VdmBakeStats stats;
    for (auto _ : state) {
        const parallax::VdmRawTable table = parallax::bake_vdm(texture, options, &stats);
        benchmark::DoNotOptimize(table.depth_fraction.data());
    }
    state.counters["Mrays/s"] = double(stats.rays) * 1e-6 / stats.seconds;
    state.counters["Mrays"] = double(stats.rays) * 1e-6;
    state.counters["builds"] = double(stats.bvh_builds);
    state.counters["Mtriangles"] = double(stats.triangles) * 1e-6;
    state.counters["hits_after_miss"] = double(stats.hits_after_miss);
}

void register_all() {
    benchmark::RegisterBenchmark("vdm/bake/default-bricks", BM_VdmBake, 32)
        ->Unit(benchmark::kSecond)
        ->UseRealTime()
        ->Iterations(1);
    // A quarter of the azimuths: the same work per job, for quick comparisons.
    benchmark::RegisterBenchmark("vdm/bake/quarter-bricks", BM_VdmBake, 8)
        ->Unit(benchmark::kSecond)
        ->UseRealTime()
        ->Iterations(1);
}

}  // namespace

int main(int argc, char** argv) {
    register_all();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
