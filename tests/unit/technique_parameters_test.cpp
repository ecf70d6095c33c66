// The parameter table (core/technique_parameters.hpp): its rows are consistent, and what loops
// over it (the scene file both ways, validate(), technique_params()) gives what the
// hand-written code gave before: the same JSON keys and types, the same error messages, the
// same TechniqueParams fields (tests/eval/sweep_axes_test.cpp checks the sweep's axes).
// Values are compared exactly: they are copied, never computed.
#include <set>
#include <variant>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/scene.hpp"
#include "core/technique_parameters.hpp"

namespace parallax {
namespace {

using nlohmann::json;

// A valid value of every parameter, none of them its default: one more for an integer (so
// min_layers 9 stays below max_layers 33), a quarter of the way to the top for a float.
SceneDescription changed_parameters() {
    SceneDescription s;
    for (const TechniqueParameter& p : technique_parameters()) {
        const double d = parameter_default(p);
        set_parameter_value(p, s, is_integer(p) ? d + 1.0 : d + (p.max - d) / 4.0);
        EXPECT_NE(parameter_value(p, s), d) << p.key;
    }
    return s;
}

std::string error_of(const SceneDescription& s, const SceneOrigin& origin = {}) {
    try {
        validate(s, origin);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(TechniqueParameters, RowsAreConsistent) {
    std::set<std::string> keys, flags;
    for (const TechniqueParameter& p : technique_parameters()) {
        EXPECT_TRUE(keys.insert(p.key).second) << "key twice: " << p.key;
        EXPECT_TRUE(flags.insert(p.flag).second) << "flag twice: " << p.flag;
        EXPECT_LE(p.min, p.max) << p.key;
        EXPECT_GE(parameter_default(p), p.min) << p.key;
        EXPECT_LE(parameter_default(p), p.max) << p.key;
        EXPECT_LE(p.slider.max, p.max) << p.key;
        // validate() checks in table order: the bound must be checked first.
        if (p.at_least) {
            EXPECT_TRUE(keys.contains(p.at_least)) << p.key << " after " << p.at_least;
        }
        if (p.axis) {
            EXPECT_TRUE(is_integer(p)) << p.key << ": sweep axes take integers";
            EXPECT_NO_THROW(parameter_axis(p.axis)) << p.key;
        }
    }
    for (const ParameterAxis& axis : parameter_axes()) {
        EXPECT_FALSE(axis_parameters(axis).empty()) << axis.name;
    }
}

TEST(TechniqueParameters, ReadersAndAxesAreTheRegistryIds) {
    EXPECT_TRUE(reads(technique_parameter("depth_scale"), Technique::truth));  // everyone
    EXPECT_EQ(axis_readers(parameter_axis("layers"), ", ", " and "),
              "steep, pom, relief, secant and sphere-trace");
    EXPECT_EQ(axis_readers(parameter_axis("refinements"), ", ", " and "),
              "relief, secant and sphere-trace");
    EXPECT_EQ(axis_readers(parameter_axis("iterations"), ", ", " and "), "parallax-slope");
    EXPECT_EQ(axis_range(parameter_axis("layers")), std::make_pair(1, shader::MAX_LAYERS));
    EXPECT_EQ(parameter_help(technique_parameter("min_layers")),
              "steep, pom, relief, secant, sphere-trace: layers looking straight down");
    EXPECT_EQ(axis_help(parameter_axis("layers")), "Sets both --min-layers and --max-layers");
    SceneDescription s;
    set_axis_value(parameter_axis("layers"), s, 64);
    EXPECT_EQ(s.min_layers, 64);
    EXPECT_EQ(s.max_layers, 64);
}

// Integers stay JSON integers (a sidecar reads "min_layers": 8, not 8.0), floats keep their
// float value, and reading the JSON back gives every value.
TEST(TechniqueParameters, SceneJsonBothWays) {
    const SceneDescription s = changed_parameters();
    const json j = scene_to_json(s);
    const SceneDescription back = scene_from_json(j, SceneDescription{}, "test");
    for (const TechniqueParameter& p : technique_parameters()) {
        ASSERT_TRUE(j.contains(p.key)) << p.key;
        EXPECT_EQ(j.at(p.key).is_number_integer(), is_integer(p)) << p.key;
        EXPECT_EQ(parameter_value(p, back), parameter_value(p, s)) << p.key;
    }
    EXPECT_EQ(j.at("depth_scale").get<float>(), s.depth_scale);
    EXPECT_EQ(j.at("iterations").get<int>(), s.iterations);
}

TEST(TechniqueParameters, TechniqueParamsGetsEveryRow) {
    const SceneDescription s = changed_parameters();
    const shader::TechniqueParams p = technique_params(s);
    for (const TechniqueParameter& row : technique_parameters()) {
        std::visit([&](auto member) { EXPECT_EQ(double(p.*member), parameter_value(row, s)); },
                   row.field.shader);
    }
    EXPECT_EQ(p.min_layers, s.min_layers);  // and the field is the one of that name
}

// The messages of the hand-written checks, word for word: flag or file key, what was expected,
// the range (max_layers' lower end is min_layers) and the value as given.
TEST(TechniqueParameters, ValidationNamesTheFlagOrTheKey) {
    SceneDescription s;
    s.depth_scale = 11.0f;
    EXPECT_EQ(error_of(s), "--depth-scale: expected a depth (uv units) in [0, 10], got 11");
    s = SceneDescription{};
    s.max_layers = 4;
    EXPECT_EQ(error_of(s), "--max-layers: expected an integer (>= min layers) in [8, 256], got 4");
    s = SceneDescription{};
    s.iterations = 0;
    EXPECT_EQ(error_of(s), "--iterations: expected an integer in [1, 32], got 0");
    SceneOrigin origin;
    const SceneDescription from_file =
        scene_from_json(json::parse(R"({"min_layers":0})"), {}, "scene file 's.json'", &origin);
    EXPECT_EQ(error_of(from_file, origin),
              "scene file 's.json': key 'min_layers': expected an integer in [1, 256], got 0");
    for (const TechniqueParameter& p : technique_parameters()) {
        SceneDescription beyond;
        set_parameter_value(p, beyond, p.max + 1.0);
        EXPECT_EQ(error_of(beyond).rfind(std::string(p.flag) + ": expected ", 0), 0u)
            << error_of(beyond);
    }
}

}  // namespace
}  // namespace parallax
