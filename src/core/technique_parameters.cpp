#include "core/technique_parameters.hpp"

#include <algorithm>
#include <climits>
#include <stdexcept>
#include <type_traits>

namespace parallax {
namespace {

// Both members of one type, so a float parameter never feeds an int field.
template <class T>
ParameterField make_parameter_field(T SceneDescription::*scene, T shader::TechniqueParams::*params,
                                    const char* glsl_name) {
    return {scene, params, glsl_name};
}

// The GLSL name is the C++ member's own spelling: shader::TechniqueParams is compiled from
// shaders/common/types.glsl, so the uniform u_params.<name> exists exactly when the member does.
#define PARAMETER_FIELD(scene_member, glsl_member)                                               \
    make_parameter_field(&SceneDescription::scene_member, &shader::TechniqueParams::glsl_member, \
                         #glsl_member)

const std::vector<TechniqueParameter>& table() {
    static const std::vector<TechniqueParameter> rows = {
        {.key = "depth_scale",
         .flag = "--depth-scale",
         .field = PARAMETER_FIELD(depth_scale, depth_scale),
         .min = 0.0,
         .max = 10.0,
         .at_least = nullptr,
         .expected = "a depth (uv units)",
         .readers = {},
         .help = "Shell depth in uv units: height 0 lies this far below the surface",
         .axis = nullptr,
         // --depth-scale accepts up to 10, and such a value shows (and sticks) until the slider
         // is moved, but shells deeper than this are mostly artefacts at any angle.
         .slider = {0.25f, false, "%.3f uv"}},
        {.key = "min_layers",
         .flag = "--min-layers",
         .field = PARAMETER_FIELD(min_layers, min_layers),
         .min = 1.0,
         .max = double(shader::MAX_LAYERS),
         .at_least = nullptr,
         .expected = "an integer",
         .readers = {Technique::steep, Technique::pom, Technique::relief, Technique::secant,
                     Technique::sphere_trace},
         .help = "layers looking straight down",
         .axis = "layers",
         .slider = {float(shader::MAX_LAYERS), true, "%d"}},
        {.key = "max_layers",
         .flag = "--max-layers",
         .field = PARAMETER_FIELD(max_layers, max_layers),
         .min = 1.0,
         .max = double(shader::MAX_LAYERS),
         .at_least = "min_layers",
         .expected = "an integer (>= min layers)",
         .readers = {Technique::steep, Technique::pom, Technique::relief, Technique::secant,
                     Technique::sphere_trace},
         .help = "layers at grazing angles",
         .axis = "layers",
         .slider = {float(shader::MAX_LAYERS), true, "%d"}},
        {.key = "iterations",
         .flag = "--iterations",
         .field = PARAMETER_FIELD(iterations, iterations),
         .min = 1.0,
         .max = double(shader::MAX_SLOPE_ITERATIONS),
         .at_least = nullptr,
         .expected = "an integer",
         .readers = {Technique::parallax_slope},
         .help = "tangent-plane iterations",
         .axis = "iterations",
         .slider = {float(shader::MAX_SLOPE_ITERATIONS), false, "%d"}},
        {.key = "refinement_steps",
         .flag = "--refinement-steps",
         .field = PARAMETER_FIELD(refinement_steps, refinement_steps),
         .min = 0.0,
         .max = double(shader::MAX_REFINEMENT_STEPS),
         .at_least = nullptr,
         .expected = "an integer",
         .readers = {Technique::relief, Technique::secant, Technique::sphere_trace},
         .help = "refinement steps on the last segment (binary search, secant iterations)",
         .axis = "refinements",
         .slider = {float(shader::MAX_REFINEMENT_STEPS), false, "%d"}},
        {.key = "silhouettes",
         .flag = "--silhouettes",
         .field = PARAMETER_FIELD(silhouettes, silhouettes),
         .min = 0.0,
         .max = 1.0,
         .at_least = nullptr,
         .expected = "0 (a flat shell) or 1 (a shell curved with the mesh)",
         .readers = {Technique::steep, Technique::pom, Technique::relief, Technique::secant,
                     Technique::sphere_trace, Technique::maxmip, Technique::cone,
                     Technique::relaxed_cone},
         .help = "1 marches in a shell curved with the mesh and discards the pixels whose ray "
                 "leaves it: silhouettes on curved meshes (0: the flat shell; "
                 "docs/techniques/silhouettes.md)",
         .axis = "silhouettes",
         .slider = {1.0f, false, "%d"}},
    };
    return rows;
}

#undef PARAMETER_FIELD

const std::vector<ParameterAxis>& axes() {
    static const std::vector<ParameterAxis> rows = {
        {.name = "layers",
         .values = "layer counts",
         .full_sweep = {8, 16, 32, 64},
         .quick_sweep = {8, 32}},
        {.name = "iterations",
         .values = "tangent-plane iterations",
         .full_sweep = {1, 2, 4, 8},
         .quick_sweep = {1, 4}},
        // Relief's bracket shrinks by 2^-N: 2, 5 and 8 steps leave 1/4, 1/32 and 1/256 of a
        // layer. 5 is the default (Bevy's) and the quick sweep's one value; the full sweep
        // brackets it with 2 and 8 only, since each value runs once per layer count (4 more
        // variants per technique each).
        {.name = "refinements",
         .values = "refinement steps",
         .full_sweep = {2, 8},
         .quick_sweep = {5}},
        // Both shells everywhere: on the plane they draw the same pixels (the curved shell's bend
        // is 0 there), on the curved meshes the pair is the silhouette's effect.
        {.name = "silhouettes",
         .values = "0 (flat shell) and 1 (curved shell)",
         .full_sweep = {0, 1},
         .quick_sweep = {0, 1},
         .is_switch = true},
    };
    return rows;
}

std::string joined(const std::vector<std::string>& items, std::string_view separator,
                   std::string_view last) {
    std::string text;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (i > 0) {
            text += i + 1 == items.size() ? last : separator;
        }
        text += items[i];
    }
    return text;
}

}  // namespace

std::span<const TechniqueParameter> technique_parameters() {
    return table();
}

std::span<const ParameterAxis> parameter_axes() {
    return axes();
}

const TechniqueParameter& technique_parameter(std::string_view key) {
    for (const TechniqueParameter& p : table()) {
        if (p.key == key) {
            return p;
        }
    }
    throw std::out_of_range("no technique parameter '" + std::string(key) + "'");
}

bool is_integer(const TechniqueParameter& p) {
    return std::holds_alternative<int SceneDescription::*>(p.field.scene);
}

double parameter_value(const TechniqueParameter& p, const SceneDescription& scene) {
    return std::visit([&](auto member) { return double(scene.*member); }, p.field.scene);
}

void set_parameter_value(const TechniqueParameter& p, SceneDescription& scene, double value) {
    std::visit(
        [&](auto member) {
            using T = std::remove_cvref_t<decltype(scene.*member)>;
            scene.*member = T(value);
        },
        p.field.scene);
}

double parameter_default(const TechniqueParameter& p) {
    return parameter_value(p, SceneDescription{});
}

bool reads(const TechniqueParameter& p, Technique technique) {
    return p.readers.empty() ||
           std::find(p.readers.begin(), p.readers.end(), technique) != p.readers.end();
}

std::string parameter_readers(const TechniqueParameter& p, std::string_view separator,
                              std::string_view last) {
    std::vector<std::string> names;
    for (const Technique t : p.readers) {
        names.push_back(technique_info(t).name);
    }
    return joined(names, separator, last);
}

std::string parameter_help(const TechniqueParameter& p) {
    return p.readers.empty() ? p.help : parameter_readers(p, ", ", ", ") + ": " + p.help;
}

const ParameterAxis& parameter_axis(std::string_view name) {
    for (const ParameterAxis& a : axes()) {
        if (a.name == name) {
            return a;
        }
    }
    throw std::out_of_range("no parameter axis '" + std::string(name) + "'");
}

std::vector<const TechniqueParameter*> axis_parameters(const ParameterAxis& axis) {
    std::vector<const TechniqueParameter*> rows;
    for (const TechniqueParameter& p : table()) {
        if (p.axis && p.axis == std::string_view(axis.name)) {
            rows.push_back(&p);
        }
    }
    return rows;
}

bool reads(const ParameterAxis& axis, Technique technique) {
    const std::vector<const TechniqueParameter*> rows = axis_parameters(axis);
    return std::any_of(rows.begin(), rows.end(),
                       [&](const TechniqueParameter* p) { return reads(*p, technique); });
}

std::string axis_readers(const ParameterAxis& axis, std::string_view separator,
                         std::string_view last) {
    std::vector<std::string> names;
    for (const TechniqueInfo& t : all_techniques()) {
        if (reads(axis, t.id)) {
            names.push_back(t.name);
        }
    }
    return joined(names, separator, last);
}

std::string axis_keys(const ParameterAxis& axis) {
    std::vector<std::string> keys;
    for (const TechniqueParameter* p : axis_parameters(axis)) {
        keys.push_back(p->key);
    }
    return joined(keys, ", ", " and ");
}

std::string axis_help(const ParameterAxis& axis) {
    std::vector<std::string> flags;
    for (const TechniqueParameter* p : axis_parameters(axis)) {
        flags.push_back(p->flag);
    }
    return std::string("Sets ") + (flags.size() == 2 ? "both " : "") + joined(flags, ", ", " and ");
}

std::pair<int, int> axis_range(const ParameterAxis& axis) {
    std::pair<int, int> range(INT_MIN, INT_MAX);
    for (const TechniqueParameter* p : axis_parameters(axis)) {
        range.first = std::max(range.first, int(p->min));
        range.second = std::min(range.second, int(p->max));
    }
    return range;
}

void set_axis_value(const ParameterAxis& axis, SceneDescription& scene, int value) {
    for (const TechniqueParameter* p : axis_parameters(axis)) {
        set_parameter_value(*p, scene, value);
    }
}

void copy_parameters(const SceneDescription& scene, shader::TechniqueParams& params) {
    for (const TechniqueParameter& p : table()) {
        // make_parameter_field gave the scene member and the TechniqueParams member one type.
        std::visit(
            [&](auto from) {
                using T = std::remove_cvref_t<decltype(scene.*from)>;
                params.*std::get<T shader::TechniqueParams::*>(p.field.shader) = scene.*from;
            },
            p.field.scene);
    }
}

}  // namespace parallax
