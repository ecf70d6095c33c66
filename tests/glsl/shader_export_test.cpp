// `parallax export` (src/export/shader_export.hpp): every technique's fragment stage and the
// vertex stage compile in Khronos' reference front end (glslangValidator): GLSL 4.50 and GLSL ES
// 3.00 as GLSL, HLSL through its HLSL front end (-D). The ES and HLSL texts are SPIRV-Cross's
// writing of glslang's SPIR-V, so this also proves the round trip keeps a valid shader. Metal
// has no compiler on Debian: its text is checked for what the split promises (no texture inside
// a struct) and the entry point. The depth write follows --pixel-depth-offset, the technique's
// own function keeps its name in the ES text (SPIR-V's debug names), and in HLSL every baked
// texture a technique reads sits at its data kind's texture unit.
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include <gtest/gtest.h>

#include "core/data_kinds.hpp"
#include "core/error.hpp"
#include "core/techniques.hpp"
#include "export/shader_export.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace parallax {
namespace {

// glslangValidator on `source` as a `stage` ("frag", "vert") shader; its exit status and log.
// HLSL goes through the HLSL front end to SPIR-V, from the entry point SPIRV-Cross names main.
testing::ProcessResult validate(const testing::TempDir& dir, const std::string& name,
                                const std::string& source, const std::string& stage,
                                ShaderLanguage language) {
    const bool hlsl = language == ShaderLanguage::hlsl;
    const std::filesystem::path file = dir / (name + (hlsl ? ".hlsl" : "." + stage));
    std::ofstream(file, std::ios::binary) << source;
    return testing::run_command(std::string(GLSLANG_VALIDATOR) + (hlsl ? " -D -V -e main" : "") +
                                " -S " + stage + " " + file.string());
}

// The lines of a Metal text that mention a texture type outside the entry point's parameters.
int metal_textures_outside_parameters(const std::string& source) {
    const std::regex texture("texture(2d|3d|2d_array)<");
    int count = 0;
    std::istringstream lines(source);
    for (std::string line; std::getline(lines, line);) {
        if (std::regex_search(line, texture) && line.find(" main0(") == std::string::npos) {
            ++count;
        }
    }
    return count;
}

TEST(ShaderExport, EveryTechniqueCompilesInEveryLanguage) {
    const testing::TempDir dir;
    for (const ShaderLanguage language : {ShaderLanguage::glsl, ShaderLanguage::glsl_es,
                                          ShaderLanguage::hlsl, ShaderLanguage::msl}) {
        const std::string lang = shader_language_name(language);
        for (const TechniqueInfo& t : shader_techniques()) {
            const std::string source = export_shader(t.id, {.language = language});
            const std::string name = lang + "-" + t.name;
            EXPECT_NE(source.find("// parallax " + std::string(t.name) + " fragment shader"),
                      std::string::npos)
                << name;
            if (language == ShaderLanguage::msl) {
                EXPECT_EQ(metal_textures_outside_parameters(source), 0) << name << ":\n" << source;
                EXPECT_NE(source.find("fragment main0_out main0("), std::string::npos) << name;
                EXPECT_NE(source.find("[[depth(any)]]"), std::string::npos) << name;
                continue;
            }
            const testing::ProcessResult r = validate(dir, name, source, "frag", language);
            EXPECT_EQ(r.exit_code, 0) << name << ":\n" << r.output;
            if (language == ShaderLanguage::hlsl) {
                EXPECT_NE(source.find("SV_Depth"), std::string::npos) << name;
                for (const DataKindInfo& k : all_data_kinds()) {
                    if (t.reads(k.id)) {
                        const std::regex slot(fmt::format("u_baked_{}_\\w+ : register\\(t{}\\)",
                                                          k.glsl_member, k.first_texture_unit));
                        EXPECT_TRUE(std::regex_search(source, slot)) << name << ": " << k.name;
                    }
                }
                continue;
            }
            const std::string version =
                language == ShaderLanguage::glsl ? "#version 450 core\n" : "#version 300 es\n";
            EXPECT_EQ(source.rfind(version, 0), 0u) << name;
            EXPECT_NE(source.find(t.glsl_function), std::string::npos) << name;
            EXPECT_NE(source.find("gl_FragDepth"), std::string::npos) << name;
        }
        const std::string vertex =
            export_shader(Technique::pom, {.language = language, .stage = ShaderStage::vertex});
        if (language != ShaderLanguage::msl) {
            const testing::ProcessResult r =
                validate(dir, lang + "-vertex", vertex, "vert", language);
            EXPECT_EQ(r.exit_code, 0) << lang << " vertex:\n" << r.output;
        } else {
            EXPECT_NE(vertex.find("vertex main0_out main0("), std::string::npos) << vertex;
        }
    }
}

TEST(ShaderExport, TheDepthWriteFollowsThePixelDepthOffset) {
    for (const ShaderLanguage language : {ShaderLanguage::glsl, ShaderLanguage::glsl_es,
                                          ShaderLanguage::hlsl, ShaderLanguage::msl}) {
        const std::string source =
            export_shader(Technique::pom, {.language = language, .pixel_depth_offset = false});
        // The GLSL keeps the #ifdef'd text; what must be gone is the write in the compiled form.
        const char* write = language == ShaderLanguage::glsl      ? "#define PIXEL_DEPTH_OFFSET"
                            : language == ShaderLanguage::glsl_es ? "gl_FragDepth"
                            : language == ShaderLanguage::hlsl    ? "SV_Depth"
                                                                  : "[[depth(";
        EXPECT_EQ(source.find(write), std::string::npos) << shader_language_name(language);
    }
}

TEST(ShaderExport, AnUnknownLanguageAndTruthAreRefused) {
    try {
        shader_language_from_name("wgsl", "--lang");
        ADD_FAILURE() << "wgsl was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("--lang: expected glsl, glsl-es, hlsl or msl"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW(export_shader(Technique::truth, {}), Error);
}

}  // namespace
}  // namespace parallax
