// `parallax bake maxmip` and `render --technique maxmip` from the command line: a pyramid baked
// to a file renders on both backends at any depth; bad pyramids fail with one line naming the
// file, exit 1, and leave no output behind.
#include <filesystem>

#include <gtest/gtest.h>

#include "support/run_cli.hpp"

namespace parallax {
namespace {

using testing::CliResult;
using testing::run_cli;
using testing::TempDir;

class MaxmipCli : public ::testing::Test {
  protected:
    TempDir dir;
    std::filesystem::path pyramid = dir / "bricks.pxmaxmip";

    void SetUp() override {
        const CliResult r = run_cli("bake maxmip --material-size 64 --out " + pyramid.string());
        ASSERT_EQ(r.exit_code, 0) << r.err;
        ASSERT_TRUE(std::filesystem::exists(pyramid));
        EXPECT_NE(r.out.find("64 x 64 cells, 7 levels"), std::string::npos) << r.out;
    }

    CliResult render(const std::string& name, const std::string& args) {
        return run_cli("render --technique maxmip --material-size 64 --size 64x36 --out " +
                       (dir / (name + ".png")).string() + " " + args);
    }
};

// One pyramid serves every depth scale (it holds heights, not distances).
TEST_F(MaxmipCli, ABakedPyramidRendersOnBothBackendsAtAnyDepth) {
    for (const std::string backend : {"cpu", "gpu"}) {
        const CliResult r =
            render(backend, "--backend " + backend + " --mesh sphere " +
                                "--shadows --depth-scale 0.1 --maxmip-table " + pyramid.string());
        EXPECT_EQ(r.exit_code, 0) << backend << ": " << r.err;
        const std::string sidecar = testing::read_text(dir / (backend + ".json"));
        EXPECT_NE(sidecar.find("\"max_pyramid\""), std::string::npos) << backend;
    }
}

TEST_F(MaxmipCli, BadPyramidsAreOneLineErrors) {
    // Not overwritten without --force; the bake has no --depth-scale.
    CliResult r = run_cli("bake maxmip --material-size 64 --out " + pyramid.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find(pyramid.string()), std::string::npos) << r.err;
    r = run_cli("bake maxmip --depth-scale 0.1 --out " + (dir / "d.pxmaxmip").string());
    EXPECT_NE(r.exit_code, 0);
    EXPECT_FALSE(std::filesystem::exists(dir / "d.pxmaxmip"));
    r = render("material", "--material spikes --maxmip-table " + pyramid.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("was baked from material"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "material.png"));
    std::filesystem::resize_file(pyramid, 100);
    r = render("cut", "--maxmip-table " + pyramid.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "cut.png"));
}

}  // namespace
}  // namespace parallax
