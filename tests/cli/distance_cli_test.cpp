// `parallax bake distance` and `render --technique sphere-trace` from the command line: a volume
// baked to a file renders on both backends; bad flags and volumes fail with one line naming the
// flag or file, exit 1, and leave no output behind.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "support/run_cli.hpp"

namespace parallax {
namespace {

using testing::CliResult;
using testing::run_cli;
using testing::TempDir;

class DistanceCli : public ::testing::Test {
  protected:
    TempDir dir;
    std::filesystem::path volume = dir / "bricks.pxdist";

    void SetUp() override {
        const CliResult r =
            run_cli("bake distance --material-size 64 --slices 8 --out " + volume.string());
        ASSERT_EQ(r.exit_code, 0) << r.err;
        ASSERT_TRUE(std::filesystem::exists(volume));
        EXPECT_NE(r.out.find("64 x 64 x 8 voxels"), std::string::npos) << r.out;
    }

    CliResult render(const std::string& name, const std::string& args) {
        return run_cli("render --technique sphere-trace --material-size 64 --size 64x36 --out " +
                       (dir / (name + ".png")).string() + " " + args);
    }
};

TEST_F(DistanceCli, ABakedVolumeRendersOnBothBackends) {
    for (const std::string backend : {"cpu", "gpu"}) {
        const CliResult r = render(backend, "--backend " + backend + " --mesh sphere " +
                                                "--distance-table " + volume.string());
        EXPECT_EQ(r.exit_code, 0) << backend << ": " << r.err;
        const std::string sidecar = testing::read_text(dir / (backend + ".json"));
        EXPECT_NE(sidecar.find("\"distance_volume\""), std::string::npos) << backend;
    }
}

TEST_F(DistanceCli, BadFlagsAndVolumesAreOneLineErrors) {
    CliResult r =
        run_cli("bake distance --material-size 64 --slices 1 --out " + (dir / "s.pxdist").string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("--slices: expected 2 to 256, got 1"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "s.pxdist"));
    // Not overwritten without --force.
    r = run_cli("bake distance --material-size 64 --slices 8 --out " + volume.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find(volume.string()), std::string::npos) << r.err;
    // Another depth, another material.
    r = render("depth", "--depth-scale 0.1 --distance-table " + volume.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("was baked for depth scale 0.05"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "depth.png"));
    r = render("material", "--material spikes --distance-table " + volume.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("was baked from material"), std::string::npos) << r.err;
    // A damaged file.
    std::filesystem::resize_file(volume, 100);
    r = render("cut", "--distance-table " + volume.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "cut.png"));
    // A table for a technique that does not read it.
    r = run_cli("render --technique pom --material-size 64 --size 64x36 --out " +
                (dir / "pom.png").string() + " --distance-table " + volume.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("--distance-table"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace parallax
