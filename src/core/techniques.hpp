// The closed set of techniques (DESIGN.md): an enum plus one table that gives every entry its
// CLI name, GLSL function, data needs and documentation line, so CLI, shaders and reports
// cannot drift apart.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace parallax {

enum class Technique {
    none,
    bump,
    parallax,
    parallax_limited,
    parallax_slope,
    steep,
    pom,
    vdm,
    truth
};

// How a technique's trace fetches heights along the view ray, which the `step` height level of
// detail needs (shaders/common/footprint.glsl, search_step_uv).
enum class HeightSearch {
    none,         // no height fetch in the trace (none, bump, vdm, truth): height_lod unread
    full_offset,  // may land anywhere on the ray at once: one step is the full depth offset
    layers,       // marches in layer_count layers: one step is one layer (TECHNIQUE_LAYERED)
};

struct TechniqueInfo {
    Technique id;
    const char* name;            // CLI name, e.g. "parallax-limited"
    const char* glsl_function;   // entry point in shaders/techniques/, e.g. "trace_pom"
    const char* data;            // precomputed data it reads, e.g. "height"
    const char* description;     // one line
    const char* paper;           // citation
    bool bump_normal;            // shading perturbs the normal from D_u, D_v (false for `none`)
    bool moves_uv;               // the seen texel can differ from the one under the pixel
    bool shared_shader;          // written in shaders/ (false: `truth`, ray traced on the CPU)
    bool baked;                  // reads a table baked beforehand (`vdm`: src/bake/), not only
                                 // the material, so callers must supply it
    HeightSearch height_search;  // how its height fetches (at height_lod) walk the ray
    // Its own self-shadowing (--shadows METHOD): "vdm" (the table test), "rays" (truth's
    // shadow rays); nullptr: it has none, so a scene with shadows is refused.
    const char* shadow_method;
};

std::span<const TechniqueInfo> all_techniques();
// The techniques written in the shared GLSL/C++ code: all but `truth`.
std::vector<TechniqueInfo> shader_techniques();
// The shared-code techniques that read nothing but the material (all but `vdm` and `truth`).
std::vector<TechniqueInfo> material_only_techniques();
const TechniqueInfo& technique_info(Technique t);
// Throws parallax::Error listing the valid names when `name` is none of them.
Technique technique_from_name(std::string_view name);
// "none, bump, parallax, ..." for error and help messages.
std::string technique_names();

}  // namespace parallax
