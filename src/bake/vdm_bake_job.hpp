// The jobs of the VDM bake (vdm_bake.cpp): one per (curvature, azimuth, slab), each building
// its slab's bent micro-mesh (vdm_bake_mesh.hpp) and casting the rays of the slab's texels on
// one thread, writing its columns of the table. Internal to src/bake/vdm_bake*.cpp.
#pragma once

#include <atomic>
#include <cstdint>

#include "bake/vdm_bake.hpp"
#include "bake/vdm_bake_mesh.hpp"

namespace parallax::vdm_bake {

inline constexpr double kPi = 3.14159265358979324;
inline constexpr double kHalfPi = 0.5 * kPi;
// A slab's mesh, with its rays' reach and borders, spans at most this many turns of the
// cylinder (times 0.999 for rounding): half a turn, πR of arclength. Any span under one turn
// would keep the bent mesh from wrapping onto itself (at each angle about the axis there is
// then one sheet, and a ray stays within the angles it was meshed for); half a turn is the
// margin the design asks for. It rejects coarse, deep, strongly curved layouts (validate).
inline constexpr double kMaxSpanTurns = 0.5;

// One table texel of slack around every region, beyond the rays' exact reach (uv units).
double region_margin(const VdmLayout& layout);
// The margin plus the cell diagonal that the region test and the vertices add on each side
// (uv units, `cell` = 1 / vertices per uv unit).
double region_border(const VdmLayout& layout, double cell);

// The depth a ray must reach below the top to have left the facets of the shell: the shell
// plus the facets' chordal sag at this curvature.
double shell_depth(double curvature, double cell, double depth_scale);

// Extent in a (arclength along w) of the texel centres' hull [h, 1 - h]^2 at azimuth w.
double hull_extent(const VdmLayout& layout, glm::dvec2 w);

// The widest slab (arclength of ray origins) whose mesh, with the rays' reach and the
// borders, spans less than half the circumference; +infinity on the flat base.
double max_slab_width(const VdmLayout& layout, double curvature, double cell);

struct Job {
    int curvature = 0;  // layout index
    int azimuth = 0;
    int slab = 0;
    int slabs = 1;
    double cost = 0.0;  // for the largest-first order: rays
};

struct Counters {
    std::atomic<std::int64_t> rays{0};
    std::atomic<std::int64_t> builds{0};
    std::atomic<std::int64_t> triangles{0};
    std::atomic<std::int64_t> hits_after_miss{0};
    std::atomic<std::int64_t> texels_done{0};  // progress: texel x direction-set units
    std::atomic<bool> cancel{false};
};

// Everything a job reads.
struct BakeInputs {
    const EmbreeDevice& device;
    const VdmLayout& layout;
    const VdmBakeOptions& options;
    const HeightGrid& grid;
    const BentMesh* flat_mesh;  // the shared c = 0 mesh (null if no sample is 0)
    VdmRawTable& table;
    Counters& counters;
};

// Builds the job's mesh (unless it is the shared flat one) and casts its rays. Stops early,
// leaving its columns partly written, when counters.cancel is set.
void run_job(const BakeInputs& inputs, const Job& job);

}  // namespace parallax::vdm_bake
