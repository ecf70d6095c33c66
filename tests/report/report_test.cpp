// `parallax compare` end to end on a tiny sweep: the files it writes, a report page whose every
// link resolves and that headless Chromium renders without console errors, bad input that
// fails with a one-line error naming the flag and leaves no output or staging folder behind,
// and an --out-dir shared with other files (kept).
// Plus the report's building blocks: the heat map's fixed colour scale and the WebP writer's
// input checks.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/animation.hpp"
#include "core/error.hpp"
#include "core/image_io.hpp"
#include "eval/heatmap.hpp"
#include "support/run_cli.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::read_text;
using testing::run_cli;
using testing::TempDir;

constexpr const char* kChromium = "/usr/bin/chromium";

// The tiny sweep: 2 techniques x 1 view, rows "none", "pom layers=8" (the flat shell only) and
// "pom shadows" (its own method only: not the horizon map's), plus 3-frame animations. A map, so a
// test can replace one flag (CLI11 rejects a repeated option).
using Flags = std::map<std::string, std::string>;
const Flags kTinySweep = {
    {"--techniques", "none,pom"}, {"--materials", "bricks"},   {"--meshes", "plane"},
    {"--elevations", "30"},       {"--layers", "8"},           {"--size", "64x36"},
    {"--material-size", "32"},    {"--animation-frames", "3"}, {"--truth-spp", "2"},
    {"--silhouettes", "0"},       {"--shadow-methods", "own"}};

// "compare --flag 'value' ..." with `changes` applied to the tiny sweep; values are quoted
// for the shell, so an empty value stays an empty argument.
std::string compare_command(const fs::path& out_dir, const Flags& changes = {}) {
    Flags flags = kTinySweep;
    flags["--out-dir"] = out_dir.string();
    for (const auto& [flag, value] : changes) {
        flags[flag] = value;
    }
    std::string command = "compare";
    for (const auto& [flag, value] : flags) {
        command += " " + flag + " '" + value + "'";
    }
    return command;
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        lines.push_back(line);
    }
    return lines;
}

// Every value of a src="..." or href="..." attribute in `html`.
std::vector<std::string> linked(const std::string& html) {
    static const std::regex attribute(R"re(\b(?:src|href)="([^"]*)")re");
    std::vector<std::string> links;
    for (auto it = std::sregex_iterator(html.begin(), html.end(), attribute);
         it != std::sregex_iterator(); ++it) {
        links.push_back((*it)[1].str());
    }
    return links;
}

class CompareReport : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir;
        result_ = new CliResult(run_cli(compare_command(out())));
    }
    static void TearDownTestSuite() {
        delete result_;
        delete dir_;
    }
    void SetUp() override {
        ASSERT_EQ(result_->exit_code, 0) << "the tiny sweep itself failed:\n" << result_->err;
    }
    static fs::path out() { return *dir_ / "cmp"; }
    static fs::path report() { return out() / "report"; }

    static TempDir* dir_;
    static CliResult* result_;
};

TempDir* CompareReport::dir_ = nullptr;
CliResult* CompareReport::result_ = nullptr;

TEST_F(CompareReport, CsvHasHeaderAndOneRowPerFrame) {
    const std::vector<std::string> lines = lines_of(read_text(out() / "results.csv"));
    ASSERT_EQ(lines.size(), 4u)
        << "expected a header and rows for none, pom layers=8 and pom shadows";
    EXPECT_EQ(
        lines[0].rfind(
            "material,mesh,elevation,technique,parameter,height_lod,compared_pixels,uv_mean,", 0),
        0u)
        << lines[0];
    // none fetches no heights: no policy; pom's is the default, not named in its parameter.
    EXPECT_EQ(lines[1].rfind("bricks,plane,30,none,,,", 0), 0u) << lines[1];
    EXPECT_EQ(lines[2].rfind("bricks,plane,30,pom,layers=8,level0,", 0), 0u) << lines[2];
    // The truth's rays per pixel (per axis), then the baked data's bytes and bake seconds: 0 and
    // 0 for none and pom, which read none.
    const auto ends_with = [](const std::string& text, const std::string& tail) {
        return text.size() >= tail.size() &&
               text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
    };
    EXPECT_TRUE(ends_with(lines[0], ",heatmap_image,truth_spp,baked_bytes,bake_seconds"))
        << lines[0];
    EXPECT_TRUE(ends_with(lines[1], ".png,2,0,0")) << lines[1];
    EXPECT_TRUE(ends_with(lines[2], ".png,2,0,0")) << lines[2];
    // pom's own shadow test (march), against the truth with shadow rays.
    EXPECT_EQ(lines[3].rfind("bricks,plane,30,pom,shadows,level0,", 0), 0u) << lines[3];
}

