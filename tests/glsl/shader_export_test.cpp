// `parallax export` (src/export/shader_export.hpp): every technique's fragment stage and the
// vertex stage, in GLSL 4.50 and GLSL ES 3.00, compile in Khronos' reference front end
// (glslangValidator); the ES one is SPIRV-Cross's writing of glslang's SPIR-V, so this also
// proves the round trip keeps a valid shader. The depth write follows --pixel-depth-offset, and
// the technique's own function keeps its name in the ES text (SPIR-V's debug names). HLSL and
// Metal are refused with the reason.
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/techniques.hpp"
#include "export/shader_export.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace parallax {
namespace {

// glslangValidator on `source` as a `stage` ("frag", "vert") shader; its exit status and log.
testing::ProcessResult validate(const testing::TempDir& dir, const std::string& name,
                                const std::string& source, const std::string& stage) {
    const std::filesystem::path file = dir / (name + "." + stage);
    std::ofstream(file, std::ios::binary) << source;
    return testing::run_command(std::string(GLSLANG_VALIDATOR) + " -S " + stage + " " +
                                file.string());
}

TEST(ShaderExport, EveryTechniqueCompilesInBothDialects) {
    const testing::TempDir dir;
    for (const ShaderLanguage language : {ShaderLanguage::glsl, ShaderLanguage::glsl_es}) {
        const std::string lang = shader_language_name(language);
        const std::string version =
            language == ShaderLanguage::glsl ? "#version 450 core\n" : "#version 300 es\n";
        for (const TechniqueInfo& t : shader_techniques()) {
            const std::string source = export_shader(t.id, {.language = language});
            const std::string name = lang + "-" + t.name;
            EXPECT_EQ(source.rfind(version, 0), 0u) << name;
            EXPECT_NE(source.find("// parallax " + std::string(t.name) + " fragment shader"),
                      std::string::npos)
                << name;
            EXPECT_NE(source.find(t.glsl_function), std::string::npos) << name;
            EXPECT_NE(source.find("gl_FragDepth"), std::string::npos) << name;
            const testing::ProcessResult r = validate(dir, name, source, "frag");
            EXPECT_EQ(r.exit_code, 0) << name << ":\n" << r.output;
        }
        const std::string vertex =
            export_shader(Technique::pom, {.language = language, .stage = ShaderStage::vertex});
        const testing::ProcessResult r = validate(dir, lang + "-vertex", vertex, "vert");
        EXPECT_EQ(r.exit_code, 0) << lang << " vertex:\n" << r.output;
    }
}

TEST(ShaderExport, TheDepthWriteFollowsThePixelDepthOffset) {
    for (const ShaderLanguage language : {ShaderLanguage::glsl, ShaderLanguage::glsl_es}) {
        const std::string source =
            export_shader(Technique::pom, {.language = language, .pixel_depth_offset = false});
        // The GLSL keeps the #ifdef'd text; what must be gone is the write in the compiled form.
        if (language == ShaderLanguage::glsl_es) {
            EXPECT_EQ(source.find("gl_FragDepth"), std::string::npos);
        } else {
            EXPECT_EQ(source.find("#define PIXEL_DEPTH_OFFSET"), std::string::npos);
        }
    }
}

TEST(ShaderExport, HlslMslAndTruthAreRefusedWithTheReason) {
    for (const std::string name : {"hlsl", "msl"}) {
        try {
            shader_language_from_name(name, "--lang");
            ADD_FAILURE() << name;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("--lang: " + name + " is not offered yet"),
                      std::string::npos)
                << e.what();
        }
    }
    EXPECT_THROW(export_shader(Technique::truth, {}), Error);
}

}  // namespace
}  // namespace parallax
