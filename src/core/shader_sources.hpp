// The shader files of shaders/, embedded at build time (cmake/EmbedShaders.cmake), and the
// assembly of a complete GLSL source from them. The C++ build #includes the same files in the
// same order (shaders/shared.list), so both sides compile identical technique code.
#pragma once

#include <string>
#include <vector>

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

// "#version 450 core", the GLSL prelude, then every shared file in order, each preceded by a
// `#line 1 <n>` directive so a compiler error names file number n; shared_shader_names()[n - 1]
// is that file (GLSL's #line takes a source-string number, not a name).
std::string assemble_shared_glsl();

}  // namespace parallax
