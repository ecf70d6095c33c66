// The shader files of shaders/, embedded at build time (cmake/EmbedShaders.cmake), and the
// assembly of a complete GLSL source from them. The C++ build #includes the same files in the
// same order (shaders/shared.list), so both sides compile identical technique code.
#pragma once

#include <string>
#include <vector>

#include "core/techniques.hpp"

namespace parallax {

struct ShaderFile {
    const char* name;  // path relative to shaders/, e.g. "techniques/pom.glsl"
    const char* text;
};

const std::vector<ShaderFile>& embedded_shader_files();

// The text of one embedded file; throws parallax::Error naming it when there is none.
std::string shader_file_text(const std::string& name);

// The file names listed in shaders/shared.list, in order.
std::vector<std::string> shared_shader_names();

// A complete GLSL source assembled from embedded files, and where each file starts in it, so a
// compiler's line number can be traced back to a file and line. (GLSL's `#line L N` would do
// this, but Mesa ignores the source-string number N in its messages; plain line numbers are
// reported the same by every compiler.)
struct AssembledGlsl {
    std::string source;
    std::vector<std::pair<int, std::string>> files;  // (first line, 1-based; file name), ascending

    // "techniques/pom.glsl:12" for a line of the source; "line N" before the first file.
    std::string location(int line) const;
    // A compiler log with each "0:LINE" (Mesa, glslang) or "0(LINE)" (NVIDIA) reference to this
    // source rewritten as location(LINE).
    std::string name_files_in_log(const std::string& log) const;
};

// The shared file that calls the technique (the fragment pipeline): GLSL-only technique
// variants go above it.
inline constexpr const char* kPipelineFile = "common/fragment.glsl";

// "#version 450 core", `defines` (e.g. "#define X 1\n"), the GLSL prelude, every shared file of
// shared.list in order with `technique_files` (GLSL-only variants of a technique, e.g.
// "glsl/reference_pom.glsl") just above kPipelineFile, then each of `glue_files` (e.g.
// "glsl/render.frag").
AssembledGlsl assemble_glsl(const std::string& defines = "",
                            const std::vector<std::string>& glue_files = {},
                            const std::vector<std::string>& technique_files = {});

// The defines that make the fragment pipeline (shaders/common/fragment.glsl) run technique `t`
// in a GPU program: trace_technique names its glsl_function (or `function` in its place: a
// GLSL-only variant with the same signature) and technique_in_shadow its glsl_shadow_function
// (or no_self_shadow). Macros, not wrapper functions: Mesa inlines a function that takes
// samplers when it compiles the call, so the callee must be defined above the caller, and the
// techniques are (shared.list puts fragment.glsl last).
std::string technique_defines(Technique t, const std::string& function = "");

// The define that makes glsl/render.frag write the seen point's depth (gl_FragDepth:
// SceneDescription::pixel_depth_offset); without it the early depth test stays on.
inline constexpr const char* kPixelDepthOffsetDefine = "#define PIXEL_DEPTH_OFFSET 1\n";

// assemble_glsl(defines, glue_files).source.
std::string assemble_shared_glsl(const std::string& defines = "",
                                 const std::vector<std::string>& glue_files = {});

}  // namespace parallax
