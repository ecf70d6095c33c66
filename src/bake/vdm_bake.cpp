// The VDM bake (vdm_bake.hpp; docs/techniques/vdm_bake.md explains the geometry): validation,
// the list of jobs (vdm_bake_job.hpp: one per curvature, azimuth and slab, each building its
// bent micro-mesh and casting its texels' rays on one thread), the flat base's mesh shared by
// every azimuth, the jobs on oneTBB largest first, and progress on the caller's thread.
#include "bake/vdm_bake.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include "bake/vdm_bake_job.hpp"
#include "bake/vdm_bake_mesh.hpp"
#include "core/error.hpp"

namespace parallax {
namespace {

using vdm_bake::BakeInputs;
using vdm_bake::BentMesh;
using vdm_bake::Counters;
using vdm_bake::Job;
using vdm_bake::kHalfPi;
using vdm_bake::kPi;
using vdm_bake::MeshRegion;

// The raw table must fit memory: texels x columns floats (plus the silhouette map).
constexpr double kMaxTableBytes = 4e9;
// One bake mesh over this many triangles is refused (about 100 bytes each with its BVH).
constexpr std::int64_t kMaxMeshTriangles = 20'000'000;

std::vector<Job> make_jobs(const VdmLayout& layout, double cell, int silhouette_steps) {
    std::vector<Job> jobs;
    for (int i = 0; i < layout.curvature_count; ++i) {
        const double c = double(layout.curvature(i));
        const double rays_per_texel =
            double(layout.polar_count) + (c > 0.0 ? double(silhouette_steps) : 0.0);
        for (int j = 0; j < layout.azimuth_count; ++j) {
            Job job;
            job.curvature = i;
            job.azimuth = j;
            if (c != 0.0) {
                const double phi = double(layout.azimuth(j));
                const double extent =
                    vdm_bake::hull_extent(layout, glm::dvec2(std::cos(phi), std::sin(phi)));
                job.slabs = std::max(
                    1, int(std::ceil(extent / vdm_bake::max_slab_width(layout, c, cell) - 1e-9)));
            }
            for (int k = 0; k < job.slabs; ++k) {
                job.slab = k;
                job.cost = rays_per_texel * double(layout.texel_count()) / double(job.slabs);
                jobs.push_back(job);
            }
        }
    }
    std::stable_sort(jobs.begin(), jobs.end(),
                     [](const Job& x, const Job& y) { return x.cost > y.cost; });
    return jobs;
}

// Refuses, before anything is allocated, a bake whose largest mesh (the hull grown by the
// rays' reach on every side: the flat base's, an upper bound for every slab) is too large.
void check_triangles(const VdmLayout& layout, int vertices_per_texel) {
    const double n = double(layout.size) * vertices_per_texel;  // vertices per uv unit
    const double cell = 1.0 / n;
    for (int i = 0; i < layout.curvature_count; ++i) {
        const double c = double(layout.curvature(i));
        const double reach =
            vdm_bake::reach_arclength(c, vdm_bake::shell_depth(c, cell, double(layout.depth_scale)),
                                      double(layout.max_polar));
        const double side = 1.0 + 2.0 * (reach + vdm_bake::region_border(layout, cell));
        const double triangles = 2.0 * side * side * n * n;
        if (triangles > double(kMaxMeshTriangles)) {
            throw Error(fmt::format(
                "vdm bake: at curvature {:.3g}, --max-polar {:.4g} degrees and --depth-scale {} "
                "rays travel up to {:.3g} uv, so a bake mesh at --table-size {} would need {:.3g} "
                "triangles, more than {}; lower one of them",
                c, double(layout.max_polar) * 180.0 / kPi, layout.depth_scale, reach, layout.size,
                triangles, double(kMaxMeshTriangles)));
        }
    }
}

void bake_all(const Texture2D& material, const VdmBakeOptions& options, VdmRawTable& table,
              Counters& counters) {
    const VdmLayout& l = options.layout;
    const vdm_bake::HeightGrid grid = vdm_bake::make_height_grid(
        material, l.size, options.vertices_per_texel, double(l.depth_scale));
    const EmbreeDevice device("vdm bake");  // one for the whole bake

    // The flat base: one mesh for every azimuth (layout.curvature(count / 2 - 1) is 0).
    std::unique_ptr<BentMesh> flat;
    for (int i = 0; i < l.curvature_count; ++i) {
        if (l.curvature(i) == 0.0f) {
            MeshRegion region;
            region.all_directions = true;
            region.hull_lo = 0.5 / double(l.size);
            region.hull_hi = 1.0 - region.hull_lo;
            region.reach = vdm_bake::reach_arclength(
                0.0, vdm_bake::shell_depth(0.0, grid.cell, double(l.depth_scale)),
                double(l.max_polar));
            region.margin = vdm_bake::region_margin(l);
            flat = std::make_unique<BentMesh>(device, grid, region);
            counters.builds += 1;
            counters.triangles += flat->triangle_count();
            break;
        }
    }
    const BakeInputs inputs{device, l, options, grid, flat.get(), table, counters};
    const std::vector<Job> jobs = make_jobs(l, grid.cell, options.silhouette_steps);

    // Largest first from a shared queue: one job per thread at a time.
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    tbb::task_group group;
    const int workers = tbb::this_task_arena::max_concurrency();
    for (int k = 0; k < workers; ++k) {
        group.run([&] {
            for (std::size_t j = next++; j < jobs.size() && !counters.cancel.load(); j = next++) {
                try {
                    vdm_bake::run_job(inputs, jobs[j]);
                } catch (...) {
                    const std::lock_guard<std::mutex> lock(failure_mutex);
                    if (!failure) {
                        failure = std::current_exception();
                    }
                    counters.cancel = true;
                }
            }
        });
    }
    group.wait();
    if (failure) {
        std::rethrow_exception(failure);
    }
    if (counters.cancel.load()) {
        return;
    }

    // The straight-down ray (θ_0 = 0) was cast at azimuth 0: the same for every azimuth.
    const int columns = l.column_count();
    tbb::parallel_for(tbb::blocked_range<int>(0, l.texel_count()),
                      [&](const tbb::blocked_range<int>& range) {
                          for (int t = range.begin(); t != range.end(); ++t) {
                              float* row = &table.depth_fraction[std::size_t(t) * columns];
                              for (int i = 0; i < l.curvature_count; ++i) {
                                  const float d0 = row[l.column(0, 0, i)];
                                  for (int j = 1; j < l.azimuth_count; ++j) {
                                      row[l.column(0, j, i)] = d0;
                                  }
                              }
                          }
                      });
}

}  // namespace

void validate(const VdmLayout& layout) {
    const auto fail = [](const std::string& message) { throw Error("vdm bake: " + message); };
    if (!(layout.size >= 8 && layout.size <= 1024)) {
        fail(fmt::format("--table-size must be in [8, 1024] texels, got {}", layout.size));
    }
    if (!(layout.polar_count >= 2 && layout.polar_count <= 64)) {
        fail(fmt::format("--polar must be in [2, 64], got {}", layout.polar_count));
    }
    if (!(layout.azimuth_count >= 4 && layout.azimuth_count <= 256)) {
        fail(fmt::format("--azimuths must be in [4, 256], got {}", layout.azimuth_count));
    }
    if (!(layout.curvature_count >= 2 && layout.curvature_count <= 64 &&
          layout.curvature_count % 2 == 0)) {
        fail(fmt::format("--curvatures must be even and in [2, 64], got {}",
                         layout.curvature_count));
    }
    const double max_polar_deg = double(layout.max_polar) * 180.0 / kPi;
    // 89 degrees, with float rounding of the radians allowed for.
    if (!(layout.max_polar > 0.0f && max_polar_deg <= 89.0 + 1e-4)) {
        fail(fmt::format("--max-polar must be in (0, 89] degrees, got {:.6g}", max_polar_deg));
    }
    if (!(layout.max_curvature > 0.0f && layout.max_curvature <= 64.0f)) {
        fail(fmt::format("--max-curvature must be in (0, 64] per uv unit, got {}",
                         layout.max_curvature));
    }
    if (!(layout.depth_scale > 0.0f && layout.depth_scale <= 1.0f)) {
        fail(fmt::format("--depth-scale must be in (0, 1] uv units, got {}", layout.depth_scale));
    }
    const double bytes = double(layout.texel_count()) *
                         double(layout.column_count() + layout.silhouette_column_count()) * 4.0;
    if (bytes > kMaxTableBytes) {
        fail(fmt::format(
            "the raw table at --table-size {} with --polar {} x --azimuths {} x --curvatures {} "
            "would take {:.3g} GB, more than {:.3g} GB; lower one of them",
            layout.size, layout.polar_count, layout.azimuth_count, layout.curvature_count,
            bytes * 1e-9, kMaxTableBytes * 1e-9));
    }
    // The most convex base with one vertex per texel (the largest cells): its slabs must hold
    // at least a texel, or the shell is too deep or the texels too coarse for the curvature.
    const double cell = 1.0 / double(layout.size);
    if (vdm_bake::max_slab_width(layout, double(layout.max_curvature), cell) < cell) {
        fail(fmt::format(
            "--max-curvature {} is too strong for --depth-scale {} at --table-size {}: rays in "
            "the shell would reach around half the cylinder (radius {:.3g} uv); lower the "
            "curvature or the depth, or raise the size",
            layout.max_curvature, layout.depth_scale, layout.size,
            1.0 / double(layout.max_curvature)));
    }
}

VdmRawTable bake_vdm(const Texture2D& material, const VdmBakeOptions& options,
                     VdmBakeStats* stats) {
    const auto start = std::chrono::steady_clock::now();
    const VdmLayout& l = options.layout;
    validate(l);
    if (!(options.vertices_per_texel >= 1 && options.vertices_per_texel <= 16)) {
        throw Error(fmt::format("vdm bake: vertices per texel must be in [1, 16], got {}",
                                options.vertices_per_texel));
    }
    if (!(options.silhouette_steps >= 0 && options.silhouette_steps <= 30)) {
        throw Error(fmt::format("vdm bake: silhouette steps must be in [0, 30], got {}",
                                options.silhouette_steps));
    }
    if (material.levels.empty() || material.levels[0].width <= 0) {
        throw Error("vdm bake: the material texture is empty");
    }
    check_triangles(l, options.vertices_per_texel);
    VdmRawTable table;
    table.layout = l;
    table.depth_fraction.assign(std::size_t(l.texel_count()) * l.column_count(), kVdmNoHit);
    table.max_polar.assign(std::size_t(l.texel_count()) * l.silhouette_column_count(),
                           float(kHalfPi));

    Counters counters;
    if (!options.progress) {
        bake_all(material, options, table, counters);
    } else {
        // The bake runs on its own thread (a oneTBB master, so both cores still work) and
        // this thread reports progress, so the callback only ever runs on the caller's thread.
        std::mutex mutex;
        std::condition_variable wake;
        bool finished = false;
        std::exception_ptr failure;
        std::thread worker([&] {
            try {
                bake_all(material, options, table, counters);
            } catch (...) {
                failure = std::current_exception();
            }
            const std::lock_guard<std::mutex> lock(mutex);
            finished = true;
            wake.notify_all();
        });
        const double total = double(l.texel_count()) * l.azimuth_count * l.curvature_count;
        double reported = -1.0;
        std::exception_ptr callback_failure;
        std::unique_lock<std::mutex> lock(mutex);
        while (!finished) {
            wake.wait_for(lock, std::chrono::milliseconds(50));
            const double fraction = std::min(1.0, double(counters.texels_done.load()) / total);
            if (!finished && fraction >= reported + 0.01 && !callback_failure) {
                reported = fraction;
                lock.unlock();
                try {
                    options.progress(fraction);
                } catch (...) {  // e.g. the user cancelled: stop the jobs, then rethrow
                    callback_failure = std::current_exception();
                    counters.cancel = true;
                }
                lock.lock();
            }
        }
        lock.unlock();
        worker.join();
        if (callback_failure) {
            std::rethrow_exception(callback_failure);
        }
        if (failure) {
            std::rethrow_exception(failure);
        }
        options.progress(1.0);
    }
    if (stats != nullptr) {
        stats->seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        stats->rays = counters.rays.load();
        stats->bvh_builds = counters.builds.load();
        stats->triangles = counters.triangles.load();
        stats->hits_after_miss = counters.hits_after_miss.load();
    }
    return table;
}

}  // namespace parallax