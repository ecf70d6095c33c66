// `parallax render` writes the colour PNG, the AOV EXR and the sidecar, the sidecar describes
// the frame, and rendering from the sidecar reproduces the frame exactly. Plus the listing and
// help commands.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/image_io.hpp"
#include "core/techniques.hpp"
#include "support/run_cli.hpp"

namespace parallax {
namespace {

using testing::CliResult;
using testing::read_text;
using testing::run_cli;
using testing::TempDir;

TEST(RenderOutputs, PngExrAndSidecarDescribeTheFrame) {
    TempDir dir;
    const CliResult r = run_cli(
        "render --technique pom --mesh sphere --size 64x40 --camera 10,20,3 "
        "--material-size 64 --out " +
        (dir / "f.png").string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const ImageF color = load_image(dir / "f.png");
    EXPECT_EQ(color.width, 64);
    EXPECT_EQ(color.height, 40);
    int width = 0;
    int height = 0;
    const std::vector<ExrChannel> aovs = load_exr_channels(dir / "f.exr", width, height);
    EXPECT_EQ(width, 64);
    EXPECT_EQ(height, 40);
    std::vector<std::string> names;
    double covered = 0.0;
    for (const ExrChannel& c : aovs) {
        names.push_back(c.name);
        if (c.name == "mask") {
            for (const float m : c.values)
                covered += m;
        }
    }
    for (const char* name : {"u", "v", "depth", "mask", "fetches"}) {
        EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
    }
    const nlohmann::json sidecar = nlohmann::json::parse(read_text(dir / "f.json"));
    EXPECT_EQ(sidecar["technique"]["name"], "pom");
    EXPECT_EQ(sidecar["mesh"]["name"], "sphere");
    EXPECT_EQ(sidecar["image"]["width"], 64);
    EXPECT_EQ(sidecar["camera"]["view_matrix"].size(), 4u);
    EXPECT_EQ(sidecar["camera"]["projection_matrix"][3].size(), 4u);
    EXPECT_EQ(sidecar["scene"]["camera"]["pitch"], 20.0);
    EXPECT_EQ(sidecar["stats"]["covered_pixels"].get<double>(), covered);
    // POM at 8..32 layers: brick tops (D = 1) stop at the first fetch, mortar pixels march
    // several layers, and no pixel exceeds max_layers + 1.
    EXPECT_GT(sidecar["stats"]["mean_fetches_per_pixel"].get<double>(), 1.5);
    EXPECT_GE(sidecar["stats"]["max_fetches_per_pixel"].get<int>(), 5);
    EXPECT_LE(sidecar["stats"]["max_fetches_per_pixel"].get<int>(), 33);
    EXPECT_GT(covered, 0.2 * 64 * 40);  // the sphere fills a good part of the frame
}

TEST(RenderOutputs, SidecarReproducesTheFrame) {
    TempDir dir;
    ASSERT_EQ(run_cli("render --technique parallax-slope --mesh torus --size 48x32 "
                      "--material cobbles --material-size 64 --iterations 3 --out " +
                      (dir / "a.png").string())
                  .exit_code,
              0);
    const CliResult r = run_cli("render --scene " + (dir / "a.json").string() + " --out " +
                                (dir / "b.png").string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(read_text(dir / "a.png"), read_text(dir / "b.png"));  // same bytes
    const auto a = nlohmann::json::parse(read_text(dir / "a.json"));
    const auto b = nlohmann::json::parse(read_text(dir / "b.json"));
    EXPECT_EQ(a["scene"], b["scene"]);
}

// --height-lod reaches the frame (a grazing view, where level 0 and the footprint's level
// differ), is recorded in the sidecar and reproduced from it.
TEST(RenderOutputs, HeightLodIsRecordedAndReproduced) {
    TempDir dir;
    const std::string common =
        "render --technique pom --size 48x32 --camera 20,12,2.5 --material-size 64 --out ";
    ASSERT_EQ(run_cli(common + (dir / "level0.png").string()).exit_code, 0);  // the default
    const CliResult r = run_cli(common + (dir / "major.png").string() + " --height-lod major");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(read_text(dir / "level0.png"), read_text(dir / "major.png"));
    const auto sidecar = nlohmann::json::parse(read_text(dir / "major.json"));
    EXPECT_EQ(sidecar["scene"]["height_lod"], "major");
    ASSERT_EQ(run_cli("render --scene " + (dir / "major.json").string() + " --out " +
                      (dir / "again.png").string())
                  .exit_code,
              0);
    EXPECT_EQ(read_text(dir / "major.png"), read_text(dir / "again.png"));
}

TEST(Cli, TechniquesListsTheRegistry) {
    const CliResult r = run_cli("techniques");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const TechniqueInfo& t : all_techniques()) {
        EXPECT_NE(r.out.find(t.name), std::string::npos) << t.name;
        EXPECT_NE(r.out.find(t.paper), std::string::npos) << t.paper;
    }
}

TEST(Cli, HelpAndVersion) {
    for (const char* command : {"--help", "render --help", "gallery --help", "techniques --help"}) {
        const CliResult r = run_cli(command);
        EXPECT_EQ(r.exit_code, 0) << command << ": " << r.err;
        EXPECT_NE(r.out.find("--help"), std::string::npos) << command;
    }
    const CliResult v = run_cli("--version");
    EXPECT_EQ(v.exit_code, 0);
    EXPECT_NE(v.out.find(PARALLAX_VERSION), std::string::npos) << v.out;
    EXPECT_NE(run_cli("").exit_code, 0);  // a subcommand is required
}

TEST(Cli, GalleryWritesIndexReferencingImages) {
    TempDir dir;
    const auto out = dir / "g";
    const CliResult r = run_cli(
        "gallery --techniques none,pom --size 32x24 --material-size 32 --out-dir " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string html = read_text(out / "index.html");
    for (const char* image : {"none.png", "pom.png"}) {
        EXPECT_NE(html.find(image), std::string::npos) << image;
        EXPECT_TRUE(std::filesystem::exists(out / image)) << image;
    }
}

}  // namespace
}  // namespace parallax
