// The size / error table of the VDM compression schemes (docs/techniques/vdm_compression.md):
// bakes the default table of the built-in bricks material (the default scene's material at its
// default size and depth scale, the default layout) and measures, against that raw table, the
// global SVD at float16 and unorm8 over a range of ranks, clustered PCA, and the max-polar map at
// several silhouette ranks. Prints Markdown tables.
//
//   parallax_vdm_compression_sweep [--material NAME] [--raw FILE] [--quick]
//                                  [--refit [--passes N] [--rank R]]
//
// --material: another built-in material (bricks, cobbles, spikes). --raw FILE keeps the raw table
// (302 MB at the default layout) in FILE, baking only when FILE does not exist, so the sweep can
// be re-run without the bake (a dump of another material is refused). --quick measures a few
// rows only; --refit measures only the SVD with its no-hit entries refitted (--passes N, default
// 8; --rank R: at that rank only) and the plain one at rank 184 (or R).
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "bake/vdm_bake.hpp"
#include "bake/vdm_compress.hpp"
#include "bake/vdm_compress_clustered.hpp"
#include "bake/vdm_compress_measure.hpp"
#include "core/error.hpp"
#include "core/scene.hpp"

namespace {

using namespace parallax;

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The raw dump for --raw: this program's own scratch format (the material's hash, the layout
// struct, then both vectors), valid only for the build that wrote it.
void save_raw(const std::filesystem::path& path, std::uint64_t material_hash,
              const VdmRawTable& table) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(&material_hash), sizeof(material_hash));
    out.write(reinterpret_cast<const char*>(&table.layout), sizeof(VdmLayout));
    out.write(reinterpret_cast<const char*>(table.depth_fraction.data()),
              std::streamsize(table.depth_fraction.size() * sizeof(float)));
    out.write(reinterpret_cast<const char*>(table.max_polar.data()),
              std::streamsize(table.max_polar.size() * sizeof(float)));
    if (!out) {
        throw Error("cannot write " + path.string());
    }
}

VdmRawTable load_raw(const std::filesystem::path& path, std::uint64_t material_hash) {
    VdmRawTable table;
    std::ifstream in(path, std::ios::binary);
    std::uint64_t hash = 0;
    in.read(reinterpret_cast<char*>(&hash), sizeof(hash));
    if (hash != material_hash) {
        throw Error("the raw table dump " + path.string() + " is of another material");
    }
    in.read(reinterpret_cast<char*>(&table.layout), sizeof(VdmLayout));
    table.depth_fraction.resize(std::size_t(table.layout.texel_count()) *
                                table.layout.column_count());
    table.max_polar.resize(std::size_t(table.layout.texel_count()) *
                           table.layout.silhouette_column_count());
    in.read(reinterpret_cast<char*>(table.depth_fraction.data()),
            std::streamsize(table.depth_fraction.size() * sizeof(float)));
    in.read(reinterpret_cast<char*>(table.max_polar.data()),
            std::streamsize(table.max_polar.size() * sizeof(float)));
    if (!in) {
        throw Error("cannot read the raw table dump " + path.string());
    }
    return table;
}

// The default scene's material (or `material`, a built-in name) at its default size and depth
// scale, baked at the default layout.
VdmRawTable default_table(const std::string& material, const std::string& raw_path) {
    SceneDescription description;
    description.material.builtin = material;
    const Scene scene = build_scene(description);
    if (!raw_path.empty() && std::filesystem::exists(raw_path)) {
        std::fprintf(stderr, "reading the raw table from %s\n", raw_path.c_str());
        return load_raw(raw_path, scene.material.hash);
    }
    VdmBakeOptions options;
    options.layout.depth_scale = scene.description.depth_scale;
    VdmBakeStats stats;
    VdmRawTable table = bake_vdm(scene.texture, options, &stats);
    std::fprintf(stderr, "baked %s: %.1f s, %.1f M rays/s\n", scene.material.name.c_str(),
                 stats.seconds, double(stats.rays) * 1e-6 / stats.seconds);
    if (!raw_path.empty()) {
        save_raw(raw_path, scene.material.hash, table);
    }
    return table;
}

