// The closed set of techniques (DESIGN.md): an enum plus one table that gives every entry its
// CLI name, GLSL and C++ entry points, the baked data it reads, its shadow method and its
// documentation line, so CLI, shaders, renderers and reports cannot drift apart. The rows live
// in src/core/shared_code.cpp, the translation unit that compiles the shared functions, so that
// a row points at its C++ entry points.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/data_kinds.hpp"
#include "core/shared_types.hpp"

namespace parallax {

namespace shader {
// Every technique's trace_<name> and every shadow method has one signature
// (shaders/common/fragment.glsl), so the fragment pipeline calls any of them the same way.
using TraceFunction = TraceResult (*)(sampler2D material, BakedData baked, vec2 uv, vec3 view_ts,
                                      TechniqueParams p);
using ShadowFunction = bool (*)(sampler2D material, BakedData baked, TraceResult hit, vec3 light_ts,
                                TechniqueParams p, int& fetches);
}  // namespace shader

enum class Technique {
    none,
    bump,
    parallax,
    parallax_limited,
    parallax_slope,
    steep,
    pom,
    relief,
    secant,
    sphere_trace,
    maxmip,
    cone,
    relaxed_cone,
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
    const char* data;            // what it reads, for docs and reports, e.g. "height"
    const char* description;     // one line
    const char* paper;           // citation
    bool bump_normal;            // shading perturbs the normal from D_u, D_v (false for `none`)
    bool moves_uv;               // the seen texel can differ from the one under the pixel
    bool shared_shader;          // written in shaders/ (false: `truth`, ray traced on the CPU)
    DataKinds baked_data;        // the baked data kinds it reads besides the material, which
                                 // callers must put in the scene (0: the material only)
    HeightSearch height_search;  // how its height fetches (at height_lod) walk the ray
    // Its own self-shadowing (--shadows METHOD): "march" (the search techniques' light ray
    // marched through the height field), "vdm" (the table test), "rays" (truth's shadow rays);
    // nullptr: it has none, so a scene with shadows is refused. Rows may share a method.
    const char* shadow_method;
    const char* glsl_shadow_function;  // the shared shadow method, e.g. "vdm_in_shadow"; nullptr:
                                       // none in shared code (no_self_shadow runs)
    shader::TraceFunction trace;       // glsl_function compiled as C++ (nullptr for truth)
    shader::ShadowFunction shadow;     // glsl_shadow_function compiled as C++, or nullptr

    bool reads(DataKind k) const { return (baked_data & data_kind_bit(k)) != 0; }
};

std::span<const TechniqueInfo> all_techniques();
// Sets the members of `p` that follow from the technique's registry row: technique, layered
// (its height search marches in layers: the `step` height LOD) and soft_shadows (its own shadow
// method is the light march, whose samples a disk light's soft shadows read,
// common/soft_shadow.glsl).
void set_technique(shader::TechniqueParams& p, Technique t);
// The techniques written in the shared GLSL/C++ code: all but `truth`.
std::vector<TechniqueInfo> shader_techniques();
// The shared-code techniques that read nothing but the material (no baked data; not `truth`).
std::vector<TechniqueInfo> material_only_techniques();
const TechniqueInfo& technique_info(Technique t);
// Throws parallax::Error listing the valid names when `name` is none of them.
Technique technique_from_name(std::string_view name);
// "none, bump, parallax, ..." for error and help messages.
std::string technique_names();
// "cone, relaxed-cone": the techniques that read data kind `k`, for messages.
std::string technique_names_reading(DataKind k);

}  // namespace parallax
