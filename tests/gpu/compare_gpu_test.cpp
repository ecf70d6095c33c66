// `parallax compare --backend gpu` end to end (issue 4): the same small sweep run on the CPU and
// on the GPU (llvmpipe here) writes the same outputs, says which backend drew the technique
// frames, and measures the same errors against the same truth. The GPU and CPU frames obey the
// parity tests' bounds (tests/gpu/parity_test.cpp): covered pixels agree except on <= 0.5 % of
// them (GL's edge rules differ from ours on the outline), uv within 0.05 texel on >= 99 % of
// the pixels both cover (float rounding in a different order; the rest may flip a search's
// stopping sample by one layer), colour PSNR >= 40 dB. The tolerances below follow from those
// bounds, per metric, where each is checked.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/image_io.hpp"
#include "support/run_cli.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::read_text;
using testing::run_cli;
using testing::TempDir;

// Two techniques (one that moves texels by a search, one closed form) on two meshes at one
// grazing-ish elevation, small images and materials, 2-frame animations: a few seconds on
// llvmpipe, and still every code path of the GPU sweep (views, variants, animations).
const std::string kSweep =
    "--techniques parallax,pom --layers 32 --materials bricks --meshes plane,sphere "
    "--elevations 30 --size 160x90 --material-size 64 --animation-frames 2 --silhouettes 0";

class CompareGpu : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir;
        cpu_ = new CliResult(run_cli("compare " + kSweep + " --out-dir " + out("cpu").string()));
        gpu_ = new CliResult(
            run_cli("compare " + kSweep + " --backend gpu --out-dir " + out("gpu").string()));
    }
    static void TearDownTestSuite() {
        delete gpu_;
        delete cpu_;
        delete dir_;
    }
    void SetUp() override {
        ASSERT_EQ(cpu_->exit_code, 0) << "the CPU sweep failed:\n" << cpu_->err;
        ASSERT_EQ(gpu_->exit_code, 0) << "the GPU sweep failed:\n" << gpu_->err;
    }
    static fs::path out(const std::string& backend) { return *dir_ / backend; }
    static nlohmann::json results(const std::string& backend) {
        return nlohmann::json::parse(read_text(out(backend) / "results.json"));
    }

    static TempDir* dir_;
    static CliResult* cpu_;
    static CliResult* gpu_;
};

TempDir* CompareGpu::dir_ = nullptr;
CliResult* CompareGpu::cpu_ = nullptr;
CliResult* CompareGpu::gpu_ = nullptr;

// PSNR of two display-encoded PNGs of the same size, over all channels.
double psnr(const ImageF& a, const ImageF& b) {
    double squared = 0.0;
    for (std::size_t i = 0; i < a.samples.size(); ++i) {
        const double e = double(a.samples[i]) - double(b.samples[i]);
        squared += e * e;
    }
    const double mse = squared / double(a.samples.size());
    return mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : 99.0;
}

TEST_F(CompareGpu, WritesTheReportAndNamesTheBackend) {
    for (const char* file : {"results.csv", "results.json", "report/index.html",
                             "report/anim/truth.webp", "report/anim/pom_layers32.webp"}) {
        EXPECT_TRUE(fs::is_regular_file(out("gpu") / file)) << file;
    }
    const nlohmann::json json = results("gpu");
    EXPECT_EQ(json["spec"]["backend"], "gpu");
    EXPECT_EQ(json["renderer"].get<std::string>().rfind("gpu (", 0), 0u) << json["renderer"];
    EXPECT_EQ(results("cpu")["renderer"], "cpu");
    ASSERT_EQ(json["rows"].size(), 10u)
        << "5 variants (pom's with its shadows, both with the horizon map's) x 2 views";
    for (const auto& row : json["rows"]) {
        EXPECT_EQ(row["backend"], "gpu") << row.dump();
        for (const auto& [role, file] : row["images"].items()) {
            EXPECT_TRUE(fs::is_regular_file(out("gpu") / file.get<std::string>())) << file;
        }
    }
    for (const auto& variant : json["summary"]) {
        EXPECT_EQ(variant["backend"], "gpu") << variant.dump();
    }
    // The CSV's backend column, found by name (no field here holds a comma).
    std::istringstream csv(read_text(out("gpu") / "results.csv"));
    std::string header, row;
    std::getline(csv, header);
    std::getline(csv, row);
    const auto fields = [](const std::string& line) {
        std::vector<std::string> out;
        std::istringstream in(line);
        for (std::string field; std::getline(in, field, ',');) {
            out.push_back(field);
        }
        return out;
    };
    const std::vector<std::string> names = fields(header), values = fields(row);
    ASSERT_EQ(names.size(), values.size()) << header << "\n" << row;
    const auto backend = std::find(names.begin(), names.end(), "backend");
    ASSERT_NE(backend, names.end()) << header;
    EXPECT_EQ(values[std::size_t(backend - names.begin())], "gpu") << row;
    EXPECT_NE(read_text(out("gpu") / "report/index.html").find("rendered by <b>gpu ("),
              std::string::npos);
    EXPECT_NE(gpu_->out.find("frames on gpu ("), std::string::npos) << gpu_->out;
}

