// compare on the user's own texture sets and meshes (issue 14, items 1 and 2): `--material FILE
// [--height-map FILE]`, repeated, beside the built-ins of --materials. The files are the built-in
// cobbles as `material export` writes them, so their rows must reproduce the built-in's: the EXR
// (linear albedo + height, read back exactly) to the last bit, the 8-bit sRGB albedo with its
// 16-bit height map to 0.01 texel of uv error and 0.5 dB of PSNR (the albedo's rounding, under half
// a step of 255 per channel; 16-bit heights move a hit by far less than a texel). Pairing and file
// faults are one-line errors before any work, with no output folder left behind.
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/mesh_files.hpp"
#include "support/run_cli.hpp"
#include "support/text_file.hpp"

namespace parallax {
namespace {

using testing::CliResult;
using testing::run_cli;
using testing::TempDir;

// results.csv as one map per row, by column name (no field of these rows holds a comma).
std::vector<std::map<std::string, std::string>> read_rows(const std::filesystem::path& csv) {
    std::istringstream in(testing::read_text(csv));
    std::string line;
    std::vector<std::string> header;
    std::vector<std::map<std::string, std::string>> rows;
    while (std::getline(in, line)) {
        std::vector<std::string> fields;
        std::istringstream cells(line);
        for (std::string cell; std::getline(cells, cell, ',');) {
            fields.push_back(cell);
        }
        if (header.empty()) {
            header = fields;
            continue;
        }
        std::map<std::string, std::string> row;
        for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) {
            row[header[i]] = fields[i];
        }
        rows.push_back(row);
    }
    return rows;
}

class CompareMaterialFiles : public ::testing::Test {
  protected:
    TempDir dir;
    std::filesystem::path set = dir / "set";
    std::string sweep =
        "compare --quick --techniques pom,maxmip --meshes plane --elevations 30,15 "
        "--animation-frames 0 --truth-spp 1 --size 96x54 --material-size 32 "
        "--shadow-methods own ";

