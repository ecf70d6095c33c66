// The user's own texture sets through the CLI (issue 14, item 2): gallery on several materials,
// the height's channel chosen by name, a height remap (midlevel and scale), and a tiling that
// differs per axis. The files are the built-in cobbles as `material export` writes them, so a
// render from them must draw the built-in's picture. Faults are one-line errors, exit 1.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/image_io.hpp"
#include "support/run_cli.hpp"
#include "support/text_file.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::run_cli;
using testing::TempDir;

class OwnTextureSets : public ::testing::Test {
  protected:
    TempDir dir;
    fs::path set = dir / "set";
    const std::string view = " --size 64x36 --camera 30,25,3.2 ";

    void SetUp() override {
        const CliResult r = run_cli(
            "material export --material cobbles --material-size 32 --out-dir " + set.string());
        ASSERT_EQ(r.exit_code, 0) << r.err;
    }

    // The u and v AOV planes of a render's EXR.
    static std::vector<float> uv_of(const fs::path& exr) {
        int width = 0, height = 0;
        std::vector<float> uv;
        for (const ExrChannel& c : load_exr_channels(exr, width, height)) {
            if (c.name == "u" || c.name == "v") {
                uv.insert(uv.end(), c.values.begin(), c.values.end());
            }
        }
        return uv;
    }
};

TEST_F(OwnTextureSets, GalleryRendersEachMaterialInTurn) {
    const fs::path out = dir / "gallery";
    const CliResult r = run_cli(
        "gallery --techniques none,pom --material grates --material-size 32 "
        "--material " +
        (set / "cobbles-albedo.png").string() + " --height-map " +
        (set / "cobbles-height.png").string() + view + " --out-dir " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const std::string stem :
         {"grates-none", "grates-pom", "cobbles-albedo-none", "cobbles-albedo-pom"}) {
        for (const char* extension : {".png", ".exr", ".json"}) {
            EXPECT_TRUE(fs::exists(out / (stem + extension))) << stem << extension;
        }
    }
    EXPECT_FALSE(fs::exists(out / "pom.png")) << "one material's names are for one material";
    const std::string html = testing::read_text(out / "index.html");
    EXPECT_NE(html.find("<h2>grates</h2>"), std::string::npos);
    EXPECT_NE(html.find("<h2>cobbles-albedo</h2>"), std::string::npos);
    // --material-size sized the built-in; the file's sidecar names its own height map.
    EXPECT_NE(testing::read_text(out / "grates-pom.json").find("\"builtin_size\": 32"),
              std::string::npos);
    EXPECT_NE(testing::read_text(out / "cobbles-albedo-pom.json").find("cobbles-height.png"),
              std::string::npos);
}

TEST_F(OwnTextureSets, SeveralMaterialsOnlyWhereTheyAreRendered) {
    const CliResult r =
        run_cli("render --material grates --material spikes --out " + (dir / "r.png").string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("--material: given 2 times; expected one (gallery and compare take "
                         "several)"),
              std::string::npos)
        << r.err;
    const CliResult twice =
        run_cli("gallery --material grates --material grates --out-dir " + (dir / "g").string());
    EXPECT_EQ(twice.exit_code, 1);
    EXPECT_NE(twice.err.find("two materials are named 'grates'"), std::string::npos) << twice.err;
    EXPECT_FALSE(fs::exists(dir / "g"));
}