// Wall seconds and CPU seconds (all threads) of one step: the machine is shared, so the CPU time
// is the figure that does not depend on what else runs; wall = CPU / 2 on an idle 2-core machine.
struct Timer {
    std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
    std::clock_t cpu = std::clock();
    double wall_seconds() const { return seconds_since(wall); }
    double cpu_seconds() const { return double(std::clock() - cpu) / CLOCKS_PER_SEC; }
};

void print_header() {
    std::printf(
        "| scheme | rank | MB | mean uv (texels) | p95 | max | silhouette mismatch | "
        "mean Δθ_max | seconds (wall / CPU) |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
}

void print_row(const std::string& scheme, const std::string& rank, const VdmCompressionError& e,
               double wall, double cpu) {
    std::printf("| %s | %s | %.3f | %.4f | %.3f | %.2f | %.3f %% | %.3f° | %.2f / %.2f |\n",
                scheme.c_str(), rank.c_str(), double(e.stored_bytes) * 1e-6, e.mean_uv_texels,
                e.p95_uv_texels, e.max_uv_texels, 100.0 * e.silhouette_mismatch,
                e.mean_max_polar_degrees, wall, cpu);
    std::fflush(stdout);
}

const char* name_of(VdmQuantization q) {
    return q == VdmQuantization::float16 ? "float16" : "unorm8";
}

// compress_vdm with `options` at each rank, a row named `scheme` each; the seconds are the
// compression's alone.
void sweep_ranks(const VdmRawTable& table, VdmCompressOptions options, const std::string& scheme,
                 const std::vector<int>& ranks) {
    for (int rank : ranks) {
        options.rank = rank;
        const Timer timer;
        const VdmCompressed c = compress_vdm(table, options);
        const double wall = timer.wall_seconds();
        const double cpu = timer.cpu_seconds();
        print_row(scheme, std::to_string(rank), measure_compression(table, c), wall, cpu);
    }
}

void sweep_svd(const VdmRawTable& table, VdmQuantization q, bool uv_weighted,
               const std::vector<int>& ranks, int silhouette_rank = 8,
               bool name_silhouette = false) {
    std::string scheme = std::string(uv_weighted ? "uv-weighted SVD " : "SVD ") + name_of(q);
    if (name_silhouette) {
        scheme += ", silhouette rank " + std::to_string(silhouette_rank);
    }
    sweep_ranks(table, {0, silhouette_rank, q, uv_weighted}, scheme, ranks);
}

// The SVD with its no-hit entries refitted (VdmCompressOptions::refit_passes).
void sweep_refit(const VdmRawTable& table, VdmQuantization q, int passes,
                 const std::vector<int>& ranks) {
    VdmCompressOptions options{0, 8, q};
    options.refit_passes = passes;
    sweep_ranks(table, options,
                std::string("SVD ") + name_of(q) + ", " + std::to_string(passes) + " refits",
                ranks);
}

void sweep_clustered(const VdmRawTable& table, const VdmCompressed& silhouette, VdmQuantization q,
                     const std::vector<std::pair<int, int>>& configs) {
    for (auto [clusters, rank] : configs) {
        const Timer timer;
        VdmClusteredOptions options;
        options.clusters = clusters;
        options.rank = rank;
        options.quantization = q;
        const VdmCompressionError e = measure_clustered_pca(table, options, silhouette);
        // Its seconds include the measurement (the two are one pass here): an upper bound.
        print_row(std::string("clustered PCA ") + name_of(q) + ", " + std::to_string(clusters) +
                      " clusters",
                  std::to_string(rank), e, timer.wall_seconds(), timer.cpu_seconds());
    }
}

int run(int argc, char** argv) {
    std::string raw_path;
    std::string material = "bricks";
    bool quick = false;
    bool refit_only = false;
    int passes = 8;
    int only_rank = 0;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--raw") == 0 && i + 1 < argc) {
            raw_path = argv[++i];
        } else if (std::strcmp(argv[i], "--material") == 0 && i + 1 < argc) {
            material = argv[++i];
        } else if (std::strcmp(argv[i], "--quick") == 0) {
            quick = true;
        } else if (std::strcmp(argv[i], "--refit") == 0) {
            refit_only = true;
        } else if (std::strcmp(argv[i], "--passes") == 0 && i + 1 < argc) {
            passes = std::atoi(argv[++i]);
        } else if (std::strcmp(argv[i], "--rank") == 0 && i + 1 < argc) {
            only_rank = std::atoi(argv[++i]);
        } else {
            std::fprintf(stderr,
                         "usage: %s [--material NAME] [--raw FILE] [--quick] [--refit [--passes N] "
                         "[--rank R]]\n",
                         argv[0]);
            return 2;
        }
    }
    const VdmRawTable table = default_table(material, raw_path);
    const VdmLayout& l = table.layout;
    std::printf(
        "Table of %s: %d² texels x %d columns (%d polar x %d azimuths x %d curvatures), "
        "s = %g; raw %.1f MB of float32\n",
        material.c_str(), l.size, l.column_count(), l.polar_count, l.azimuth_count,
        l.curvature_count, double(l.depth_scale),
        double(table.depth_fraction.size() + table.max_polar.size()) * 4e-6);

    std::int64_t misses = 0;
    for (float t : table.depth_fraction) {
        misses += t == kVdmNoHit;
    }
    std::printf("No-hit samples: %.3f %% of %zu.\n\n",
                100.0 * double(misses) / double(table.depth_fraction.size()),
                table.depth_fraction.size());
    print_header();
    // The floor of the silhouette column: the raw max-polar map against the raw hits (rays that
    // hit again after a miss, which no θ_max threshold can represent).
    print_row("raw table (reference)", "-",
              measure_reconstruction(
                  table,
                  [&](int first, int count, float* values) {
                      std::copy_n(
                          table.depth_fraction.data() + std::size_t(first) * l.column_count(),
                          std::size_t(count) * l.column_count(), values);
                  },
                  [&](int first, int count, float* values) {
                      std::copy_n(
                          table.max_polar.data() + std::size_t(first) * l.silhouette_column_count(),
                          std::size_t(count) * l.silhouette_column_count(), values);
                  },
                  std::int64_t(table.depth_fraction.size() + table.max_polar.size()) * 4),
              0.0, 0.0);
    using Ranks = std::vector<int>;
    // Refits: 8 passes unless --passes (each pass gains less than the one before,
    // vdm_compression.md), up to rank 184, the most that stays under 4 MB at unorm8.
    const Ranks refit_ranks = only_rank > 0 ? Ranks{only_rank}
                              : quick       ? Ranks{64}
                                            : Ranks{32, 64, 128, 184};
    if (refit_only) {
        sweep_svd(table, VdmQuantization::unorm8, false, {only_rank > 0 ? only_rank : 184});
        sweep_refit(table, VdmQuantization::unorm8, passes, refit_ranks);
        return 0;
    }
    const Ranks ranks = quick ? Ranks{32} : Ranks{8, 16, 32, 48, 64};
    const Ranks unorm8_ranks = quick ? Ranks{64} : Ranks{8, 16, 32, 48, 64, 96, 128, 184};
    sweep_svd(table, VdmQuantization::float16, false, ranks);
    sweep_svd(table, VdmQuantization::unorm8, false, unorm8_ranks);
    sweep_svd(table, VdmQuantization::float16, true, ranks);
    sweep_svd(table, VdmQuantization::unorm8, true, unorm8_ranks);
    sweep_refit(table, VdmQuantization::unorm8, 8, refit_ranks);
    using Configs = std::vector<std::pair<int, int>>;
    const VdmCompressed silhouette = compress_vdm(table, {4, 8});
    sweep_clustered(table, silhouette, VdmQuantization::float16,
                    quick ? Configs{{16, 16}} : Configs{{8, 16}, {16, 8}, {16, 16}, {32, 8}});
    sweep_clustered(
        table, silhouette, VdmQuantization::unorm8,
        quick ? Configs{{16, 16}} : Configs{{8, 16}, {16, 16}, {8, 32}, {16, 32}, {32, 16}});

    std::printf("\nThe max-polar map (t at SVD float16 rank 32; its bytes are in MB):\n\n");
    print_header();
    for (int silhouette_rank : quick ? Ranks{8} : Ranks{4, 8, 16, 32}) {
        sweep_svd(table, VdmQuantization::float16, false, {32}, silhouette_rank, true);
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const parallax::Error& error) {
        std::fprintf(stderr, "error: %s\n", error.what());
        return 1;
    }
}