    void SetUp() override {
        const CliResult r = run_cli(
            "material export --material cobbles --material-size 32 --out-dir " + set.string());
        ASSERT_EQ(r.exit_code, 0) << r.err;
        // Named by its stem: a copy, so that it is not a second "cobbles".
        std::filesystem::copy_file(set / "cobbles.exr", set / "mine.exr");
    }
};

TEST_F(CompareMaterialFiles, ExportedFilesMeasureAsTheBuiltInDoes) {
    const std::filesystem::path out = dir / "out";
    const CliResult r =
        run_cli(sweep + "--materials cobbles --material " + (set / "mine.exr").string() +
                " --material " + (set / "cobbles-albedo.png").string() + " --height-map " +
                (set / "cobbles-height.png").string() + " --out-dir " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::map<std::string, std::map<std::string, std::string>> builtin;  // by view and variant
    int exr_rows = 0, png_rows = 0;
    const auto key = [](const std::map<std::string, std::string>& row) {
        return row.at("elevation") + " " + row.at("technique") + " " + row.at("parameter");
    };
    const std::vector<std::map<std::string, std::string>> rows = read_rows(out / "results.csv");
    for (const auto& row : rows) {
        if (row.at("material") == "cobbles") {
            builtin[key(row)] = row;
        }
    }
    ASSERT_FALSE(builtin.empty());
    for (const auto& row : rows) {
        if (row.at("material") == "cobbles") {
            continue;
        }
        const auto& reference = builtin.at(key(row));
        const std::string where = row.at("material") + " " + key(row);
        if (row.at("material") == "mine") {
            ++exr_rows;
            EXPECT_EQ(row.at("uv_mean"), reference.at("uv_mean")) << where;
            EXPECT_EQ(row.at("color_psnr"), reference.at("color_psnr")) << where;
        } else {
            ASSERT_EQ(row.at("material"), "cobbles-albedo");
            ++png_rows;
            EXPECT_NEAR(std::stod(row.at("uv_mean")), std::stod(reference.at("uv_mean")), 0.01)
                << where;
            EXPECT_NEAR(std::stod(row.at("color_psnr")), std::stod(reference.at("color_psnr")), 0.5)
                << where;
        }
    }
    EXPECT_EQ(exr_rows, int(builtin.size()));
    EXPECT_EQ(png_rows, int(builtin.size()));
    EXPECT_NE(
        testing::read_text(out / "report" / "index.html").find("cobbles, mine, cobbles-albedo"),
        std::string::npos);
}

// An OBJ and a glTF of the same sphere (the OBJ's frames estimated, the glTF's tangents its
// own) with the exported texture set: both measured, and alike to 0.05 texel of uv error and
// 0.2 % of coverage, three of the ~1700 pixels the ball covers at 96x54 (their frames differ
// only at the uv seam, where the OBJ's tangents are one-sided chords, docs/meshes.md; measured:
// one pixel).
TEST_F(CompareMaterialFiles, YourOwnMeshesWithYourOwnTextureSet) {
    testing::write_obj_sphere(dir / "ball.obj", 48, 24, true);
    testing::write_gltf_sphere(dir / "ball.gltf", 48, 24);
    const std::string obj = (dir / "ball.obj").string();
    const std::string gltf = (dir / "ball.gltf").string();
    const std::filesystem::path out = dir / "meshes";
    std::string own = sweep;
    own.replace(own.find("--meshes plane"), 14, "--meshes " + obj + "," + gltf);
    const CliResult r =
        run_cli(own + " --material " + (set / "cobbles-albedo.png").string() + " --height-map " +
                (set / "cobbles-height.png").string() + " --out-dir " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::map<std::string, std::map<std::string, std::string>> by_obj;
    int gltf_rows = 0;
    const auto key = [](const std::map<std::string, std::string>& row) {
        return row.at("elevation") + " " + row.at("technique") + " " + row.at("parameter");
    };
    const std::vector<std::map<std::string, std::string>> rows = read_rows(out / "results.csv");
    for (const auto& row : rows) {
        if (row.at("mesh") == obj) {
            by_obj[key(row)] = row;
        }
    }
    ASSERT_FALSE(by_obj.empty());
    for (const auto& row : rows) {
        if (row.at("mesh") != gltf) {
            continue;
        }
        ++gltf_rows;
        const auto& o = by_obj.at(key(row));
        EXPECT_GT(std::stod(row.at("compared_pixels")), 500.0) << key(row);
        EXPECT_NEAR(std::stod(row.at("uv_mean")), std::stod(o.at("uv_mean")), 0.05) << key(row);
        EXPECT_NEAR(std::stod(row.at("coverage_mismatch")), std::stod(o.at("coverage_mismatch")),
                    2e-3)
            << key(row);
    }
    EXPECT_EQ(gltf_rows, int(by_obj.size()));
}

TEST_F(CompareMaterialFiles, PairingAndFileFaultsAreOneLineErrors) {
    const std::string albedo = (set / "cobbles-albedo.png").string();
    const std::string height = (set / "cobbles-height.png").string();
    const std::pair<std::string, std::string> cases[] = {
        {"--height-map " + height + " --material " + albedo,
         "--height-map '" + height + "': expected it right after the --material FILE"},
        {"--material " + albedo + " --height-map " + height + " --height-map " + height,
         "one per material"},
        {"--material " + (dir / "absent.png").string(),
         "--material: no such file '" + (dir / "absent.png").string() + "'"},
        {"--material " + albedo + " --height-map " + (dir / "absent.png").string(),
         "--height-map: no such file"},
        {"--materials cobbles --material " + (set / "cobbles.exr").string(),
         "--material: two materials are named 'cobbles'"},
        {"--depth-map", "--depth-map applies to the height data of --material FILE"},
    };
    int index = 0;
    for (const auto& [flags, message] : cases) {
        const std::filesystem::path out = dir / ("out" + std::to_string(index++));
        const CliResult r = run_cli(sweep + flags + " --out-dir " + out.string());
        EXPECT_EQ(r.exit_code, 1) << flags;
        EXPECT_NE(r.err.find(message), std::string::npos) << flags << "\n" << r.err;
        EXPECT_FALSE(std::filesystem::exists(out)) << flags;
    }
}

}  // namespace
}  // namespace parallax
