// `parallax bake horizon` and `render --shadows horizon` from the command line: a map baked to a
// file shadows a technique without a method of its own (bump) on both backends and is named in
// the sidecar; its flags and the method's are checked before any work (one-line errors, exit 1,
// no output left behind).
#include <filesystem>

#include <gtest/gtest.h>

#include "support/run_cli.hpp"

namespace parallax {
namespace {

using testing::CliResult;
using testing::run_cli;
using testing::TempDir;

class HorizonCli : public ::testing::Test {
  protected:
    TempDir dir;
    std::filesystem::path map = dir / "bricks.pxhorizon";

    void SetUp() override {
        const CliResult r =
            run_cli("bake horizon --material-size 64 --azimuths 8 --out " + map.string());
        ASSERT_EQ(r.exit_code, 0) << r.err;
        ASSERT_TRUE(std::filesystem::exists(map));
        EXPECT_NE(r.out.find("64 x 64 texels x 8 azimuths"), std::string::npos) << r.out;
    }

    CliResult render(const std::string& name, const std::string& args) {
        return run_cli("render --material-size 64 --size 64x36 --out " +
                       (dir / (name + ".png")).string() + " " + args);
    }
};

TEST_F(HorizonCli, AMapShadowsBumpOnBothBackends) {
    for (const std::string backend : {"cpu", "gpu"}) {
        const CliResult r =
            render(backend, "--technique bump --backend " + backend +
                                " --shadows horizon --horizon-table " + map.string());
        EXPECT_EQ(r.exit_code, 0) << backend << ": " << r.err;
        const std::string sidecar = testing::read_text(dir / (backend + ".json"));
        EXPECT_NE(sidecar.find("\"horizon_map\""), std::string::npos) << backend;
        EXPECT_NE(sidecar.find("\"shadow_method\": \"horizon\""), std::string::npos) << backend;
    }
}

TEST_F(HorizonCli, BadFlagsAndMethodsAreOneLineErrors) {
    CliResult r = run_cli("bake horizon --azimuths 6 --out " + (dir / "a.pxhorizon").string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("--azimuths: expected a multiple of 4 in [4, 32], got 6"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "a.pxhorizon"));
    // The map without the method that reads it, and the method with truth.
    r = render("unread", "--technique pom --horizon-table " + map.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("--horizon-table: only --shadows horizon reads this table"),
              std::string::npos)
        << r.err;
    r = render("truth", "--technique truth --shadows horizon");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("--shadows horizon: the horizon map shadows the techniques in shared "
                         "code, not truth"),
              std::string::npos)
        << r.err;
    // bump has no method of its own: --shadows without a value names the map.
    r = render("own", "--technique bump --shadows");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("--shadows horizon shadows any technique"), std::string::npos) << r.err;
    r = render("material", "--technique bump --material spikes --shadows horizon --horizon-table " +
                               map.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("was baked from material"), std::string::npos) << r.err;
    for (const std::string name : {"unread", "truth", "own", "material"}) {
        EXPECT_FALSE(std::filesystem::exists(dir / (name + ".png"))) << name;
    }
}

}  // namespace
}  // namespace parallax