TEST_F(CompareGpu, MeasuresWhatTheCpuMeasures) {
    const nlohmann::json cpu = results("cpu"), gpu = results("gpu");
    ASSERT_EQ(cpu["rows"].size(), gpu["rows"].size());
    for (std::size_t i = 0; i < cpu["rows"].size(); ++i) {
        const auto& c = cpu["rows"][i];
        const auto& g = gpu["rows"][i];
        const std::string where = c["mesh"].get<std::string>() + "/" +
                                  c["technique"].get<std::string>() + " " +
                                  c["parameter"].get<std::string>();
        ASSERT_EQ(c["mesh"], g["mesh"]) << "rows in the same order";
        ASSERT_EQ(c["technique"], g["technique"]);
        const auto& mc = c["metrics"];
        const auto& mg = g["metrics"];
        // Coverage against the truth: the two frames' own coverage differs on <= 0.5 % of
        // covered pixels, which moves the mismatch fraction by at most about that much.
        EXPECT_NEAR(mg["coverage_mismatch"].get<double>(), mc["coverage_mismatch"].get<double>(),
                    0.005)
            << where;
        // Mean uv error against the truth: per pixel the two errors differ by at most the
        // frames' uv difference (triangle inequality), <= 0.05 texel on >= 99 % of pixels; the
        // other 1 % and the <= 0.5 % + 0.5 % of outline pixels in only one frame's mean can
        // each move it by at most the largest error.
        const double largest = std::max(mc["uv_max"].get<double>(), mg["uv_max"].get<double>());
        EXPECT_NEAR(mg["uv_mean"].get<double>(), mc["uv_mean"].get<double>(), 0.05 + 0.02 * largest)
            << where;
        // Fetches are counted by the same shared code: a flipped stopping sample (<= 1 % of
        // pixels) changes a pixel's count by one; an outline pixel (<= 0.5 %) by all of it.
        EXPECT_NEAR(mg["mean_fetches"].get<double>(), mc["mean_fetches"].get<double>(),
                    0.01 + 0.005 * mc["max_fetches"].get<double>())
            << where;
        // The frames themselves, as written: the parity bound on colour. The PNGs' 8-bit
        // rounding alone costs nothing near it (about 59 dB).
        const ImageF cpu_image =
            load_image(out("cpu") / c["images"]["technique"].get<std::string>());
        const ImageF gpu_image =
            load_image(out("gpu") / g["images"]["technique"].get<std::string>());
        ASSERT_EQ(cpu_image.samples.size(), gpu_image.samples.size()) << where;
        EXPECT_GE(psnr(cpu_image, gpu_image), 40.0) << where;
        // The truth is ray traced on the CPU in both runs: the same image.
        EXPECT_EQ(read_text(out("cpu") / c["images"]["truth"].get<std::string>()),
                  read_text(out("gpu") / g["images"]["truth"].get<std::string>()))
            << where;
    }
}

TEST(CompareGpuFlags, UnknownBackendIsAnErrorNamingTheFlag) {
    TempDir dir;
    const CliResult r =
        run_cli("compare " + kSweep + " --backend metal --out-dir " + (dir / "out").string());
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find("--backend: expected cpu or gpu, got 'metal'"), std::string::npos)
        << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line:\n" << r.err;
    EXPECT_TRUE(fs::is_empty(dir.path())) << "nothing written";
}

}  // namespace
}  // namespace parallax
