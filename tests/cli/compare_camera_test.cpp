// compare takes render's --camera yaw,pitch,distance as a sweep of one view (issue 14, item 6:
// one CLI grammar), so a view rendered once can be measured as given; with the flags it
// replaces (--yaw, --elevations, --distance) it is an error, as is a view from below.
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "support/run_cli.hpp"
#include "support/text_file.hpp"

namespace parallax {
namespace {

using testing::CliResult;
using testing::run_cli;
using testing::TempDir;

const std::string kTiny =
    "compare --techniques pom,maxmip --materials grates --meshes plane --size 32x18 "
    "--material-size 16 "
    "--animation-frames 0 --shadow-methods own ";

// Also the report's cost columns: maxmip reads its max pyramid, baked now in an empty cache, so
// its bytes are some and its bake time is known; pom reads nothing baked.
TEST(CompareCamera, RendersCameraIsOneView) {
    TempDir dir;
    setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
    const CliResult r = run_cli(kTiny + "--camera 20,15,2.5 --out-dir " + (dir / "c").string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string json = testing::read_text(dir / "c" / "results.json");
    // The sweep's spec records the view: yaw 20, the one elevation 15, distance 2.5.
    EXPECT_NE(json.find("\"yaw\": 20.0"), std::string::npos) << json.substr(0, 1500);
    EXPECT_NE(json.find("\"distance\": 2.5"), std::string::npos);
    std::istringstream csv(testing::read_text(dir / "c" / "results.csv"));
    std::string line;
    std::getline(csv, line);  // header
    int rows = 0;
    while (std::getline(csv, line)) {
        EXPECT_NE(line.find("grates,plane,15,"), std::string::npos) << line;
        const std::size_t last = line.rfind(',');
        const std::size_t before = line.rfind(',', last - 1);
        const double bytes = std::stod(line.substr(before + 1, last - before - 1));
        const double seconds = std::stod(line.substr(last + 1));
        if (line.find(",pom,") != std::string::npos) {
            EXPECT_EQ(bytes, 0.0) << line;
            EXPECT_EQ(seconds, 0.0) << line;
        } else {
            EXPECT_GT(bytes, 0.0) << line;
            EXPECT_GE(seconds, 0.0) << line;
        }
        ++rows;
    }
    EXPECT_GE(rows, 2);
    const std::string html = testing::read_text(dir / "c" / "report" / "index.html");
    EXPECT_NE(html.find("baked data<br>(MB on the GPU)"), std::string::npos);
}

TEST(CompareCamera, WithTheFlagsItReplacesIsAnError) {
    TempDir dir;
    for (const std::string other : {"--yaw 10", "--elevations 30", "--distance 3"}) {
        const CliResult r =
            run_cli(kTiny + "--camera 20,15,2.5 " + other + " --out-dir " + (dir / "c").string());
        EXPECT_EQ(r.exit_code, 1) << other;
        EXPECT_NE(r.err.find("--camera sets yaw, pitch (the one elevation) and distance"),
                  std::string::npos)
            << r.err;
    }
    const CliResult below =
        run_cli(kTiny + "--camera 20,-15,2.5 --out-dir " + (dir / "c").string());
    EXPECT_EQ(below.exit_code, 1);
    EXPECT_NE(below.err.find("expected pitch in (0, 90] degrees, got -15"), std::string::npos)
        << below.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "c"));
}

}  // namespace
}  // namespace parallax
