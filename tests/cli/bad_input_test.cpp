// Bad input to the CLI: each case must give a clear one-line error on stderr that names the
// file or flag, exit non-zero, and leave no output file behind; inputs are never overwritten.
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

class BadInput : public ::testing::Test {
  protected:
    TempDir dir;
    std::string out() const { return (dir / "out.png").string(); }

    // Small valid inputs: a 16x16 RGB albedo and a 16x16 grey height.
    void SetUp() override {
        save_png(dir / "albedo.png", ImageF(16, 16, 3, 0.5f));
        save_png(dir / "height.png", ImageF(16, 16, 1, 0.5f));
        save_png(dir / "height8.png", ImageF(8, 8, 1, 0.5f));
    }

    // Runs `parallax render <args> --out out.png --size 32x16` expecting failure.
    CliResult fail(const std::string& args) {
        const CliResult r = run_cli("render " + args + " --size 32x16 --out " + out());
        EXPECT_NE(r.exit_code, 0) << "expected failure for: " << args;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1)
            << "expected a one-line error, got:\n"
            << r.err;
        EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));
        EXPECT_FALSE(std::filesystem::exists(dir / "out.exr"));
        EXPECT_FALSE(std::filesystem::exists(dir / "out.json"));
        return r;
    }

    std::size_t file_count() const {
        return std::distance(std::filesystem::directory_iterator(dir.path()),
                             std::filesystem::directory_iterator());
    }
};

TEST_F(BadInput, MissingMaterialFileNamesIt) {
    const CliResult r = fail("--material " + (dir / "nope.png").string());
    EXPECT_NE(r.err.find("nope.png"), std::string::npos) << r.err;
}

TEST_F(BadInput, CorruptPngNamesIt) {
    std::ofstream(dir / "garbage.png") << "this is not a png file at all";
    const CliResult r = fail("--material " + (dir / "garbage.png").string() + " --height-map " +
                             (dir / "height.png").string());
    EXPECT_NE(r.err.find("garbage.png"), std::string::npos) << r.err;
}

TEST_F(BadInput, TruncatedPngNamesIt) {
    const auto full = dir / "albedo.png";
    const auto cut = dir / "cut.png";
    std::filesystem::copy_file(full, cut);
    std::filesystem::resize_file(cut, std::filesystem::file_size(full) / 2);
    const CliResult r =
        fail("--material " + cut.string() + " --height-map " + (dir / "height.png").string());
    EXPECT_NE(r.err.find("cut.png"), std::string::npos) << r.err;
}

// Files of different sizes are enlarged to the larger (docs/materials.md; the values are
// material_test's): no error, and the sidecar names both files.
TEST_F(BadInput, AlbedoAndHeightOfDifferentSizesRender) {
    const CliResult r =
        run_cli("render --material " + (dir / "albedo.png").string() + " --height-map " +
                (dir / "height8.png").string() + " --size 32x16 --out " + out());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(testing::read_text(dir / "out.json").find("height8.png"), std::string::npos);
}

TEST_F(BadInput, ZeroSize) {
    const CliResult r = run_cli("render --size 0x720 --out " + out());
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find("--size"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));
}

TEST_F(BadInput, UnknownTechniqueListsValidNames) {
    const CliResult r = fail("--technique warp-drive");
    EXPECT_NE(r.err.find("warp-drive"), std::string::npos) << r.err;
    for (const char* name :
         {"none", "bump", "parallax-limited", "parallax-slope", "steep", "pom"}) {
        EXPECT_NE(r.err.find(name), std::string::npos) << name << " missing from: " << r.err;
    }
}

TEST_F(BadInput, MalformedNumbers) {
    EXPECT_NE(fail("--depth-scale abc").err.find("--depth-scale"), std::string::npos);
    EXPECT_NE(fail("--camera 30,abc,3").err.find("--camera"), std::string::npos);
    EXPECT_NE(fail("--min-layers 1.5").err.find("--min-layers"), std::string::npos);
    EXPECT_NE(fail("--light dir:1,2").err.find("--light"), std::string::npos);
    EXPECT_NE(fail("--depth-scale nan").err.find("--depth-scale"), std::string::npos);
}

TEST_F(BadInput, TruthSppOutsideOneToEight) {
    for (const char* value : {"0", "9", "-1", "2.5", "abc", "3x"}) {
        const CliResult r = fail(std::string("--technique truth --truth-spp ") + value);
        EXPECT_NE(
            r.err.find(std::string("--truth-spp: expected an integer in [1, 8], got ") + value),
            std::string::npos)
            << r.err;
    }
}

TEST_F(BadInput, OutputFolderMissing) {
    const auto missing = dir / "no" / "such" / "folder" / "out.png";
    const CliResult r = run_cli("render --size 32x16 --out " + missing.string());
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "no"));
}

TEST_F(BadInput, InputIsNeverOverwritten) {
    const auto albedo = dir / "rgba.png";
    save_png(albedo, ImageF(16, 16, 4, 0.25f));
    const auto before = std::filesystem::file_size(albedo);
    const auto count = file_count();
    const CliResult r =
        run_cli("render --size 32x16 --material " + albedo.string() + " --out " + albedo.string());
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find("input"), std::string::npos) << r.err;
    EXPECT_EQ(std::filesystem::file_size(albedo), before);
    EXPECT_EQ(file_count(), count);  // nothing new beside it either
}

TEST_F(BadInput, ScenefileWithWrongTypeNamesKey) {
    std::ofstream(dir / "scene.json") << R"({"camera": {"yaw": "thirty"}})";
    const CliResult r = fail("--scene " + (dir / "scene.json").string());
    EXPECT_NE(r.err.find("yaw"), std::string::npos) << r.err;
}

TEST_F(BadInput, UnknownHeightLodNamesFlagAndPolicies) {
    const CliResult r = fail("--height-lod fine");
    EXPECT_NE(r.err.find("--height-lod"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("'fine'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("level0, minor, step, major"), std::string::npos) << r.err;
    std::ofstream(dir / "scene.json") << R"({"height_lod": "fine"})";
    const CliResult f = fail("--scene " + (dir / "scene.json").string());
    EXPECT_NE(f.err.find("height_lod"), std::string::npos) << f.err;
}

TEST_F(BadInput, GoodInputWritesAllThreeFiles) {
    // The control case: the same invocation with valid inputs succeeds, so the failures above
    // are about their inputs and not the harness.
    const CliResult r =
        run_cli("render --size 32x16 --material " + (dir / "albedo.png").string() +
                " --height-map " + (dir / "height.png").string() + " --out " + out());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir / "out.png"));
    EXPECT_TRUE(std::filesystem::exists(dir / "out.exr"));
    EXPECT_TRUE(std::filesystem::exists(dir / "out.json"));
}

}  // namespace
}  // namespace parallax
