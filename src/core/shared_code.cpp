// Compiles every function of the shared GLSL/C++ subset as C++, in the order of
// shaders/shared.list, and holds the technique registry's rows, which point at those functions.
// GLSL has no way to mark a parameter unused, so that warning is off here.
#include "core/shared_code.hpp"

#include <string>

#include "core/error.hpp"

#pragma GCC diagnostic ignored "-Wunused-parameter"

namespace parallax {
namespace shader {

#include "shared_functions.inc"

}  // namespace shader

namespace {

using namespace shader;

constexpr TechniqueInfo kTechniques[] = {
    // id, name, GLSL function, data, idea, paper, bump normal, moves uv, shared shader, baked
    // data kinds, height search, shadow method, GLSL shadow function, C++ trace, C++ shadow
    {Technique::none, "none", "trace_none", "-", "plain texture mapping, coarse normal", "-", false,
     false, true, 0, HeightSearch::none, nullptr, nullptr, trace_none, nullptr},
    {Technique::bump, "bump", "trace_bump", "height",
     "bump mapping: lighting only, normal from D_u, D_v", "Blinn 1978", true, false, true, 0,
     HeightSearch::none, nullptr, nullptr, trace_bump, nullptr},
    {Technique::parallax, "parallax", "trace_parallax", "height",
     "one step: uv' = uv - (v.xy / v.z) (1 - D) s", "Kaneko et al. 2001", true, true, true, 0,
     HeightSearch::full_offset, nullptr, nullptr, trace_parallax, nullptr},
    {Technique::parallax_limited, "parallax-limited", "trace_parallax_limited", "height",
     "offset limiting: uv' = uv - v.xy (1 - D) s", "Welsh 2004", true, true, true, 0,
     HeightSearch::full_offset, nullptr, nullptr, trace_parallax_limited, nullptr},
    {Technique::parallax_slope, "parallax-slope", "trace_parallax_slope", "height+gradient",
     "iterate: intersect the ray with the height field's tangent plane", "Premecz 2006", true, true,
     true, 0, HeightSearch::full_offset, nullptr, nullptr, trace_parallax_slope, nullptr},
    {Technique::steep, "steep", "trace_steep", "height",
     "linear march through layers, first sample below the surface", "McGuire & McGuire 2005", true,
     true, true, 0, HeightSearch::layers, "march", "height_march_in_shadow", trace_steep,
     height_march_in_shadow},
    {Technique::pom, "pom", "trace_pom", "height",
     "linear march, layers by view angle, last segment intersected", "Tatarchuk 2006", true, true,
     true, 0, HeightSearch::layers, "march", "height_march_in_shadow", trace_pom,
     height_march_in_shadow},
    {Technique::relief, "relief", "trace_relief", "height",
     "linear march, then binary search on the last segment", "Policarpo et al. 2005", true, true,
     true, 0, HeightSearch::layers, "march", "height_march_in_shadow", trace_relief,
     height_march_in_shadow},
    {Technique::secant, "secant", "trace_secant", "height",
     "linear march, then secant iterations on the last segment", "Risser et al. 2007", true, true,
     true, 0, HeightSearch::layers, "march", "height_march_in_shadow", trace_secant,
     height_march_in_shadow},
    {Technique::sphere_trace, "sphere-trace", "trace_sphere_trace", "distance volume",
     "step by the distance to the surface (at least a layer), then binary search", "Donnelly 2005",
     true, true, true, data_kind_bit(DataKind::distance), HeightSearch::layers, "distance",
     "sphere_trace_in_shadow", trace_sphere_trace, sphere_trace_in_shadow},
    {Technique::maxmip, "maxmip", "trace_maxmip", "max pyramid",
     "walk a max pyramid down to one cell, then the exact hit on its bilinear patch",
     "Tevs et al. 2008", true, true, true, data_kind_bit(DataKind::maxmip), HeightSearch::none,
     "maxmip", "maxmip_in_shadow", trace_maxmip, maxmip_in_shadow},
    {Technique::cone, "cone", "trace_cone", "cone map + max pyramid",
     "step inside each cell's empty cone; where it is short, the exact hit on the cell's patch",
     "Dummer 2006; Bán et al. 2024", true, true, true,
     data_kind_bit(DataKind::maxmip) | data_kind_bit(DataKind::cone), HeightSearch::none, "maxmip",
     "maxmip_in_shadow", trace_cone, maxmip_in_shadow},
    {Technique::relaxed_cone, "relaxed-cone", "trace_relaxed_cone",
     "relaxed cone map + max pyramid",
     "step through cones a ray crosses the field in at most once; halve the step that crossed, "
     "then the exact hit on the cell's patch",
     "Policarpo & Oliveira 2007; Bán et al. 2024", true, true, true,
     data_kind_bit(DataKind::maxmip) | data_kind_bit(DataKind::relaxed_cone), HeightSearch::none,
     "maxmip", "maxmip_in_shadow", trace_relaxed_cone, maxmip_in_shadow},
    {Technique::vdm, "vdm", "trace_vdm", "VDM table",
     "look the hit up in a baked 5D table d(u,v,theta,phi,c); no hit = silhouette",
     "Wang et al. 2003", true, true, true, data_kind_bit(DataKind::vdm), HeightSearch::none, "vdm",
     "vdm_in_shadow", trace_vdm, vdm_in_shadow},
    {Technique::truth, "truth", "-", "micro-mesh",
     "the really displaced surface, ray traced with Embree: the oracle", "ground truth", true, true,
     false, 0, HeightSearch::none, "rays", nullptr, nullptr, nullptr},
};

// The row of p.technique, checked once per call: trace_technique runs per pixel.
const TechniqueInfo& row_of(int technique) {
    if (technique < 0 || technique >= int(std::size(kTechniques))) {
        throw Error("internal error: technique index " + std::to_string(technique));
    }
    return kTechniques[technique];
}

}  // namespace

std::span<const TechniqueInfo> all_techniques() {
    return kTechniques;
}

namespace shader {

TraceResult trace_technique(sampler2D material, BakedData baked, vec2 uv, vec3 view_ts,
                            TechniqueParams p) {
    const TechniqueInfo& info = row_of(p.technique);
    if (info.trace == nullptr) {
        throw Error(std::string("technique '") + info.name +
                    "' has no shared shader code (truth is ray traced: see src/truth/)");
    }
    return info.trace(material, baked, uv, view_ts, p);
}

bool technique_in_shadow(sampler2D material, BakedData baked, TraceResult hit, vec3 light_ts,
                         TechniqueParams p, INOUT(int) fetches) {
    const ShadowFunction shadow = row_of(p.technique).shadow;
    return shadow != nullptr && shadow(material, baked, hit, light_ts, p, fetches);
}

TraceResult trace(Technique t, sampler2D material, vec2 uv, vec3 view_ts, TechniqueParams p,
                  const BakedData& baked) {
    set_technique(p, t);
    return trace_technique(material, baked, uv, view_ts, p);
}

}  // namespace shader
}  // namespace parallax
