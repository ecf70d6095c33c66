// Compiling and linking GLSL programs, with errors that name the shader file and line.
#pragma once

#include "core/shader_sources.hpp"

namespace parallax {

// Compiles a vertex and a fragment source into a linked program (an OpenGL name). A compile
// error is a parallax::Error whose message names the shader file and line
// (AssembledGlsl::name_files_in_log).
unsigned compile_program(const AssembledGlsl& vertex, const AssembledGlsl& fragment);

}  // namespace parallax
