// Every command line the parser refuses is bad usage in parallax's own words: one line starting
// `parallax: error:` that names the command whose --help answers, exit status 1 (as for a bad
// flag value), nothing on stdout; an unknown or missing command lists the commands; no flag is
// accepted and ignored, a technique parameter's flag included. --help and --version still exit
// 0. `./run parallax` runs in the caller's folder.
#include <filesystem>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/technique_parameters.hpp"
#include "support/run_cli.hpp"

namespace parallax {
namespace {

using testing::CliResult;
using testing::run_cli;
using testing::TempDir;

// Each command, and what it requires besides (so that the unknown flag is what is refused).
const std::vector<std::pair<std::string, std::string>> kCommands = {
    {"render", ""},
    {"gallery", ""},
    {"compare", ""},
    {"techniques", ""},
    {"view", ""},
    {"bench", ""},
    {"bake cone", ""},
    {"material export", "--out-dir unused"},
    {"mesh export", "--out unused.obj"},
    {"export", "--out unused.glsl"}};

// One line, parallax's prefix, the given part, exit status 1.
void expect_usage_error(const std::string& arguments, const std::string& part) {
    const CliResult r = run_cli(arguments);
    EXPECT_EQ(r.exit_code, 1) << arguments << ": " << r.err;
    EXPECT_EQ(r.err.rfind("parallax: error: ", 0), 0u) << arguments << ": " << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << arguments << ": " << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << arguments << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << arguments << ": " << r.out;
}

TEST(UsageErrors, AnUnknownFlagNamesTheCommandsHelp) {
    for (const auto& [command, required] : kCommands) {
        expect_usage_error(command + " " + required + " --no-such-flag",
                           "--no-such-flag (see parallax " + command + " --help)");
    }
}

TEST(UsageErrors, AFlagWithoutItsValueOrOfTheWrongTypeIsBadUsage) {
    expect_usage_error("render --size", "--size");
    expect_usage_error("render --technique", "(see parallax render --help)");
    expect_usage_error("bench --frames many", "many");
    expect_usage_error("compare --elevations", "(see parallax compare --help)");
}

// bench times every size of --sizes and view draws at its window's size: neither takes --size
// (issue 14: bench accepted it and ignored it).
// --depth-map reads a file's heights as depths and --material-size sizes a built-in material:
// each for the other kind of material is an error, not ignored.
TEST(UsageErrors, NoFlagIsAcceptedAndIgnored) {
    expect_usage_error("bench --size 64x36", "--size (see parallax bench --help)");
    expect_usage_error("view --size 64x36", "--size (see parallax view --help)");
    TempDir dir;
    expect_usage_error("render --depth-map --out " + (dir / "d.png").string(),
                       "--depth-map applies to the height data of --material FILE, not to the "
                       "built-in material 'bricks'");
    const std::filesystem::path image = dir / "image.png";
    ASSERT_EQ(
        run_cli("render --technique none --size 8x8 --material-size 8 --out " + image.string())
            .exit_code,
        0);
    expect_usage_error("render --material " + image.string() + " --height-map " + image.string() +
                           " --material-size 64 --out " + (dir / "s.png").string(),
                       "--material-size sets a built-in material's texels per side");
    EXPECT_FALSE(std::filesystem::exists(dir / "d.png"));
    EXPECT_FALSE(std::filesystem::exists(dir / "s.png"));
}

// A technique parameter's flag (and an axis's, --layers) with no technique rendered that reads
// it: every row of the parameter table, for render's one technique and gallery's and bench's
// lists (issue 14: `render --technique maxmip --layers 16` drew maxmip and ignored --layers).
TEST(UsageErrors, NoTechniqueParameterIsAcceptedForATechniqueThatIgnoresIt) {
    TempDir dir;
    const std::string out = (dir / "p.png").string();
    std::vector<std::string> flags;
    for (const TechniqueParameter& p : technique_parameters()) {
        if (!p.readers.empty()) {
            flags.push_back(p.flag);
        }
    }
    for (const ParameterAxis& axis : parameter_axes()) {
        if (axis_parameters(axis).size() >= 2) {
            flags.push_back(std::string("--") + axis.name);
        }
    }
    ASSERT_GE(flags.size(), 6u);  // min/max layers, iterations, refinements, silhouettes, layers
    for (const std::string& flag : flags) {
        expect_usage_error("render --technique none " + flag + " 1 --out " + out, flag + ": only ");
        expect_usage_error("gallery --techniques none,bump --size 8x8 " + flag + " 1 --out-dir " +
                               (dir / "g").string(),
                           "and none is rendered (none, bump)");
        expect_usage_error("bench --techniques vdm " + flag + " 1", flag + ": only ");
    }
    EXPECT_FALSE(std::filesystem::exists(out));
    EXPECT_FALSE(std::filesystem::exists(dir / "g"));
}

// The flags several commands share mean one thing, read from each command's --help: `--size` is
// an image's WxH wherever it appears (bake vdm's table size is --table-size), `--backend`
// defaults to cpu, `--material-size` sizes a built-in material, `--depth-scale` is uv units, and
// `--light-radius` is degrees, `--camera` is yaw,pitch,distance (compare's too: one view), and
// `--height-channel` names a channel (issue 14, one CLI grammar).
TEST(UsageErrors, SharedFlagsMeanTheSameInEveryCommand) {
    const std::vector<std::pair<std::string, std::string>> meaning = {
        {"--size", "WxH"},
        {"--backend", "=cpu"},
        {"--material-size", "Texels per side of"},
        {"--depth-scale", "uv units"},
        {"--light-radius", "degrees"},
        {"--camera", "yaw,pitch,distance"},
        {"--height-channel", "channel"}};
    int seen = 0;
    for (const std::string command :
         {"render", "gallery", "compare", "bench", "view", "bake vdm", "bake cone", "bake distance",
          "material export", "mesh export"}) {
        const CliResult r = run_cli(command + " --help");
        ASSERT_EQ(r.exit_code, 0) << command;
        std::istringstream lines(r.out);
        for (std::string line; std::getline(lines, line);) {
            for (const auto& [flag, words] : meaning) {
                const std::size_t at = line.find("  " + flag + " ");
                if (at == std::string::npos && line.find("  " + flag + "=") == std::string::npos) {
                    continue;
                }
                ++seen;
                EXPECT_NE(line.find(words), std::string::npos)
                    << command << ": " << flag << " should say '" << words << "':\n"
                    << line;
            }
        }
    }
    EXPECT_GE(seen, 15);  // the flags are really found in the help texts
    const CliResult vdm = run_cli("bake vdm --help");
    EXPECT_NE(vdm.out.find("--table-size"), std::string::npos);
}

// One list syntax: `a,b` in every command; `a b` is refused as it is in compare (the second
// name is an argument no flag takes), not read as a list in gallery and bench only.
TEST(UsageErrors, ListsAreCommaSeparatedInEveryCommand) {
    TempDir dir;
    for (const std::string& command : std::vector<std::string>{
             "gallery --techniques none bump --out-dir " + (dir / "g").string(),
             "bench --techniques none bump", "bench --sizes 64x36 32x18",
             "compare --techniques none,bump --meshes plane sphere --out-dir " +
                 (dir / "c").string()}) {
        expect_usage_error(command, "(see parallax ");
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "g"));
    EXPECT_FALSE(std::filesystem::exists(dir / "c"));
}

// One default per shared flag: every command that renders starts on the CPU (bench started on
// the GPU).
TEST(UsageErrors, EveryCommandDefaultsToTheSameBackend) {
    for (const std::string command : {"render", "gallery", "compare", "bench"}) {
        const CliResult r = run_cli(command + " --help");
        EXPECT_NE(r.out.find("--backend TEXT=cpu"), std::string::npos) << command << ": " << r.out;
    }
}

TEST(UsageErrors, AnUnknownOrMissingCommandListsTheCommands) {
    expect_usage_error("rendr --technique pom",
                       "unknown command 'rendr', expected one of: render, gallery, compare");
    expect_usage_error("", "a command is required, one of: render, gallery, compare");
    expect_usage_error("bake", "(see parallax bake --help)");
}

TEST(UsageErrors, HelpAndVersionStillSucceed) {
    for (const std::string arguments :
         {"--help", "render --help", "bake cone --help", "--version"}) {
        const CliResult r = run_cli(arguments);
        EXPECT_EQ(r.exit_code, 0) << arguments << ": " << r.err;
        EXPECT_FALSE(r.out.empty()) << arguments;
    }
}

// `./run parallax` keeps the caller's folder: a relative --out lands there, not in the
// repository. Only where the tests run against the build ./run makes (build/), so that ./run's
// own build step is the no-op it is after `./run test` built everything.
TEST(UsageErrors, RunParallaxKeepsTheCallersFolder) {
    const std::filesystem::path source(PARALLAX_SOURCE_DIR);
    if (std::filesystem::path(PARALLAX_CLI) != source / "build" / "apps" / "parallax") {
        GTEST_SKIP() << "./run builds build/; these tests run " << PARALLAX_CLI;
    }
    TempDir dir;
    const std::string command = "cd " + dir.path().string() + " && " + (source / "run").string() +
                                " parallax render --technique none --size 16x9 --material-size 16" +
                                " --out relative.png >/dev/null 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    EXPECT_TRUE(std::filesystem::exists(dir / "relative.png"));
    EXPECT_FALSE(std::filesystem::exists(source / "relative.png"));
}

}  // namespace
}  // namespace parallax
