// One validation for a scene, whichever way it arrives (issue 15, items 7-11): every bad value
// in a scene file or a flag is a one-line error naming the key (and the file) or the flag, the
// value and the range, exits non-zero and writes nothing; every flag has its effect or is an
// error.
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/image_io.hpp"
#include "support/run_cli.hpp"

namespace parallax {
namespace {

using testing::CliResult;
using testing::run_cli;
using testing::TempDir;

class SceneValidation : public ::testing::Test {
  protected:
    TempDir dir;

    std::string scene(const std::string& json) {
        std::ofstream(dir / "s.json") << json;
        return (dir / "s.json").string();
    }

    // `parallax <command> <args>` must fail with one line containing every `expected` text,
    // leaving the folder as it was (nothing but the scene file and what the test put there).
    void refuse(const std::string& command, const std::string& args,
                std::initializer_list<std::string> expected) {
        const auto before = file_count();
        const CliResult r = run_cli(command + " " + args);
        EXPECT_NE(r.exit_code, 0) << args;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ":\n" << r.err;
        for (const std::string& text : expected) {
            EXPECT_NE(r.err.find(text), std::string::npos) << args << ": '" << text << "' in\n"
                                                           << r.err;
        }
        EXPECT_EQ(file_count(), before) << args << " wrote something";
    }
    void refuse_render(const std::string& args, std::initializer_list<std::string> expected) {
        refuse("render", args + " --size 32x16 --out " + (dir / "o.png").string(), expected);
    }
    void refuse_scene(const std::string& json, std::initializer_list<std::string> expected) {
        refuse_render("--scene " + scene(json), expected);
    }

