// `parallax bake relaxed-cone` and `render --technique relaxed-cone` from the command line: a
// relaxed cone map baked to a file renders on both backends at any depth; a cone map given as a
// relaxed one, or a damaged one, fails with one line naming the file, exit 1, and no output.
#include <filesystem>

#include <gtest/gtest.h>

#include "support/run_cli.hpp"

namespace parallax {
namespace {

using testing::CliResult;
using testing::run_cli;
using testing::TempDir;

class RelaxedConeCli : public ::testing::Test {
  protected:
    TempDir dir;
    std::filesystem::path cones = dir / "bricks.pxrcone";

    void SetUp() override {
        const CliResult r = run_cli("bake relaxed-cone --material-size 64 --out " + cones.string());
        ASSERT_EQ(r.exit_code, 0) << r.err;
        ASSERT_TRUE(std::filesystem::exists(cones));
        EXPECT_NE(r.out.find("relaxed-cone: bricks, 64 x 64 cells"), std::string::npos) << r.out;
    }

    CliResult render(const std::string& name, const std::string& args) {
        return run_cli("render --technique relaxed-cone --material-size 64 --size 64x36 --out " +
                       (dir / (name + ".png")).string() + " " + args);
    }
};

TEST_F(RelaxedConeCli, ABakedMapRendersOnBothBackendsAtAnyDepth) {
    for (const std::string backend : {"cpu", "gpu"}) {
        const CliResult r = render(
            backend, "--backend " + backend + " --mesh sphere " +
                         "--shadows --depth-scale 0.1 --relaxed-cone-table " + cones.string());
        EXPECT_EQ(r.exit_code, 0) << backend << ": " << r.err;
        const std::string sidecar = testing::read_text(dir / (backend + ".json"));
        EXPECT_NE(sidecar.find("\"relaxed_cone_map\""), std::string::npos) << backend;
        EXPECT_NE(sidecar.find("\"max_pyramid\""), std::string::npos) << backend;
    }
}

TEST_F(RelaxedConeCli, WrongOrDamagedMapsAreOneLineErrors) {
    const std::filesystem::path cone_map = dir / "bricks.pxcone";
    ASSERT_EQ(run_cli("bake cone --material-size 64 --out " + cone_map.string()).exit_code, 0);
    CliResult r = render("kind", "--relaxed-cone-table " + cone_map.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("is not a relaxed cone map file"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(cone_map.string()), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "kind.png"));
    std::filesystem::resize_file(cones, 100);
    r = render("cut", "--relaxed-cone-table " + cones.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "cut.png"));
}

}  // namespace
}  // namespace parallax
