// compare's sweep axes from the parameter table (core/technique_parameters.hpp): which
// techniques each applies to, the flag its errors name, and the variants' parameter strings,
// which results.csv's parameter column and the image names are made of and so must stay as
// they were before the table.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "eval/sweep.hpp"

namespace parallax {
namespace {

std::vector<std::string> variant_names(const SweepSpec& spec) {
    std::vector<std::string> names;
    for (const SweepVariant& v : sweep_variants(spec)) {
        names.push_back(variant_name(technique_info(v.technique).name, v.parameter));
    }
    return names;
}

// docs/compare.md: the quick sweep's own-method variants are the 50 of before the horizon map; a
// technique that reads two axes gets one variant per combination of their values, a switch axis
// (silhouettes) names only its "on", and a technique with a shadow method gets its shadows
// variant once more with each switch on. With the horizon map's method (both presets measure
// it) every technique gets "<technique> shadows horizon" after its own: 64 variants.
TEST(SweepAxes, QuickSweepVariantsAreUnchanged) {
    SweepSpec own = quick_sweep();
    own.shadow_methods = {ShadowMethod::own};
    const std::vector<std::string> names = variant_names(own);
    const std::vector<std::string> expected = {"none",
                                               "bump",
                                               "parallax",
                                               "parallax-limited",
                                               "parallax-slope iterations=1",
                                               "parallax-slope iterations=4",
                                               "steep layers=8",
                                               "steep layers=8 silhouettes=1",
                                               "steep layers=32",
                                               "steep layers=32 silhouettes=1",
                                               "steep shadows",
                                               "steep shadows silhouettes=1",
                                               "pom layers=8",
                                               "pom layers=8 silhouettes=1",
                                               "pom layers=32",
                                               "pom layers=32 silhouettes=1",
                                               "pom shadows",
                                               "pom shadows silhouettes=1",
                                               "relief layers=8 refinements=5",
                                               "relief layers=8 refinements=5 silhouettes=1",
                                               "relief layers=32 refinements=5",
                                               "relief layers=32 refinements=5 silhouettes=1",
                                               "relief shadows",
                                               "relief shadows silhouettes=1",
                                               "secant layers=8 refinements=5",
                                               "secant layers=8 refinements=5 silhouettes=1",
                                               "secant layers=32 refinements=5",
                                               "secant layers=32 refinements=5 silhouettes=1",
                                               "secant shadows",
                                               "secant shadows silhouettes=1",
                                               "sphere-trace layers=8 refinements=5",
                                               "sphere-trace layers=8 refinements=5 silhouettes=1",
                                               "sphere-trace layers=32 refinements=5",
                                               "sphere-trace layers=32 refinements=5 silhouettes=1",
                                               "sphere-trace shadows",
                                               "sphere-trace shadows silhouettes=1",
                                               "maxmip",
                                               "maxmip silhouettes=1",
                                               "maxmip shadows",
                                               "maxmip shadows silhouettes=1",
                                               "cone",
                                               "cone silhouettes=1",
                                               "cone shadows",
                                               "cone shadows silhouettes=1",
                                               "relaxed-cone",
                                               "relaxed-cone silhouettes=1",
                                               "relaxed-cone shadows",
                                               "relaxed-cone shadows silhouettes=1",
                                               "vdm",
                                               "vdm shadows"};
    EXPECT_EQ(names, expected);
    std::vector<std::string> with_horizon;
    for (std::size_t i = 0; i < expected.size(); ++i) {
        with_horizon.push_back(expected[i]);
        const std::string technique = expected[i].substr(0, expected[i].find(' '));
        const bool last = i + 1 == expected.size() ||
                          expected[i + 1].substr(0, expected[i + 1].find(' ')) != technique;
        if (last) {
            with_horizon.push_back(technique + " shadows horizon");
        }
    }
    EXPECT_EQ(with_horizon.size(), 64u);
    EXPECT_EQ(variant_names(quick_sweep()), with_horizon);
}

// With several height LOD policies each joins the axis value in the parameter string (as
// report_test's CSV rows expect); a technique that reads no axis gets one variant per policy.
TEST(SweepAxes, HeightLodPoliciesJoinTheAxisValue) {
    SweepSpec s = quick_sweep();
    s.techniques = {Technique::pom, Technique::parallax};
    s.axis_values["layers"] = {16};
    s.axis_values["silhouettes"] = {0};
    s.height_lods = {HeightLod::level0, HeightLod::step};
    std::vector<std::string> parameters;
    for (const SweepVariant& v : sweep_variants(s)) {
        parameters.push_back(v.parameter);
    }
    // pom's own shadow test is one more variant, at the first policy, and each technique's
    // horizon map shadows one more (at the default policy).
    EXPECT_EQ(parameters, (std::vector<std::string>{"layers=16 lod=level0", "layers=16 lod=step",
                                                    "shadows", "shadows horizon", "lod=level0",
                                                    "lod=step", "shadows horizon"}));
}

TEST(SweepAxes, ErrorsNameTheFlag) {
    SweepSpec s = quick_sweep();
    s.axis_values["layers"] = {};
    try {
        validate(s);
        ADD_FAILURE() << "an empty --layers with steep, pom, relief and secant in the sweep";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(),
                     "--layers: the sweep needs at least one value for steep, pom, relief, secant "
                     "and sphere-trace");
    }
    s = quick_sweep();
    s.axis_values["iterations"] = {0};
    try {
        validate(s);
        ADD_FAILURE() << "--iterations 0";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "--iterations: expected integers in [1, 32], got 0");
    }
}

}  // namespace
}  // namespace parallax
