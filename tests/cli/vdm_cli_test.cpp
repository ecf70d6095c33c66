// `parallax bake vdm` and `render --technique vdm` from the command line: a small table baked to
// a file renders; bad tables and flags fail with one line naming the file or flag, exit 1, and
// leave no output behind.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "support/run_cli.hpp"

namespace parallax {
namespace {

using testing::CliResult;
using testing::run_cli;
using testing::TempDir;

// Seconds to bake at this layout, so every test here can afford its own table.
const std::string kSmallTable =
    "--material-size 64 --table-size 32 --polar 4 --azimuths 8 --curvatures 4 --rank 8 "
    "--silhouette-rank 4";

class VdmCli : public ::testing::Test {
  protected:
    TempDir dir;
    std::filesystem::path table = dir / "bricks.vdm";

    void SetUp() override {
        const CliResult r = run_cli("bake vdm " + kSmallTable + " --out " + table.string());
        ASSERT_EQ(r.exit_code, 0) << r.err;
        ASSERT_TRUE(std::filesystem::exists(table));
    }

    // Renders into dir/<name>.png with the table; returns the result.
    CliResult render(const std::string& name, const std::string& args) {
        return run_cli("render --technique vdm --material-size 64 --size 64x36 --out " +
                       (dir / (name + ".png")).string() + " " + args);
    }

    bool outputs_exist(const std::string& name) {
        return std::filesystem::exists(dir / (name + ".png")) ||
               std::filesystem::exists(dir / (name + ".exr")) ||
               std::filesystem::exists(dir / (name + ".json"));
    }
};

TEST_F(VdmCli, ABakedTableRendersWithAndWithoutShadows) {
    for (const std::string mesh : {"plane", "sphere", "cylinder", "torus"}) {
        CliResult r = render(mesh, "--mesh " + mesh + " --vdm-table " + table.string());
        EXPECT_EQ(r.exit_code, 0) << mesh << ": " << r.err;
        r = render(mesh + "-shadows",
                   "--mesh " + mesh + " --shadows vdm --vdm-table " + table.string());
        EXPECT_EQ(r.exit_code, 0) << mesh << ": " << r.err;
        // The sidecar says which table made the frame.
        const std::string sidecar = testing::read_text(dir / (mesh + ".json"));
        EXPECT_NE(sidecar.find("\"vdm_table\""), std::string::npos) << mesh;
    }
}

TEST_F(VdmCli, ATruncatedTableIsAnErrorNamingTheFile) {
    const std::filesystem::path cut = dir / "cut.vdm";
    std::filesystem::copy_file(table, cut);
    std::filesystem::resize_file(cut, std::filesystem::file_size(table) / 2);
    const CliResult r = render("cut", "--vdm-table " + cut.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("cut.vdm"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
    EXPECT_FALSE(outputs_exist("cut"));
}

TEST_F(VdmCli, ATableOfAnotherMaterialOrDepthIsRefused) {
    CliResult r = render("other", "--material cobbles --vdm-table " + table.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("bricks.vdm"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("material"), std::string::npos) << r.err;
    EXPECT_FALSE(outputs_exist("other"));
    r = render("deeper", "--depth-scale 0.08 --vdm-table " + table.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("depth scale"), std::string::npos) << r.err;
    EXPECT_FALSE(outputs_exist("deeper"));
}

TEST_F(VdmCli, NotATableIsAnError) {
    const std::filesystem::path junk = dir / "junk.vdm";
    std::ofstream(junk) << "this is not a table, but long enough to hold a header of one......";
    const CliResult r = render("junk", "--vdm-table " + junk.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("junk.vdm"), std::string::npos) << r.err;
    EXPECT_FALSE(outputs_exist("junk"));
}

TEST_F(VdmCli, BadFlagsNameTheFlag) {
    struct Case {
        std::string command, flag;
    } cases[] = {
        {"render --technique pom --shadows vdm", "--shadows"},
        {"render --technique vdm --shadows rays", "--shadows"},
        {"render --technique vdm --shadows sometimes", "--shadows"},
        {"bake vdm --table-size 4", "--table-size"},
        {"bake vdm --curvatures 7", "--curvatures"},
        {"bake vdm --max-polar 95", "--max-polar"},
        {"bake vdm --rank 6", "--rank"},
        {"bake vdm --quantization float8", "--quantization"},
        {"bake vdm --refit-passes 33", "--refit-passes"},
        {"bake vdm --refit-passes -1", "--refit-passes"},
    };
    for (const Case& c : cases) {
        const CliResult r = run_cli(c.command + " --out " + (dir / "bad.vdm").string());
        EXPECT_EQ(r.exit_code, 1) << c.command;
        EXPECT_NE(r.err.find(c.flag), std::string::npos) << c.command << ": " << r.err;
        EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "bad.vdm"));
}

TEST_F(VdmCli, BakeNeverOverwritesWithoutForce) {
    const auto size = std::filesystem::file_size(table);
    const CliResult r = run_cli("bake vdm " + kSmallTable + " --out " + table.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
    EXPECT_EQ(std::filesystem::file_size(table), size);
}

}  // namespace
}  // namespace parallax