// Shimmer per animation, in animations.csv and results.json: the truth's is 0 by definition,
// each technique's is its mean frame change minus the truth's (as stored: the JSON and CSV carry
// the shortest round-trip text of the doubles, so the difference is exact to 1e-15).
TEST_F(CompareReport, AnimationsCarryTheirShimmer) {
    const nlohmann::json json = nlohmann::json::parse(read_text(out() / "results.json"));
    EXPECT_EQ(json["spec"]["truth_spp"], 2);
    for (const auto& row : json["rows"]) {
        EXPECT_EQ(row["truth_spp"], 2) << row.dump();
    }
    const auto& animations = json["animations"];
    ASSERT_EQ(animations.size(), 3u);
    EXPECT_EQ(animations[0]["technique"], "truth");
    EXPECT_EQ(animations[0]["shimmer"].get<double>(), 0.0);
    const double truth_change = animations[0]["mean_frame_change"].get<double>();
    // The camera moves: the truth's frames change, by less than full scale.
    EXPECT_GT(truth_change, 0.0);
    EXPECT_LT(truth_change, 1.0);
    for (const auto& a : animations) {
        EXPECT_EQ(a["frames"], 3) << a.dump();
        EXPECT_EQ(a["truth_spp"], 2) << a.dump();
        EXPECT_NEAR(a["shimmer"].get<double>(), a["mean_frame_change"].get<double>() - truth_change,
                    1e-15)
            << a.dump();
    }
    const std::vector<std::string> lines = lines_of(read_text(out() / "animations.csv"));
    ASSERT_EQ(lines.size(), 4u) << "a header and truth, none, pom";
    EXPECT_EQ(lines[0],
              "technique,parameter,backend,frames,truth_spp,mean_frame_change,shimmer,file");
    EXPECT_EQ(lines[1].rfind("truth,,cpu,3,2,", 0), 0u) << lines[1];
    EXPECT_EQ(lines[3].rfind("pom,layers=8,cpu,3,2,", 0), 0u) << lines[3];
    const std::string html = read_text(report() / "index.html");
    EXPECT_NE(html.find("2&times;2 rays per pixel"), std::string::npos);
    EXPECT_NE(html.find("<th>shimmer</th>"), std::string::npos);
}

TEST_F(CompareReport, JsonHoldsSpecRowsAndExistingFiles) {
    const nlohmann::json json = nlohmann::json::parse(read_text(out() / "results.json"));
    EXPECT_EQ(json["generator"], "parallax compare");
    EXPECT_EQ(json["spec"]["techniques"], nlohmann::json({"none", "pom"}));
    EXPECT_EQ(json["spec"]["size"], nlohmann::json({64, 36}));
    ASSERT_EQ(json["rows"].size(), 3u);
    for (const auto& row : json["rows"]) {
        EXPECT_GT(row["metrics"]["compared_pixels"].get<int>(), 0) << row.dump();
        for (const auto& [role, file] : row["images"].items()) {
            const ImageF image = load_image(out() / file.get<std::string>());
            EXPECT_EQ(image.width, 64) << role;
            EXPECT_EQ(image.height, 36) << role;
        }
    }
    // pom moves texels towards the truth; plain texturing cannot, so it must not win.
    const auto& summary = json["summary"];
    ASSERT_EQ(summary.size(), 3u);
    EXPECT_EQ(summary[0]["technique"], "pom") << summary.dump(2);
    ASSERT_EQ(json["animations"].size(), 3u) << "truth, none, pom";
    for (const auto& a : json["animations"]) {
        const std::string bytes = read_text(out() / a["file"].get<std::string>());
        ASSERT_GT(bytes.size(), 12u) << a.dump();
        EXPECT_EQ(bytes.substr(0, 4), "RIFF");
        EXPECT_EQ(bytes.substr(8, 4), "WEBP");
        EXPECT_NE(bytes.find("ANIM"), std::string::npos) << a.dump() << " is not animated";
    }
}

