// `parallax mesh export`: a built-in shape as an OBJ that `render --mesh FILE` draws (the
// README's own-mesh example runs as written), and its faults as one-line errors with nothing
// written: a name that is not an .obj, an input as the output, an unknown mesh.
#include <filesystem>

#include <gtest/gtest.h>

#include "support/run_cli.hpp"
#include "support/text_file.hpp"

namespace parallax {
namespace {

using testing::CliResult;
using testing::run_cli;
using testing::TempDir;

TEST(MeshExportCli, AnExportedShapeRendersAsAMeshFile) {
    const TempDir dir;
    const std::filesystem::path obj = dir / "torus.obj";
    CliResult r = run_cli("mesh export --mesh torus --segments 16 --out " + obj.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("torus: "), std::string::npos) << r.out;
    EXPECT_EQ(testing::read_text(obj).rfind("# parallax mesh export: torus", 0), 0u);
    r = run_cli("render --mesh " + obj.string() +
                " --uv-tiling 4 --material-size 64 --size 64x36 "
                "--out " +
                (dir / "torus.png").string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir / "torus.png"));
}

TEST(MeshExportCli, FaultsAreOneLineErrorsAndWriteNothing) {
    const TempDir dir;
    const std::filesystem::path obj = dir / "torus.obj";
    ASSERT_EQ(run_cli("mesh export --mesh torus --out " + obj.string()).exit_code, 0);
    const std::string before = testing::read_text(obj);
    const std::pair<std::string, std::string> cases[] = {
        {"--mesh sphere --out " + (dir / "s.ply").string(), "--out: expected a .obj file name"},
        {"--mesh " + obj.string() + " --out " + obj.string(),
         "parallax never overwrites its inputs"},
        {"--mesh teapot --out " + (dir / "t.obj").string(), "--mesh: mesh 'teapot': unknown shape"},
        {"--mesh sphere --segments 2 --out " + (dir / "t.obj").string(), "--segments: expected"},
    };
    for (const auto& [flags, message] : cases) {
        const CliResult r = run_cli("mesh export " + flags);
        EXPECT_EQ(r.exit_code, 1) << flags;
        EXPECT_NE(r.err.find(message), std::string::npos) << flags << "\n" << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "s.ply"));
    EXPECT_FALSE(std::filesystem::exists(dir / "t.obj"));
    EXPECT_EQ(testing::read_text(obj), before);
}

}  // namespace
}  // namespace parallax
