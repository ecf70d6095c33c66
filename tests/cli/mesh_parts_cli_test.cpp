// Several shapes in one mesh and the pixel depth offset from the command line: `render --mesh
// plane+sphere@0:0:0:0.5` on both backends, the sidecar recording the mesh and the depth rule,
// the truth frame's AOV file carrying the part channel; a bad mesh name or --pixel-depth-offset
// value is a one-line error naming the flag or the scene key, with no output left behind.
#include <filesystem>

#include <gtest/gtest.h>

#include "support/run_cli.hpp"
#include "support/text_file.hpp"

namespace parallax {
namespace {

using testing::CliResult;
using testing::run_cli;
using testing::TempDir;

class MeshPartsCli : public ::testing::Test {
  protected:
    TempDir dir;

    CliResult render(const std::string& name, const std::string& args) {
        return run_cli("render --material-size 64 --size 64x36 --out " +
                       (dir / (name + ".png")).string() + " " + args);
    }
};

TEST_F(MeshPartsCli, ASunkSphereRendersOnBothBackendsAndTheSidecarSaysHow) {
    for (const std::string backend : {"cpu", "gpu"}) {
        CliResult r = render(backend, "--mesh plane+sphere@0:0:0:0.5 --backend " + backend);
        ASSERT_EQ(r.exit_code, 0) << backend << ": " << r.err;
        std::string sidecar = testing::read_text(dir / (backend + ".json"));
        EXPECT_NE(sidecar.find("\"mesh\": \"plane+sphere@0:0:0:0.5\""), std::string::npos)
            << sidecar;
        EXPECT_NE(sidecar.find("\"pixel_depth_offset\": true"), std::string::npos) << sidecar;
        EXPECT_NE(sidecar.find("\"part\""), std::string::npos) << "the AOV channel list";
        r = render(backend + "_coarse",
                   "--mesh plane+sphere@0:0:0:0.5 --pixel-depth-offset 0 "
                   "--backend " +
                       backend);
        ASSERT_EQ(r.exit_code, 0) << backend << ": " << r.err;
        sidecar = testing::read_text(dir / (backend + "_coarse.json"));
        EXPECT_NE(sidecar.find("\"pixel_depth_offset\": false"), std::string::npos) << sidecar;
    }
}

TEST_F(MeshPartsCli, BadMeshNamesAndDepthRulesAreOneLineErrors) {
    CliResult r = render("teapot", "--mesh plane+teapot");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(
        r.err.find("--mesh: mesh 'plane+teapot': unknown shape 'teapot' (expected one of: "
                   "plane, cube, sphere, cylinder, torus; or a mesh file (.obj, .gltf, .glb)"),
        std::string::npos)
        << r.err;
    r = render("placed", "--mesh sphere@0:0");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("--mesh: mesh 'sphere@0:0': 'sphere@0:0' places 'sphere' with '0:0'; "
                         "expected X:Y:Z or X:Y:Z:SCALE"),
              std::string::npos)
        << r.err;
    r = render("rule", "--pixel-depth-offset 2");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("--pixel-depth-offset: expected 0 or 1, got 2"), std::string::npos)
        << r.err;
    const std::filesystem::path scene = dir / "scene.json";
    testing::write_text(scene, R"({"mesh": "cube+cube@1:1"})");
    r = render("scene", "--scene " + scene.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("'" + scene.string() + "': key 'mesh': mesh 'cube+cube@1:1'"),
              std::string::npos)
        << r.err;
    for (const std::string name : {"teapot", "placed", "rule", "scene"}) {
        EXPECT_FALSE(std::filesystem::exists(dir / (name + ".png"))) << name;
    }
    r = run_cli("compare --quick --meshes plane,plane+teapot --out-dir " + (dir / "c").string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("--meshes: mesh 'plane+teapot': unknown shape 'teapot'"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "c"));
}

}  // namespace
}  // namespace parallax
