// One technique's GPU shader as one self-contained file for another engine's shading language
// (issue 14, item 3; docs/integration.md, "Exported shaders"): the shared code and parallax's
// glue assembled exactly as parallax compiles them (core/shader_sources.hpp). `glsl` is that
// GLSL 4.50 itself, comments and all. The others are it compiled to SPIR-V by glslang and written
// back out by SPIRV-Cross: `glsl-es` as GLSL ES 3.00 (WebGL2: three.js, Babylon.js,
// PlayCanvas), `hlsl` as HLSL shader model 5.0 (Unity, Unreal, O3DE, Falcor) and `msl` as Metal
// 2.0. HLSL and Metal allow no textures inside structs, so for them every function is inlined
// and the baked data's struct split into one variable per member first
// (split_opaque_uniforms.hpp).
#pragma once

#include <string>

#include "core/techniques.hpp"

namespace parallax {

enum class ShaderLanguage { glsl, glsl_es, hlsl, msl };
enum class ShaderStage { fragment, vertex };

// "glsl", "glsl-es", "hlsl", "msl"; and back (throws Error "<where>: expected glsl, ...").
const char* shader_language_name(ShaderLanguage language);
ShaderLanguage shader_language_from_name(const std::string& name, const std::string& where);
// ".glsl" (both dialects), ".hlsl", ".metal".
const char* shader_language_extension(ShaderLanguage language);
// "fragment", "vertex"; and back.
const char* shader_stage_name(ShaderStage stage);
ShaderStage shader_stage_from_name(const std::string& name, const std::string& where);

struct ShaderExportOptions {
    ShaderLanguage language = ShaderLanguage::glsl;
    ShaderStage stage = ShaderStage::fragment;
    // The fragment stage writes the seen point's depth (SceneDescription::pixel_depth_offset).
    bool pixel_depth_offset = true;
};

// The stage's whole source. The fragment stage runs `technique` (a shared-code technique:
// Error for truth); the vertex stage is the same for every technique. GLSL ES has no fine
// derivatives, so its footprint comes from the coarse ones (NO_FINE_DERIVATIVES). Throws
// parallax::Error with glslang's or SPIRV-Cross's message if either refuses the source.
std::string export_shader(Technique technique, const ShaderExportOptions& options);

}  // namespace parallax
