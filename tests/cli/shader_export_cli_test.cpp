// `parallax export` from the command line: a WebGL2 and an HLSL shader each written as one file,
// and its faults as one-line errors that write nothing (an unknown language, truth has no
// shader, a file name that does not fit the language).
#include <filesystem>

#include <gtest/gtest.h>

#include "support/run_cli.hpp"
#include "support/text_file.hpp"

namespace parallax {
namespace {

using testing::CliResult;
using testing::run_cli;
using testing::TempDir;

TEST(ShaderExportCli, AWebGl2ShaderIsOneFile) {
    const TempDir dir;
    const std::filesystem::path out = dir / "relief.glsl";
    const CliResult r = run_cli("export --technique relief --lang glsl-es --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("relief fragment shader, glsl-es"), std::string::npos) << r.out;
    EXPECT_EQ(testing::read_text(out).rfind("#version 300 es\n", 0), 0u);
}

TEST(ShaderExportCli, AnHlslShaderIsOneFile) {
    const TempDir dir;
    const std::filesystem::path out = dir / "cone.hlsl";
    const CliResult r = run_cli("export --technique cone --lang hlsl --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("cone fragment shader, hlsl"), std::string::npos) << r.out;
    EXPECT_NE(testing::read_text(out).find("Texture2D<float4> u_baked_cone_cones : register(t6)"),
              std::string::npos);
}

TEST(ShaderExportCli, FaultsAreOneLineErrorsAndWriteNothing) {
    const TempDir dir;
    const std::pair<std::string, std::string> cases[] = {
        {"--lang wgsl --out " + (dir / "a.glsl").string(), "--lang: expected glsl, glsl-es"},
        {"--lang msl --out " + (dir / "a.glsl").string(), "--out: expected a .metal file name"},
        {"--technique truth --out " + (dir / "a.glsl").string(), "has no GPU shader"},
        {"--out " + (dir / "a.frag").string(), "--out: expected a .glsl file name"},
        {"--stage geometry --out " + (dir / "a.glsl").string(),
         "--stage: expected fragment or vertex"},
    };
    for (const auto& [flags, message] : cases) {
        const CliResult r = run_cli("export " + flags);
        EXPECT_EQ(r.exit_code, 1) << flags;
        EXPECT_NE(r.err.find(message), std::string::npos) << flags << "\n" << r.err;
    }
    EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

}  // namespace
}  // namespace parallax