// --shadow-methods horizon: every technique, one without a method of its own too, gets a
// "shadows horizon" row (measured against truth's shadow rays; the numbers are
// tests/render/horizon_shadow_render_test.cpp's), and the JSON's spec records the methods.
TEST(CompareShadowMethods, TheHorizonMapIsARowPerTechnique) {
    TempDir dir;
    const CliResult r = run_cli(compare_command(dir / "cmp", {{"--techniques", "bump,pom"},
                                                              {"--shadow-methods", "horizon"},
                                                              {"--animation-frames", "0"}}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<std::string> lines = lines_of(read_text(dir / "cmp" / "results.csv"));
    ASSERT_EQ(lines.size(), 5u) << "a header, bump and pom each with the map's shadows";
    EXPECT_EQ(lines[1].rfind("bricks,plane,30,bump,,", 0), 0u) << lines[1];
    EXPECT_EQ(lines[2].rfind("bricks,plane,30,bump,shadows horizon,", 0), 0u) << lines[2];
    EXPECT_EQ(lines[4].rfind("bricks,plane,30,pom,shadows horizon,", 0), 0u) << lines[4];
    const nlohmann::json json = nlohmann::json::parse(read_text(dir / "cmp" / "results.json"));
    EXPECT_EQ(json["spec"]["shadow_methods"], nlohmann::json({"horizon"}));
}

// --height-lods is a sweep axis: each technique with height fetches runs once per policy,
// named in its parameter and recorded in the CSV, the JSON and the report; others run once.
TEST(CompareHeightLods, EachSearchVariantRunsOncePerPolicy) {
    TempDir dir;
    const CliResult r = run_cli(compare_command(dir / "cmp", {{"--techniques", "bump,pom"},
                                                              {"--height-lods", "level0,step"},
                                                              {"--animation-frames", "0"}}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<std::string> lines = lines_of(read_text(dir / "cmp" / "results.csv"));
    ASSERT_EQ(lines.size(), 5u) << "a header, bump once, pom once per policy, pom's shadows";
    EXPECT_EQ(lines[1].rfind("bricks,plane,30,bump,,,", 0), 0u) << lines[1];
    EXPECT_EQ(lines[2].rfind("bricks,plane,30,pom,layers=8 lod=level0,level0,", 0), 0u) << lines[2];
    EXPECT_EQ(lines[3].rfind("bricks,plane,30,pom,layers=8 lod=step,step,", 0), 0u) << lines[3];
    EXPECT_EQ(lines[4].rfind("bricks,plane,30,pom,shadows,", 0), 0u) << lines[4];
    const nlohmann::json json = nlohmann::json::parse(read_text(dir / "cmp" / "results.json"));
    EXPECT_EQ(json["spec"]["height_lods"], nlohmann::json({"level0", "step"}));
    ASSERT_EQ(json["rows"].size(), 4u);
    EXPECT_EQ(json["rows"][2]["height_lod"], "step");
    EXPECT_TRUE(
        fs::exists(dir / "cmp" / json["rows"][2]["images"]["technique"].get<std::string>()));
    const std::string html = read_text(dir / "cmp" / "report" / "index.html");
    EXPECT_NE(html.find("<b>level0, step</b>"), std::string::npos);
    EXPECT_NE(html.find("layers=8 lod=level0"), std::string::npos);
}

TEST_F(CompareReport, EveryLinkInTheReportResolves) {
    const std::string html = read_text(report() / "index.html");
    const std::vector<std::string> links = linked(html);
    // Truth + 2 technique images + 2 heat maps + 3 animations at least.
    EXPECT_GE(links.size(), 8u);
    for (const std::string& link : links) {
        ASSERT_FALSE(link.empty());
        EXPECT_EQ(link.find("//"), std::string::npos) << "not relative: " << link;
        if (link[0] == '#') {
            EXPECT_NE(html.find("id=\"" + link.substr(1) + "\""), std::string::npos)
                << "no anchor for " << link;
        } else {
            EXPECT_TRUE(fs::is_regular_file(report() / link)) << "missing: " << link;
        }
    }
    EXPECT_EQ(html.find("<script"), std::string::npos) << "the report must need no scripts";
}

// The recommendation and breakdowns are on the page (their numbers: report_breakdown_test),
// the summary's time says which backend drew the frames, and images enlarge on a click.
TEST_F(CompareReport, RecommendsAndBreaksDownAndEnlarges) {
    const std::string html = read_text(report() / "index.html");
    for (const std::string part :
         {"id=\"recommendation\"", "<ul class=\"recommendation\">\n<li>At 30&deg;: <b>",
          "<h3>By elevation</h3>", "<h3>By mesh</h3>", "<h3>By material</h3>", "frame (cpu)</th>",
          "tabindex=\"0\"", "img[tabindex]:focus"}) {
        EXPECT_NE(html.find(part), std::string::npos) << part;
    }
}

TEST_F(CompareReport, HasFrontierPlotAndLegend) {
    const std::string html = read_text(report() / "index.html");
    const std::size_t plot = html.find("<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\"");
    ASSERT_NE(plot, std::string::npos) << "no cost/quality plot";
    const std::string svg = html.substr(plot, html.find("</svg>", plot) - plot);
    EXPECT_NE(svg.find("<polyline class=\"frontier\""), std::string::npos);
    std::size_t markers = 0;
    for (std::size_t at = svg.find("<circle"); at != std::string::npos;
         at = svg.find("<circle", at + 1)) {
        ++markers;
    }
    EXPECT_EQ(markers, 3u) << "one marker per variant";
    EXPECT_NE(html.find("class=\"legend\""), std::string::npos) << "no colour scale legend";
}

TEST_F(CompareReport, PrintsReportPathAndBestTechniques) {
    EXPECT_NE(result_->out.find((report() / "index.html").string()), std::string::npos)
        << result_->out;
    // pom's shadows variant runs at the scene's default layers (8 to 32 by view angle), more
    // than the sweep's 8, so it ranks first.
    EXPECT_NE(result_->out.find("1. pom shadows"), std::string::npos) << result_->out;
    EXPECT_NE(result_->out.find("2. pom layers=8"), std::string::npos) << result_->out;
    EXPECT_NE(result_->out.find("fetches/pixel"), std::string::npos) << result_->out;
}

TEST_F(CompareReport, RendersInHeadlessChromiumWithoutErrors) {
    ASSERT_TRUE(fs::exists(kChromium))
        << kChromium << " is missing: install Debian's chromium package (`./run test` does it)";
    TempDir browser;
    const fs::path shot = browser / "shot.png";
    const std::string command =
        std::string("timeout 120 ") + kChromium +
        " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
        " --disable-background-networking --disable-component-update --disable-sync"
        " --user-data-dir=" +
        (browser / "profile").string() +
        " --enable-logging=stderr --v=0 --screenshot=" + shot.string() +
        " --window-size=1280,2000 file://" + fs::absolute(report() / "index.html").string() + " >" +
        (browser / "out").string() + " 2>" + (browser / "err").string() + " </dev/null";
    const int status = std::system(command.c_str());
    const std::string log = read_text(browser / "err");
    ASSERT_EQ(status, 0) << "chromium failed:\n" << log;
    for (const std::string& line : lines_of(log)) {
        const bool console_error =
            line.find("CONSOLE") != std::string::npos &&
            (line.find("ERROR") != std::string::npos || line.find("Uncaught") != std::string::npos);
        EXPECT_FALSE(console_error || line.find("Failed to load resource") != std::string::npos)
            << "browser reported: " << line;
    }
    ASSERT_TRUE(fs::exists(shot)) << "no screenshot; chromium said:\n" << log;
    const ImageF image = load_image(shot);
    ASSERT_GE(image.channels, 3);
    EXPECT_EQ(image.width, 1280);
    // A blank page is one colour; the report has text, a table, images and a plot.
    double sum = 0.0, squares = 0.0;
    const std::size_t pixels = std::size_t(image.width) * image.height;
    for (std::size_t p = 0; p < pixels; ++p) {
        const float y = image.samples[p * image.channels + 1];
        sum += y;
        squares += double(y) * y;
    }
    const double mean = sum / pixels;
    EXPECT_GT(squares / pixels - mean * mean, 1e-3) << "the screenshot looks blank";
}

TEST(CompareOutDir, RerunReplacesItsOwnFilesAndKeepsTheUsers) {
    TempDir dir;
    ASSERT_EQ(run_cli(compare_command(dir / "cmp")).exit_code, 0);
    const fs::path mine = dir / "cmp" / "report" / "images" / "mine.png";
    std::ofstream(mine) << "the user's";
    const CliResult again = run_cli(compare_command(dir / "cmp", {{"--animation-frames", "0"}}));
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_EQ(read_text(mine), "the user's") << "a file compare did not write was removed";
    EXPECT_FALSE(fs::exists(dir / "cmp" / "report" / "anim")) << "old animations survived";
    EXPECT_TRUE(fs::exists(dir / "cmp" / "report" / "index.html"));
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir.path())) {
        names.push_back(entry.path().filename().string());
    }
    EXPECT_EQ(names, std::vector<std::string>{"cmp"}) << "a staging or old folder was left";
}

// Bad input: non-zero exit, exactly one line on stderr naming the flag, and nothing left in
// the parent folder (neither --out-dir nor a staging folder).
class CompareBadInput : public ::testing::Test {
  protected:
    TempDir dir;

    // Runs the tiny sweep into dir/cmp with `changes`, expecting failure.
    std::string fail(const Flags& changes, const std::string& flag) {
        const CliResult r = run_cli(compare_command(dir / "cmp", changes));
        EXPECT_NE(r.exit_code, 0) << "expected failure for " << nlohmann::json(changes).dump();
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1)
            << "expected a one-line error, got:\n"
            << r.err;
        EXPECT_NE(r.err.find(flag), std::string::npos)
            << "error does not name " << flag << ": " << r.err;
        return r.err;
    }
    std::vector<std::string> left_behind() const {
        std::vector<std::string> names;
        for (const auto& entry : fs::directory_iterator(dir.path())) {
            names.push_back(entry.path().filename().string());
        }
        return names;
    }
};

TEST_F(CompareBadInput, UnknownTechniqueInTheList) {
    const std::string err = fail({{"--techniques", "none,warp-drive"}}, "--techniques");
    EXPECT_NE(err.find("warp-drive"), std::string::npos) << err;
    EXPECT_NE(err.find("parallax-slope"), std::string::npos) << "valid names not listed: " << err;
    EXPECT_TRUE(left_behind().empty());
}

TEST_F(CompareBadInput, TruthIsTheReferenceNotATechnique) {
    const std::string err = fail({{"--techniques", "pom,truth"}}, "--techniques");
    EXPECT_NE(err.find("reference"), std::string::npos) << err;
    EXPECT_TRUE(left_behind().empty());
}

TEST_F(CompareBadInput, EmptySweepAxes) {
    fail({{"--techniques", ""}}, "--techniques");
    fail({{"--elevations", ""}}, "--elevations");
    fail({{"--meshes", ""}}, "--meshes");
    fail({{"--layers", ""}}, "--layers");
    EXPECT_TRUE(left_behind().empty());
}

TEST_F(CompareBadInput, BadHeightLodPolicies) {
    const std::string err = fail({{"--height-lods", "major,blurry"}}, "--height-lods");
    EXPECT_NE(err.find("blurry"), std::string::npos) << err;
    EXPECT_NE(err.find("level0, minor, step, major"), std::string::npos) << err;
    fail({{"--height-lods", "minor,minor"}}, "--height-lods");
    fail({{"--height-lods", ""}}, "--height-lods");
    EXPECT_TRUE(left_behind().empty());
}

TEST_F(CompareBadInput, ElevationOutsideTheRange) {
    fail({{"--elevations", "0"}}, "--elevations");
    fail({{"--elevations", "30,100"}}, "--elevations");
    fail({{"--elevations", "30,abc"}}, "--elevations");
    EXPECT_TRUE(left_behind().empty());
}

TEST_F(CompareBadInput, TruthSppOutsideOneToEight) {
    for (const char* value : {"0", "9", "two", "1.5"}) {
        const std::string err = fail({{"--truth-spp", value}}, "--truth-spp");
        EXPECT_NE(err.find(std::string("expected an integer in [1, 8], got ") + value),
                  std::string::npos)
            << err;
    }
    EXPECT_TRUE(left_behind().empty());
}

TEST_F(CompareBadInput, MissingParentOfOutDir) {
    const std::string err = fail({{"--out-dir", (dir / "no" / "cmp").string()}}, "--out-dir");
    EXPECT_NE(err.find("does not exist"), std::string::npos) << err;
    EXPECT_TRUE(left_behind().empty());
}

TEST(CompareOutDir, AFolderWithOtherFilesIsWrittenIntoAndTheyAreKept) {
    TempDir dir;
    fs::create_directory(dir / "cmp");
    std::ofstream(dir / "cmp" / "notes.txt") << "precious";
    const CliResult r = run_cli(compare_command(dir / "cmp", {{"--animation-frames", "0"}}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(read_text(dir / "cmp" / "notes.txt"), "precious");
    EXPECT_TRUE(fs::exists(dir / "cmp" / "results.csv"));
}

TEST_F(CompareBadInput, GoodInputSucceeds) {
    // The control case: the same command line without the fault works, so the failures above
    // are about their inputs, not the harness.
    const CliResult r = run_cli(compare_command(dir / "cmp", {{"--animation-frames", "0"}}));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(left_behind(), std::vector<std::string>{"cmp"});
}

// The heat map's fixed scale: the documented stops, monotone lightness, and the two colours
// outside the ramp.
TEST(HeatMap, FixedLogScaleAndOffRampColours) {
    EXPECT_EQ(heat_scale_position(0.0f), 0.0f);
    EXPECT_NEAR(heat_scale_position(1.0f), 0.2447f, 1e-3f);
    EXPECT_NEAR(heat_scale_position(4.0f), 0.5681f, 1e-3f);
    EXPECT_EQ(heat_scale_position(kHeatMaxTexels), 1.0f);
    EXPECT_EQ(heat_scale_position(1000.0f), 1.0f) << "errors beyond 16 texels saturate";
    const auto lightness = [](glm::vec3 c) {
        return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
    };
    float previous = -1.0f;
    for (float e = 0.0f; e <= kHeatMaxTexels; e += 0.125f) {
        const float l = lightness(heat_color(e));
        EXPECT_GT(l, previous) << "the ramp must get lighter with the error, at " << e;
        previous = l;
    }
    EXPECT_LT(lightness(heat_color(0.0f)), 0.02f) << "no error must be the dark end";

    PixelErrors errors;
    errors.width = 4;
    errors.height = 1;
    errors.uv_error_texels = {-1.0f, -1.0f, 0.0f, 50.0f};
    errors.coverage_mismatch = {0, 1, 0, 0};
    const ImageF map = uv_error_heatmap(errors);
    ASSERT_EQ(map.channels, 3);
    const auto pixel = [&](int x) {
        return glm::vec3(map.at(x, 0, 0), map.at(x, 0, 1), map.at(x, 0, 2));
    };
    EXPECT_EQ(pixel(0), kHeatUncovered) << "neither covers: grey";
    EXPECT_EQ(pixel(1), kHeatCoverageMismatch) << "one covers: magenta";
    EXPECT_EQ(pixel(2), heat_color(0.0f));
    EXPECT_EQ(pixel(3), heat_color(kHeatMaxTexels));
}

TEST(AnimatedWebp, RejectsBadFramesNamingTheFile) {
    TempDir dir;
    const fs::path file = dir / "anim.webp";
    const auto message = [&](const std::vector<ImageF>& frames, int ms) {
        try {
            save_animated_webp(file, frames, ms);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message({}, 80).find("anim.webp"), std::string::npos);
    EXPECT_NE(message({ImageF(8, 8, 3), ImageF(8, 4, 3)}, 80).find("anim.webp"), std::string::npos);
    EXPECT_NE(message({ImageF(8, 8, 4)}, 80).find("3 channels"), std::string::npos);
    EXPECT_NE(message({ImageF(8, 8, 3)}, 0).find("anim.webp"), std::string::npos);
    EXPECT_FALSE(fs::exists(file)) << "a rejected animation must leave no file";
    EXPECT_TRUE(fs::is_empty(dir.path())) << "nor a temporary one";
}

}  // namespace
}  // namespace parallax
