// compare --<kind>-table FILE measures a table the user baked (another rank, size or refit of
// vdm's, say) against truth instead of the cache's: render's flag, for the one material a
// table holds. The file is read, not the cache (no bake appears there), the results record it,
// and a table of another material, a sweep of several materials or one that no variant reads
// is an error that leaves no output.
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bake/vdm_file.hpp"
#include "bake/vdm_textures.hpp"
#include "support/run_cli.hpp"
#include "support/text_file.hpp"

namespace parallax {
namespace {

using testing::CliResult;
using testing::run_cli;
using testing::TempDir;

const std::string kTiny =
    "compare --meshes plane --size 32x18 --animation-frames 0 --shadow-methods own "
    "--elevations 30 ";

// A small vdm table of grates at 32² (16² texels, rank 8: not the quick preset's 64² rank 16).
std::filesystem::path bake_grates_table(const TempDir& dir) {
    const std::filesystem::path table = dir / "grates32.vdm";
    const CliResult r = run_cli(
        "bake vdm --material grates --material-size 32 --table-size 16 "
        "--rank 8 --azimuths 8 --out " +
        table.string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return table;
}

// compare's vdm on grates at `material_size` with that table, into dir/c, the cache in dir.
CliResult compare_with_table(const TempDir& dir, const std::filesystem::path& table,
                             int material_size) {
    setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
    return run_cli(kTiny + "--techniques vdm --materials grates --material-size " +
                   std::to_string(material_size) + " --vdm-table " + table.string() +
                   " --out-dir " + (dir / "c").string());
}

TEST(CompareTables, MeasuresTheGivenTable) {
    TempDir dir;
    const std::filesystem::path table = bake_grates_table(dir);
    const CliResult r = compare_with_table(dir, table, 32);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // Read from the file: the sweep baked nothing into the cache.
    EXPECT_FALSE(std::filesystem::exists(dir / "cache" / "parallax" / "vdm"));
    const nlohmann::json spec =
        nlohmann::json::parse(testing::read_text(dir / "c" / "results.json"))["spec"];
    EXPECT_EQ(spec["table_files"]["vdm"], table.string());
    EXPECT_FALSE(spec.contains("vdm_table")) << "the cache's layout would describe another table";
    // Every vdm row's baked-data bytes are the file's table's textures.
    const double stored =
        double(gpu_bytes(make_vdm_textures(read_vdm_file(table), vdm_file_material_hash(table))));
    std::istringstream csv(testing::read_text(dir / "c" / "results.csv"));
    std::string line;
    std::getline(csv, line);  // header
    int rows = 0;
    while (std::getline(csv, line)) {
        const std::size_t last = line.rfind(',');  // bake_seconds, after baked_bytes
        const std::size_t before = line.rfind(',', last - 1);
        EXPECT_EQ(std::stod(line.substr(before + 1, last - before - 1)), stored) << line;
        ++rows;
    }
    EXPECT_GE(rows, 2);  // vdm and vdm shadows
}

TEST(CompareTables, ATableOfAnotherMaterialIsAnError) {
    TempDir dir;
    const std::filesystem::path table = bake_grates_table(dir);
    // The material hash includes its size: grates at 16² is another material.
    const CliResult r = compare_with_table(dir, table, 16);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("'" + table.string() + "' was baked from material"), std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "c"));
}

TEST(CompareTables, NeedsOneMaterialAndAVariantThatReadsIt) {
    TempDir dir;
    const std::filesystem::path table = dir / "any.vdm";
    testing::write_text(table, "not read: the flags are checked first");
    const std::string out = " --out-dir " + (dir / "c").string();
    const CliResult two = run_cli(kTiny + "--techniques vdm --materials grates,bricks " +
                                  "--vdm-table " + table.string() + out);
    EXPECT_EQ(two.exit_code, 1);
    EXPECT_NE(two.err.find("--vdm-table: a table holds one material's data, and the sweep "
                           "measures 2 (grates, bricks)"),
              std::string::npos)
        << two.err;
    // vdm reads a table, but not a cone map.
    const CliResult unread = run_cli(
        kTiny + "--techniques pom,vdm --materials grates --cone-table " + table.string() + out);
    EXPECT_EQ(unread.exit_code, 1);
    EXPECT_NE(unread.err.find("--cone-table: no variant of the sweep reads it (it is read by "
                              "cone)"),
              std::string::npos)
        << unread.err;
    const CliResult horizon = run_cli(kTiny + "--techniques pom --materials grates " +
                                      "--horizon-table " + table.string() + out);
    EXPECT_EQ(horizon.exit_code, 1);
    EXPECT_NE(horizon.err.find("(it is read by --shadow-methods horizon)"), std::string::npos)
        << horizon.err;
    const CliResult missing = run_cli(kTiny + "--techniques vdm --materials grates " +
                                      "--vdm-table " + (dir / "none.vdm").string() + out);
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_NE(missing.err.find("--vdm-table: no such file"), std::string::npos) << missing.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "c"));
}

}  // namespace
}  // namespace parallax
