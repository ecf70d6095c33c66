#include "export/shader_export.hpp"

#include <mutex>
#include <vector>

#include <fmt/format.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <spirv_cross/spirv_cross_c.h>

#include "core/error.hpp"
#include "core/shader_sources.hpp"

namespace parallax {
namespace {

constexpr ShaderLanguage kLanguages[] = {ShaderLanguage::glsl, ShaderLanguage::glsl_es};

// glslang's process-wide state, set up once (its InitializeProcess is not thread-safe).
void initialize_glslang() {
    static std::once_flag once;
    std::call_once(once, [] { glslang::InitializeProcess(); });
}

// The assembled GLSL 4.50 as SPIR-V for OpenGL (loose uniforms get locations and bindings),
// with debug names kept so the cross-compiled source reads with parallax's names.
std::vector<unsigned> compile_to_spirv(const AssembledGlsl& glsl, ShaderStage stage) {
    initialize_glslang();
    const EShLanguage language = stage == ShaderStage::fragment ? EShLangFragment : EShLangVertex;
    glslang::TShader shader(language);
    const char* text = glsl.source.c_str();
    shader.setStrings(&text, 1);
    shader.setEnvInput(glslang::EShSourceGlsl, language, glslang::EShClientOpenGL, 450);
    shader.setEnvClient(glslang::EShClientOpenGL, glslang::EShTargetOpenGL_450);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
    shader.setAutoMapLocations(true);
    shader.setAutoMapBindings(true);
    if (!shader.parse(GetDefaultResources(), 450, false, EShMsgDefault)) {
        throw Error("export: glslang refused the assembled GLSL: " +
                    glsl.name_files_in_log(shader.getInfoLog()));
    }
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(EShMsgDefault) || !program.mapIO()) {
        throw Error(std::string("export: glslang could not link the shader: ") +
                    program.getInfoLog());
    }
    std::vector<unsigned> spirv;
    glslang::SpvOptions options;
    options.generateDebugInfo = false;
    options.stripDebugInfo = false;  // OpName: parallax's names in the output
    glslang::GlslangToSpv(*program.getIntermediate(language), spirv, &options);
    return spirv;
}

// SPIR-V as GLSL ES 3.00 through SPIRV-Cross's C API, one context per call.
std::string cross_compile_to_es(const std::vector<unsigned>& spirv) {
    spvc_context context = nullptr;
    if (spvc_context_create(&context) != SPVC_SUCCESS) {
        throw Error("export: SPIRV-Cross could not start");
    }
    const auto fail = [&](const char* what) {
        const std::string message = fmt::format("export: SPIRV-Cross {}: {}", what,
                                                spvc_context_get_last_error_string(context));
        spvc_context_destroy(context);
        throw Error(message);
    };
    spvc_parsed_ir ir = nullptr;
    if (spvc_context_parse_spirv(context, spirv.data(), spirv.size(), &ir) != SPVC_SUCCESS) {
        fail("could not read the SPIR-V");
    }
    spvc_compiler compiler = nullptr;
    spvc_compiler_options options = nullptr;
    if (spvc_context_create_compiler(context, SPVC_BACKEND_GLSL, ir,
                                     SPVC_CAPTURE_MODE_TAKE_OWNERSHIP, &compiler) != SPVC_SUCCESS ||
        spvc_compiler_create_compiler_options(compiler, &options) != SPVC_SUCCESS) {
        fail("could not set up");
    }
    spvc_compiler_options_set_bool(options, SPVC_COMPILER_OPTION_GLSL_ES, SPVC_TRUE);
    spvc_compiler_options_set_uint(options, SPVC_COMPILER_OPTION_GLSL_VERSION, 300);
    spvc_compiler_install_compiler_options(compiler, options);
    const char* source = nullptr;
    if (spvc_compiler_compile(compiler, &source) != SPVC_SUCCESS) {
        fail("could not write the shader");
    }
    std::string result = source;
    spvc_context_destroy(context);
    return result;
}

}  // namespace

const char* shader_language_name(ShaderLanguage language) {
    return language == ShaderLanguage::glsl ? "glsl" : "glsl-es";
}

ShaderLanguage shader_language_from_name(const std::string& name, const std::string& where) {
    for (const ShaderLanguage l : kLanguages) {
        if (name == shader_language_name(l)) {
            return l;
        }
    }
    if (name == "hlsl" || name == "msl") {
        throw Error(where + ": " + name +
                    " is not offered yet: it allows no textures inside structs, and the shared "
                    "code passes its baked data as structs of samplers (docs/integration.md); "
                    "glsl and glsl-es are");
    }
    throw Error(where + ": expected glsl or glsl-es, got '" + name + "'");
}

const char* shader_language_extension(ShaderLanguage) {
    return ".glsl";
}

const char* shader_stage_name(ShaderStage stage) {
    return stage == ShaderStage::fragment ? "fragment" : "vertex";
}

ShaderStage shader_stage_from_name(const std::string& name, const std::string& where) {
    if (name == "fragment" || name == "vertex") {
        return name == "fragment" ? ShaderStage::fragment : ShaderStage::vertex;
    }
    throw Error(where + ": expected fragment or vertex, got '" + name + "'");
}

std::string export_shader(Technique technique, const ShaderExportOptions& o) {
    const TechniqueInfo& info = technique_info(technique);
    if (!info.shared_shader) {
        throw Error(std::string("--technique: '") + info.name +
                    "' has no GPU shader (truth is ray traced on the CPU)");
    }
    std::string defines = technique_defines(technique);
    if (o.pixel_depth_offset) {
        defines += kPixelDepthOffsetDefine;
    }
    if (o.language == ShaderLanguage::glsl_es) {
        defines += "#define NO_FINE_DERIVATIVES 1\n";
    }
    const AssembledGlsl glsl = assemble_glsl(
        defines, {o.stage == ShaderStage::fragment ? "glsl/render.frag" : "glsl/render.vert"});
    const std::string header = fmt::format(
        "// parallax {} {} shader, {} ({}), exported by `parallax export`: docs/integration.md\n"
        "// describes its inputs, uniforms and outputs.\n",
        info.name, shader_stage_name(o.stage), shader_language_name(o.language), info.paper);
    if (o.language == ShaderLanguage::glsl) {
        // #version must stay the first line.
        const std::size_t end = glsl.source.find('\n') + 1;
        return glsl.source.substr(0, end) + header + glsl.source.substr(end);
    }
    const std::string es = cross_compile_to_es(compile_to_spirv(glsl, o.stage));
    const std::size_t end = es.find('\n') + 1;
    return es.substr(0, end) + header + es.substr(end);
}

}  // namespace parallax
