// The VDM bake (Wang et al. 2003, section 3; docs/techniques/vdm.md): for each curvature c and
// azimuth φ of the layout, the material's height field is displaced over a base surface bent to
// curvature c along φ (a cylinder whose axis is perpendicular to φ: developable, so the texture
// lies on it without stretching), built as an explicit micro-mesh in an Embree BVH, and a ray is
// cast from every texel centre of the top surface in every polar direction θ_k. The hit gives t
// (vdm_table.hpp); a ray that leaves the shell gives kVdmNoHit. The maximal view polar angle per
// (texel, φ, c) is found by bisection between the last polar sample that hits and the first that
// misses.
#pragma once

#include <cstdint>
#include <functional>

#include "bake/vdm_table.hpp"
#include "core/texture.hpp"

namespace parallax {

struct VdmBakeOptions {
    VdmLayout layout;
    // Micro-vertices per table texel along u and v (as truth's --density): 1 puts one vertex at
    // every table texel corner.
    int vertices_per_texel = 1;
    // Bisection steps of the maximal polar angle between two polar samples.
    int silhouette_steps = 6;
    // Called now and then with the fraction done, in [0, 1], from the calling thread.
    std::function<void(double)> progress;
};

struct VdmBakeStats {
    double seconds = 0.0;
    std::int64_t rays = 0;  // every ray cast, bisection included
    std::int64_t bvh_builds = 0;
    std::int64_t triangles = 0;  // micro-triangles over all builds
    // Polar samples that hit after a smaller θ of the same (texel, φ, c) missed: misses are
    // monotone in θ on the exact shell (docs/techniques/vdm_bake.md), so this counts facet
    // effects at grazing rays; kept as cast.
    std::int64_t hits_after_miss = 0;
};

// Bakes the table of `material` (the scene's texture: heights D in alpha, read at the mip level
// where one texel is one table texel, through the shared sampler). Throws parallax::Error for a
// layout outside the ranges docs/techniques/vdm.md lists (each naming its bake flag).
VdmRawTable bake_vdm(const Texture2D& material, const VdmBakeOptions& options,
                     VdmBakeStats* stats = nullptr);

// Checks the layout's ranges, throwing parallax::Error naming the flag (--size, --polar,
// --azimuths, --curvatures, --max-polar, --max-curvature, --depth-scale).
void validate(const VdmLayout& layout);

}  // namespace parallax