    std::ptrdiff_t file_count() const {
        return std::distance(std::filesystem::directory_iterator(dir.path()),
                             std::filesystem::directory_iterator());
    }
};

// Item 7: these rendered an empty image and wrote `null` matrices into the sidecar.
TEST_F(SceneValidation, CameraOutOfRangeInSceneFileNamesKeyAndFile) {
    for (const char* d : {"0", "-1", "1e30"}) {
        refuse_scene(std::string(R"({"camera":{"distance":)") + d + "}}",
                     {"s.json", "'camera.distance'", "[0.1, 90]"});
    }
    for (const char* f : {"0", "180", "-5"}) {
        refuse_scene(std::string(R"({"camera":{"fov_y":)") + f + "}}",
                     {"'camera.fov_y'", "[1, 179]"});
    }
    refuse_scene(R"({"camera":{"pitch":720}})", {"'camera.pitch'", "[-90, 90]", "720"});
}

// Item 7: a distance of 1e30 or 1e-30 passed the flag's `> 0` check.
TEST_F(SceneValidation, CameraFlagDistanceHasARange) {
    refuse_render("--camera 30,35,1e30", {"--camera", "[0.1, 90]", "1e+30"});
    refuse_render("--camera 30,35,1e-30", {"--camera", "[0.1, 90]", "1e-30"});
}

// Item 8: 1e20 was undefined behaviour (read as -2147483648), 3000000000 wrapped, 320.5 was
// truncated.
TEST_F(SceneValidation, SceneFileIntegersAreCheckedIntegers) {
    refuse_scene(R"({"min_layers":1e20})", {"'min_layers'", "integer range", "1e+20"});
    refuse_scene(R"({"min_layers":3000000000})", {"'min_layers'", "3000000000"});
    refuse_scene(R"({"min_layers":320.5})", {"'min_layers'", "must be an integer", "320.5"});
    refuse_scene(R"({"size":[32.5,16]})", {"'size'", "must be an integer"});
    refuse_scene(R"({"max_layers":"many"})", {"'max_layers'", "wrong type"});
}

// Item 9: the zero light vector was inversesqrt(0) in the shaders; negative or infinite
// colours, a height map without albedo and a uv tiling of 1e-30 passed.
TEST_F(SceneValidation, LightMaterialAndTilingAreChecked) {
    refuse_scene(R"({"light":{"vector":[0,0,0]}})", {"'light.vector'", "nonzero direction"});
    refuse_scene(R"({"light":{"color":[-1,0,0]}})", {"'light.color'", "[0, 1000]"});
    refuse_scene(R"({"light":{"color":[1e39,1,1]}})", {"'light.color'", "range of a float"});
    refuse_scene(R"({"material":{"height":"h.png"}})", {"'material.height'", "albedo"});
    refuse_render("--uv-tiling 1e-30", {"--uv-tiling", "[0.001, 1000]"});
    // A disk light: an angular radius in [0, 30] degrees, and only for a directional light.
    refuse_scene(R"({"light":{"angular_radius":45}})", {"'light.angular_radius'", "[0, 30]"});
    refuse_render("--light-radius -1", {"--light-radius", "[0, 30]"});
    refuse_render("--light point:0,2,0 --light-radius 2", {"--light-radius", "point light"});
}

// Item 10: 16384x16384 (~22 GB) was accepted on a 24 GB machine. The budget is set here, so
// the test does not depend on the machine's memory.
TEST_F(SceneValidation, SizeBeyondTheMemoryBudgetIsRefused) {
    setenv("PARALLAX_MEMORY_BUDGET_MB", "1024", 1);
    const std::string out = " --out " + (dir / "o.png").string();
    refuse("render", "--size 16384x16384" + out, {"--size", "16384x16384", "25.8 GB", "1.1 GB"});
    refuse("render", "--scene " + scene(R"({"size":[8192,8192]})") + out,
           {"'size'", "8192x8192", "6.4 GB"});
    unsetenv("PARALLAX_MEMORY_BUDGET_MB");
}

// Item 11: flags that were accepted and ignored.
TEST_F(SceneValidation, FlagsWithoutEffectAreErrors) {
    save_png(dir / "t.vdm", ImageF(2, 2, 1, 0.0f));  // any existing file: refused before reading
    refuse_render("--technique pom --vdm-table " + (dir / "t.vdm").string(),
                  {"--vdm-table", "pom"});
    refuse_render("--aov " + (dir / "a.exr").string() + " --no-aov", {"--no-aov", "--aov"});
    refuse_render("--technique parallax --shadows", {"--shadows", "parallax"});
    refuse_scene(R"({"technique":"parallax","shadows":true})", {"'shadows'", "parallax"});
    const std::string gallery_dir = " --size 32x16 --out-dir " + (dir / "g").string();
    refuse("gallery", "--techniques pom,pom" + gallery_dir, {"--techniques", "'pom'", "twice"});
    refuse("gallery", "--techniques parallax,bump --shadows" + gallery_dir, {"--shadows"});
    refuse("bench", "--backend cpu --frames 1 --techniques none,none --sizes 32x16",
           {"--techniques", "twice"});
    refuse("bench", "--backend cpu --frames 1 --techniques none --sizes 32x16,32x16",
           {"--sizes", "'32x16'", "twice"});
}

// --shadows keeps its effect where a technique has a method: truth's shadow rays.
TEST_F(SceneValidation, ShadowsStillWorkForTruth) {
    const CliResult r = run_cli(
        "render --technique truth --shadows --material-size 16 --size "
        "32x16 -q --out " +
        (dir / "o.png").string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(testing::read_text(dir / "o.json").find("\"shadows\": true"), std::string::npos);
}

// A valid frame's sidecar reads back as a scene (it has no `null` in it).
TEST_F(SceneValidation, SidecarReadsBack) {
    const std::string out = (dir / "o.png").string();
    ASSERT_EQ(run_cli("render --size 32x16 -q --camera 10,89,0.1 --out " + out).exit_code, 0);
    const std::string sidecar = testing::read_text(dir / "o.json");
    EXPECT_EQ(sidecar.find("null"), std::string::npos) << sidecar;
    const CliResult again = run_cli("render --scene " + (dir / "o.json").string() + " -q --out " +
                                    (dir / "p.png").string());
    EXPECT_EQ(again.exit_code, 0) << again.err;
}

}  // namespace
}  // namespace parallax
