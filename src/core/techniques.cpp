#include "core/techniques.hpp"

#include "core/error.hpp"

namespace parallax {
namespace {

constexpr TechniqueInfo kTechniques[] = {
    // id, name, GLSL function, data, idea, paper, bump normal, moves uv, shared shader, baked,
    // height search, shadow method
    {Technique::none, "none", "trace_none", "-", "plain texture mapping, coarse normal", "-", false,
     false, true, false, HeightSearch::none, nullptr},
    {Technique::bump, "bump", "trace_bump", "height",
     "bump mapping: lighting only, normal from D_u, D_v", "Blinn 1978", true, false, true, false,
     HeightSearch::none, nullptr},
    {Technique::parallax, "parallax", "trace_parallax", "height",
     "one step: uv' = uv - (v.xy / v.z) (1 - D) s", "Kaneko et al. 2001", true, true, true, false,
     HeightSearch::full_offset, nullptr},
    {Technique::parallax_limited, "parallax-limited", "trace_parallax_limited", "height",
     "offset limiting: uv' = uv - v.xy (1 - D) s", "Welsh 2004", true, true, true, false,
     HeightSearch::full_offset, nullptr},
    {Technique::parallax_slope, "parallax-slope", "trace_parallax_slope", "height+gradient",
     "iterate: intersect the ray with the height field's tangent plane", "Premecz 2006", true, true,
     true, false, HeightSearch::full_offset, nullptr},
    {Technique::steep, "steep", "trace_steep", "height",
     "linear march through layers, first sample below the surface", "McGuire & McGuire 2005", true,
     true, true, false, HeightSearch::layers, nullptr},
    {Technique::pom, "pom", "trace_pom", "height",
     "linear march, layers by view angle, last segment intersected", "Tatarchuk 2006", true, true,
     true, false, HeightSearch::layers, nullptr},
    {Technique::vdm, "vdm", "trace_vdm", "VDM table",
     "look the hit up in a baked 5D table d(u,v,theta,phi,c); no hit = silhouette",
     "Wang et al. 2003", true, true, true, true, HeightSearch::none, "vdm"},
    {Technique::truth, "truth", "-", "micro-mesh",
     "the really displaced surface, ray traced with Embree: the oracle", "ground truth", true, true,
     false, false, HeightSearch::none, "rays"},
};

}  // namespace

std::span<const TechniqueInfo> all_techniques() {
    return kTechniques;
}

std::vector<TechniqueInfo> shader_techniques() {
    std::vector<TechniqueInfo> shaders;
    for (const TechniqueInfo& info : kTechniques) {
        if (info.shared_shader) {
            shaders.push_back(info);
        }
    }
    return shaders;
}

std::vector<TechniqueInfo> material_only_techniques() {
    std::vector<TechniqueInfo> techniques;
    for (const TechniqueInfo& info : kTechniques) {
        if (info.shared_shader && !info.baked) {
            techniques.push_back(info);
        }
    }
    return techniques;
}

const TechniqueInfo& technique_info(Technique t) {
    for (const TechniqueInfo& info : kTechniques) {
        if (info.id == t) {
            return info;
        }
    }
    throw Error("internal error: technique without a registry entry");
}

std::string technique_names() {
    std::string names;
    for (const TechniqueInfo& info : kTechniques) {
        names += (names.empty() ? "" : ", ") + std::string(info.name);
    }
    return names;
}

Technique technique_from_name(std::string_view name) {
    for (const TechniqueInfo& info : kTechniques) {
        if (name == info.name) {
            return info.id;
        }
    }
    throw Error("unknown technique '" + std::string(name) +
                "' (expected one of: " + technique_names() + ")");
}

}  // namespace parallax
