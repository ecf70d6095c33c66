// The one table of technique parameters (issue 10, item 5): every number a technique reads from
// the scene, with its names (scene JSON key, CLI flag, TechniqueParams field), range, readers,
// help and viewer slider. The scene file (both ways), validate(), technique_params(), the CLI's
// flags and help, the viewer's sliders, the GPU renderer's `u_params.*` uniforms and compare's
// sweep axes all loop over it, so they cannot drift apart, and a new parameter is one row here
// plus its member in SceneDescription (with its default) and its field in
// shaders/common/types.glsl (docs/shared_code.md, "Adding a parameter").
//
// Not in the table: TechniqueParams' lod and height_lod (set per pixel by the renderers) and
// height_lod_policy, which the scene's --height-lod choice fills in from its own table
// (core/height_lod.hpp); --shadows, a method choice checked against what a command renders.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/scene.hpp"

namespace parallax {

// Where a parameter's value lives: the SceneDescription member that the CLI and the scene file
// set, and the shader::TechniqueParams member it feeds (the table's PARAMETER_FIELD makes sure
// both have one type, and takes the GLSL name from the member itself).
struct ParameterField {
    std::variant<float SceneDescription::*, int SceneDescription::*> scene;
    std::variant<float shader::TechniqueParams::*, int shader::TechniqueParams::*> shader;
    const char* glsl_name;  // the TechniqueParams member's name: the GPU's u_params.<glsl_name>
};

// The viewer's slider (apps/parallax/view_panel.cpp) over [TechniqueParameter::min, max].
struct ParameterSlider {
    float max;  // the slider's top: the range's max, or less where larger values are rarely useful
    bool logarithmic;
    const char* format;  // ImGui's, e.g. "%.3f uv"
};

struct TechniqueParameter {
    const char* key;   // scene JSON key (and the sidecar's), e.g. "min_layers"
    const char* flag;  // CLI flag of render, gallery, bench and view, e.g. "--min-layers"
    ParameterField field;
    // The valid range (inclusive); `at_least`, when set, is the key of the parameter whose
    // value replaces `min` (max_layers >= min_layers).
    double min;
    double max;
    const char* at_least;
    const char* expected;            // validate()'s "expected <this> in [min, max]"
    std::vector<Technique> readers;  // the techniques that read it; empty: every technique
    const char* help;                // the flag's help, after parameter_help()'s readers
    const char* axis;                // its sweep axis (ParameterAxis::name), or nullptr
    ParameterSlider slider;
};

// One axis of compare's sweep: each value sets every parameter of the axis (integers only), and
// the sweep runs each technique that reads one of them once per value. Its name is compare's
// flag (--layers), the start of the results' parameter column ("layers=32") and, for an axis of
// several parameters, the CLI's flag that sets them all at once (render --layers).
struct ParameterAxis {
    const char* name;
    const char* values;  // compare --help: "layer counts"
    std::vector<int> full_sweep;
    std::vector<int> quick_sweep;
    // Values 0 (off: the technique as it is) and 1 (on): only "on" joins a variant's name
    // ("pom layers=32 silhouettes=1"), so the variants without it keep the names they had.
    bool is_switch = false;
};

std::span<const TechniqueParameter> technique_parameters();
std::span<const ParameterAxis> parameter_axes();
// The row with `key` (a programming error otherwise: std::out_of_range).
const TechniqueParameter& technique_parameter(std::string_view key);

bool is_integer(const TechniqueParameter& p);
double parameter_value(const TechniqueParameter& p, const SceneDescription& scene);
// Rounds towards zero for an integer parameter.
void set_parameter_value(const TechniqueParameter& p, SceneDescription& scene, double value);
// Its value in a default SceneDescription: SceneDescription's member initializer is the one
// home of a default.
double parameter_default(const TechniqueParameter& p);
bool reads(const TechniqueParameter& p, Technique technique);
// The techniques that read it (its readers), joined by `separator` and `last`; "" when every
// technique does.
std::string parameter_readers(const TechniqueParameter& p, std::string_view separator,
                              std::string_view last);
// "steep, pom: layers looking straight down": the help with the readers in front.
std::string parameter_help(const TechniqueParameter& p);

// The axis named `name` (a programming error otherwise: std::out_of_range).
const ParameterAxis& parameter_axis(std::string_view name);
// The rows whose `axis` is `axis`, in table order.
std::vector<const TechniqueParameter*> axis_parameters(const ParameterAxis& axis);
bool reads(const ParameterAxis& axis, Technique technique);
// The techniques that read the axis, joined by `separator` and `last` ("steep and pom").
std::string axis_readers(const ParameterAxis& axis, std::string_view separator,
                         std::string_view last);
// Its parameters' scene keys: "min_layers and max_layers".
std::string axis_keys(const ParameterAxis& axis);
// The help of the CLI's flag that sets all the axis's parameters at once: "Sets both
// --min-layers and --max-layers".
std::string axis_help(const ParameterAxis& axis);
// The values every parameter of the axis accepts: [largest min, smallest max].
std::pair<int, int> axis_range(const ParameterAxis& axis);
void set_axis_value(const ParameterAxis& axis, SceneDescription& scene, int value);

// Every row's value from `scene` into its TechniqueParams field.
void copy_parameters(const SceneDescription& scene, shader::TechniqueParams& params);

}  // namespace parallax
