#include "export/shader_export.hpp"

#include <mutex>
#include <vector>

#include <fmt/format.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <spirv_cross/spirv_cross_c.h>
#include <spirv-tools/optimizer.hpp>

#include "core/error.hpp"
#include "core/shader_sources.hpp"
#include "export/split_opaque_uniforms.hpp"

namespace parallax {
namespace {

constexpr ShaderLanguage kLanguages[] = {ShaderLanguage::glsl, ShaderLanguage::glsl_es,
                                         ShaderLanguage::hlsl, ShaderLanguage::msl};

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

// HLSL and Metal hold no samplers in structs, as parameters or as uniforms. SPIRV-Tools'
// legalization passes (the ones DXC and glslang run on HLSL that keeps textures in structs)
// inline every function, so the struct parameters go and every read of the baked data becomes
// an access chain from `u_baked` itself; split_opaque_struct_uniforms then gives each of its
// members a variable of its own. The module is not validated first: OpenGL's loose uniforms
// hold bools, which the validator's Vulkan-minded rule refuses and both back ends accept.
std::vector<unsigned> flatten_for_hlsl_and_msl(const std::vector<unsigned>& spirv) {
    // One optimizer run; `what` names it in the error, with SPIRV-Tools' own messages.
    const auto run = [](const std::vector<unsigned>& in, const char* what, const auto& add_passes) {
        spvtools::Optimizer optimizer(SPV_ENV_UNIVERSAL_1_0);
        std::string messages;
        optimizer.SetMessageConsumer(
            [&](spv_message_level_t, const char*, const spv_position_t&, const char* message) {
                messages += std::string(message) + "\n";
            });
        add_passes(optimizer);
        spvtools::OptimizerOptions options;
        options.set_run_validator(false);
        std::vector<unsigned> out;
        if (!optimizer.Run(in.data(), in.size(), &out, options)) {
            throw Error(std::string("export: SPIRV-Tools could not ") + what + ": " + messages);
        }
        return out;
    };
    const std::vector<unsigned> legal =
        run(spirv, "legalize the shader", [](auto& o) { o.RegisterLegalizationPasses(); });
    // The split leaves the struct types unused; dead-code elimination takes them away, so the
    // output declares no struct of textures.
    return run(split_opaque_struct_uniforms(legal), "tidy the split shader",
               [](auto& o) { o.RegisterPass(spvtools::CreateAggressiveDCEPass()); });
}

// SPIR-V as GLSL ES 3.00, HLSL (shader model 5.0) or Metal (MSL 2.0) through SPIRV-Cross's C
// API, one context per call.
std::string cross_compile(const std::vector<unsigned>& spirv, ShaderLanguage language) {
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
    const spvc_backend backend = language == ShaderLanguage::hlsl  ? SPVC_BACKEND_HLSL
                                 : language == ShaderLanguage::msl ? SPVC_BACKEND_MSL
                                                                   : SPVC_BACKEND_GLSL;
    spvc_compiler compiler = nullptr;
    spvc_compiler_options options = nullptr;
    if (spvc_context_create_compiler(context, backend, ir, SPVC_CAPTURE_MODE_TAKE_OWNERSHIP,
                                     &compiler) != SPVC_SUCCESS ||
        spvc_compiler_create_compiler_options(compiler, &options) != SPVC_SUCCESS) {
        fail("could not set up");
    }
    if (language == ShaderLanguage::glsl_es) {
        spvc_compiler_options_set_bool(options, SPVC_COMPILER_OPTION_GLSL_ES, SPVC_TRUE);
        spvc_compiler_options_set_uint(options, SPVC_COMPILER_OPTION_GLSL_VERSION, 300);
    } else if (language == ShaderLanguage::hlsl) {
        spvc_compiler_options_set_uint(options, SPVC_COMPILER_OPTION_HLSL_SHADER_MODEL, 50);
    } else {
        spvc_compiler_options_set_uint(options, SPVC_COMPILER_OPTION_MSL_VERSION,
                                       SPVC_MAKE_MSL_VERSION(2, 0, 0));
    }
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
    switch (language) {
        case ShaderLanguage::glsl:
            return "glsl";
        case ShaderLanguage::glsl_es:
            return "glsl-es";
        case ShaderLanguage::hlsl:
            return "hlsl";
        case ShaderLanguage::msl:
            return "msl";
    }
    return "?";
}

ShaderLanguage shader_language_from_name(const std::string& name, const std::string& where) {
    for (const ShaderLanguage l : kLanguages) {
        if (name == shader_language_name(l)) {
            return l;
        }
    }
    throw Error(where + ": expected glsl, glsl-es, hlsl or msl, got '" + name + "'");
}

const char* shader_language_extension(ShaderLanguage language) {
    return language == ShaderLanguage::hlsl  ? ".hlsl"
           : language == ShaderLanguage::msl ? ".metal"
                                             : ".glsl";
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
    std::vector<unsigned> spirv = compile_to_spirv(glsl, o.stage);
    if (o.language != ShaderLanguage::glsl_es) {
        spirv = flatten_for_hlsl_and_msl(spirv);
    }
    const std::string source = cross_compile(spirv, o.language);
    if (o.language != ShaderLanguage::glsl_es) {
        return header + source;
    }
    const std::size_t end = source.find('\n') + 1;  // after #version
    return source.substr(0, end) + header + source.substr(end);
}

}  // namespace parallax
