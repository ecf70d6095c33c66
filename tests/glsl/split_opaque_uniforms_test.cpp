// split_opaque_struct_uniforms (src/export/split_opaque_uniforms.hpp) on a small shader that
// glslangValidator compiles here: a uniform struct holding samplers two levels deep, read
// member by member, becomes one variable per member read, the samplers keep their bindings
// (the struct's plus their index among its samplers), and the module stays valid SPIR-V.
// A struct passed whole (to a function, before any inlining) is refused with the reason.
#include <cstring>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <spirv-tools/libspirv.hpp>

#include "core/error.hpp"
#include "export/split_opaque_uniforms.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace parallax {
namespace {

// glslangValidator's SPIR-V for OpenGL of one fragment shader.
std::vector<std::uint32_t> compile(const std::string& source) {
    const testing::TempDir dir;
    std::ofstream(dir / "shader.frag") << source;
    const testing::ProcessResult r = testing::run_command(
        std::string(GLSLANG_VALIDATOR) + " -G --target-env opengl --aml --amb -o " +
        (dir / "shader.spv").string() + " " + (dir / "shader.frag").string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(dir / "shader.spv", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<std::uint32_t> words(bytes.size() / 4);
    std::memcpy(words.data(), bytes.data(), words.size() * 4);
    return words;
}

std::string disassemble(const std::vector<std::uint32_t>& words) {
    spvtools::SpirvTools tools(SPV_ENV_UNIVERSAL_1_0);
    std::string text;
    EXPECT_TRUE(tools.Disassemble(words, &text, SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES));
    return text;
}

const char* const kNestedSamplers = R"(#version 450
struct Inner { sampler2D tex; float scale; };
struct Data { sampler2D first; Inner inner; sampler3D unused; vec2 offset; };
uniform Data u_data;
layout(location = 0) out vec4 o_color;
void main() {
    o_color = texture(u_data.first, u_data.offset) +
              u_data.inner.scale * texture(u_data.inner.tex, vec2(0.5));
}
)";

TEST(SplitOpaqueUniforms, EveryMemberReadBecomesAVariableWithItsBinding) {
    const std::vector<std::uint32_t> words = compile(kNestedSamplers);
    // GLSL gives a struct no binding; glslang's automatic one is the base.
    std::smatch base;
    const std::string original = disassemble(words);
    ASSERT_TRUE(std::regex_search(original, base, std::regex("OpDecorate %u_data Binding (\\d+)")))
        << original;
    const int binding = std::stoi(base[1]);
    const std::vector<std::uint32_t> split = split_opaque_struct_uniforms(words);
    const std::string text = disassemble(split);

    spvtools::SpirvTools tools(SPV_ENV_UNIVERSAL_1_0);
    std::string messages;
    tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t&,
                                 const char* m) { messages += std::string(m) + "\n"; });
    EXPECT_TRUE(tools.Validate(split)) << messages << text;

    // The samplers: first is the struct's sampler 0, inner.tex its sampler 1; `unused` (sampler
    // 2) is never read, so it gets no variable.
    EXPECT_NE(text.find("OpDecorate %u_data_first Binding " + std::to_string(binding)),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("OpDecorate %u_data_inner_tex Binding " + std::to_string(binding + 1)),
              std::string::npos)
        << text;
    EXPECT_EQ(text.find("u_data_unused"), std::string::npos) << text;
    // The plain members are uniforms of their own; the struct's variable is gone.
    EXPECT_TRUE(std::regex_search(text, std::regex("%u_data_offset = OpVariable")));
    EXPECT_TRUE(std::regex_search(text, std::regex("%u_data_inner_scale = OpVariable")));
    EXPECT_EQ(text.find("%u_data = OpVariable"), std::string::npos) << text;
    EXPECT_EQ(text.find("OpName %u_data \""), std::string::npos) << text;
}

TEST(SplitOpaqueUniforms, AModuleWithoutSuchUniformsPassesUnchanged) {
    const std::vector<std::uint32_t> words = compile(R"(#version 450
layout(binding = 0) uniform sampler2D u_tex;
layout(location = 0) out vec4 o_color;
void main() { o_color = texture(u_tex, vec2(0.5)); }
)");
    EXPECT_EQ(split_opaque_struct_uniforms(words), words);
}

TEST(SplitOpaqueUniforms, AStructPassedWholeIsRefusedWithTheReason) {
    // Without the legalization's inlining the function takes a pointer to the whole struct.
    const std::vector<std::uint32_t> words = compile(R"(#version 450
struct Data { sampler2D tex; float scale; };
uniform Data u_data;
layout(location = 0) out vec4 o_color;
vec4 read(Data d) { return d.scale * texture(d.tex, vec2(0.5)); }
void main() { o_color = read(u_data); }
)");
    try {
        split_opaque_struct_uniforms(words);
        ADD_FAILURE() << "a whole use was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("'u_data' is used whole"), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace parallax