// cobbles.exr's height, remapped as a displacement map around mid-grey would store it (v = 0.5 +
// (D - 1) / 4) into a channel named "height": --height-channel height --height-midlevel 0.5
// --height-scale 4 reads D back (to float rounding: 2^-23 of a unit), so the picture is the
// built-in's: uv within 1e-4 texel of 32 on every pixel (a hit moves by the height's rounding
// over the view's slope, far below that).
TEST_F(OwnTextureSets, HeightChannelAndRemapReadADisplacementMap) {
    int width = 0, height = 0;
    std::vector<ExrChannel> channels = load_exr_channels(set / "cobbles.exr", width, height);
    for (ExrChannel& c : channels) {
        if (c.name == "A") {
            c.name = "height";
            for (float& d : c.values) {
                d = 0.5f + (d - 1.0f) / 4.0f;
            }
        }
    }
    save_exr(dir / "displacement.exr", width, height, channels);
    const std::string pom = "render --technique pom" + view;
    ASSERT_EQ(run_cli(pom + "--material cobbles --material-size 32 --out " +
                      (dir / "builtin.png").string())
                  .exit_code,
              0);
    const CliResult r = run_cli(pom + "--material " + (dir / "displacement.exr").string() +
                                " --height-channel height --height-midlevel 0.5 --height-scale 4 "
                                "--out " +
                                (dir / "remapped.png").string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<float> a = uv_of(dir / "builtin.exr");
    const std::vector<float> b = uv_of(dir / "remapped.exr");
    ASSERT_EQ(a.size(), b.size());
    float worst = 0.0f;
    for (std::size_t i = 0; i < a.size(); ++i) {
        worst = std::max(worst, std::fabs(a[i] - b[i]) * 32.0f);
    }
    EXPECT_LT(worst, 1e-4f);

    // Without the remap the file's values rise above the surface: the error names the fit.
    const CliResult high =
        run_cli(pom + "--material " + (dir / "displacement.exr").string() +
                " --height-channel height --height-midlevel 0.4 --out " + (dir / "x.png").string());
    EXPECT_EQ(high.exit_code, 1);
    EXPECT_NE(high.err.find("--height-midlevel 0.4 --height-scale 1 puts at D ="),
              std::string::npos)
        << high.err;
    EXPECT_NE(high.err.find("which fit with --height-midlevel"), std::string::npos) << high.err;
    EXPECT_FALSE(fs::exists(dir / "x.png"));
    // A built-in material has no file to remap.
    const CliResult builtin =
        run_cli(pom + "--material bricks --height-scale 2 --out " + (dir / "y.png").string());
    EXPECT_EQ(builtin.exit_code, 1);
    EXPECT_NE(builtin.err.find("--height-scale: expected the default 1 with a built-in material"),
              std::string::npos)
        << builtin.err;
}

TEST_F(OwnTextureSets, TilingPerAxisIsRecordedAndChecked) {
    const CliResult r = run_cli("render --technique pom --material cobbles --material-size 32" +
                                view + "--uv-tiling 1,2 --out " + (dir / "t.png").string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string sidecar = testing::read_text(dir / "t.json");
    EXPECT_NE(sidecar.find("\"uv_tiling\": [\n      1.0,\n      2.0\n    ]"), std::string::npos)
        << sidecar.substr(0, 2000);
    // The sidecar renders the same scene again.
    const CliResult again = run_cli("render --scene " + (dir / "t.json").string() + " --out " +
                                    (dir / "u.png").string());
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_EQ(uv_of(dir / "t.exr"), uv_of(dir / "u.exr"));
    for (const std::string bad : {"1,2,3", "1,", "0,1", "x"}) {
        const CliResult e =
            run_cli("render --uv-tiling " + bad + " --out " + (dir / "b.png").string());
        EXPECT_EQ(e.exit_code, 1) << bad;
        EXPECT_NE(e.err.find("--uv-tiling"), std::string::npos) << bad << ": " << e.err;
    }
}

// --normal-map FILE belongs to the --material before it, as a height map does; its y convention
// is recorded; given where nothing reads it, it is an error (tests/render/normal_map_test.cpp
// measures what it does to the picture).
TEST_F(OwnTextureSets, NormalMapFlags) {
    ImageF flat(4, 4, 3, 0.5f);
    for (int i = 0; i < 16; ++i) {
        flat.samples[std::size_t(i) * 3 + 2] = 1.0f;  // (0, 0, 1)
    }
    save_png(dir / "flat.png", flat);
    const std::string normal = (dir / "flat.png").string();
    const CliResult r = run_cli("render --technique pom" + view + "--material " +
                                (set / "cobbles.exr").string() + " --normal-map " + normal +
                                " --normal-map-y down --out " + (dir / "n.png").string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string sidecar = testing::read_text(dir / "n.json");
    EXPECT_NE(sidecar.find("flat.png"), std::string::npos);
    EXPECT_NE(sidecar.find("\"normal_map_y\": \"down\""), std::string::npos);
    // Two materials, the map after the second: only it has one.
    const fs::path out = dir / "g";
    const CliResult g = run_cli("gallery --techniques bump" + view + "--material " +
                                (set / "cobbles.exr").string() + " --material " +
                                (set / "cobbles-albedo.png").string() + " --height-map " +
                                (set / "cobbles-height.png").string() + " --normal-map " + normal +
                                " --out-dir " + out.string());
    ASSERT_EQ(g.exit_code, 0) << g.err;
    EXPECT_EQ(testing::read_text(out / "cobbles-bump.json").find("flat.png"), std::string::npos);
    EXPECT_NE(testing::read_text(out / "cobbles-albedo-bump.json").find("flat.png"),
              std::string::npos);
    const std::vector<std::pair<std::string, std::string>> faults = {
        {"--material bricks --normal-map " + normal, "needs --material FILE"},
        {"--normal-map " + normal + " --material " + (set / "cobbles.exr").string(),
         "expected it right after the --material FILE it belongs to"},
        {"--material " + (set / "cobbles.exr").string() + " --normal-map-y down",
         "--normal-map-y: expected a normal map to read"},
        {"--material " + (set / "cobbles.exr").string() + " --normal-map " + normal +
             " --normal-map-y left",
         "--normal-map-y: expected up (OpenGL's convention) or down (DirectX's)"}};
    for (const auto& [flags, message] : faults) {
        const CliResult e = run_cli("render " + flags + " --out " + (dir / "e.png").string());
        EXPECT_EQ(e.exit_code, 1) << flags;
        EXPECT_NE(e.err.find(message), std::string::npos) << flags << ": " << e.err;
    }
    EXPECT_FALSE(fs::exists(dir / "e.png"));
}

}  // namespace
}  // namespace parallax
