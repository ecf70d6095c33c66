// `parallax material export`: a built-in material as files that render as the built-in does.
// The EXR reads back bit for bit (the same material hash, the same picture); the PNG pair to
// within its quantisation, the normal map as the heights' normals; a file of the same name that
// the command did not write is refused and kept; a bad material is one line and leaves no folder.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/image_io.hpp"
#include "support/run_cli.hpp"

namespace parallax {
namespace {

using testing::CliResult;
using testing::read_text;
using testing::run_cli;
using testing::TempDir;

// The sidecar's material hash, as text.
std::string material_hash(const std::filesystem::path& sidecar) {
    const std::string text = read_text(sidecar);
    const std::size_t at = text.find("\"hash\"");
    return at == std::string::npos ? "" : text.substr(at, text.find_first_of(",}", at) - at);
}

class MaterialExport : public ::testing::Test {
  protected:
    TempDir dir;
    std::filesystem::path out = dir / "cobbles";

    void SetUp() override {
        const CliResult r = run_cli(
            "material export --material cobbles --material-size 32 --out-dir " + out.string());
        ASSERT_EQ(r.exit_code, 0) << r.err;
        EXPECT_NE(r.out.find("cobbles, 32 x 32 texels"), std::string::npos) << r.out;
    }

    void render(const std::string& name, const std::string& material) {
        const CliResult r = run_cli("render --technique pom --size 64x36 " + material + " --out " +
                                    (dir / (name + ".png")).string());
        ASSERT_EQ(r.exit_code, 0) << r.err;
    }
};

TEST_F(MaterialExport, TheExrReadsBackExactly) {
    render("builtin", "--material cobbles --material-size 32");
    render("exr", "--material " + (out / "cobbles.exr").string());
    EXPECT_FALSE(material_hash(dir / "builtin.json").empty());
    EXPECT_EQ(material_hash(dir / "exr.json"), material_hash(dir / "builtin.json"));
    EXPECT_EQ(read_text(dir / "exr.png"), read_text(dir / "builtin.png"));
}

// 8-bit sRGB albedo is within half a code of the built-in's, a 16-bit height moves the hit by
// 1/65536 of the depth at most: the pictures differ by at most 2 codes of 255 (measured: 1).
TEST_F(MaterialExport, ThePngPairRendersTheSameToItsQuantisation) {
    render("builtin", "--material cobbles --material-size 32");
    render("pngs", "--material " + (out / "cobbles-albedo.png").string() + " --height-map " +
                       (out / "cobbles-height.png").string());
    const ImageF a = load_image(dir / "builtin.png");
    const ImageF b = load_image(dir / "pngs.png");
    ASSERT_EQ(a.samples.size(), b.samples.size());
    float largest = 0.0f;
    for (std::size_t i = 0; i < a.samples.size(); ++i) {
        largest = std::max(largest, std::abs(a.samples[i] - b.samples[i]));
    }
    std::printf("largest difference %.1f codes of 255\n", double(largest) * 255.0);
    EXPECT_LE(largest, 2.0f / 255.0f + 1e-6f);
}

// <name>-normal.png holds the heights' own normals at the default depth: as --normal-map it
// shades pom's picture as the heights do, to the map's 16-bit rounding and the normalisation
// before rather than after filtering (tests/render/normal_map_test.cpp measures that closer).
TEST_F(MaterialExport, TheNormalMapIsTheHeightsOwn) {
    render("heights", "--material " + (out / "cobbles.exr").string());
    render("normals", "--material " + (out / "cobbles.exr").string() + " --normal-map " +
                          (out / "cobbles-normal.png").string());
    const ImageF a = load_image(dir / "heights.png");
    const ImageF b = load_image(dir / "normals.png");
    ASSERT_EQ(a.samples.size(), b.samples.size());
    std::size_t close = 0;
    for (std::size_t i = 0; i < a.samples.size(); ++i) {
        close += std::abs(a.samples[i] - b.samples[i]) <= 3.0f / 255.0f + 1e-6f;
    }
    const double share = double(close) / double(a.samples.size());
    std::printf("within 3 codes: %.4f of the samples\n", share);
    EXPECT_GT(share, 0.9);  // measured 0.967 of the samples
}

TEST_F(MaterialExport, AFileItDidNotWriteIsKept) {
    // Its own files it replaces.
    EXPECT_EQ(
        run_cli("material export --material cobbles --material-size 32 --out-dir " + out.string())
            .exit_code,
        0);
    const std::filesystem::path other = dir / "other";
    std::filesystem::create_directories(other);
    std::ofstream(other / "cobbles.exr") << "mine";
    const CliResult r = run_cli("material export --material cobbles --material-size 32 --out-dir " +
                                other.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("cobbles.exr"), std::string::npos) << r.err;
    EXPECT_EQ(read_text(other / "cobbles.exr"), "mine");
    EXPECT_FALSE(std::filesystem::exists(other / "cobbles-albedo.png"));
}

TEST_F(MaterialExport, ABadMaterialIsOneLineAndNoFolder) {
    const CliResult r =
        run_cli("material export --material nope --out-dir " + (dir / "nope").string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("neither a built-in material"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "nope"));
}

}  // namespace
}  // namespace parallax
