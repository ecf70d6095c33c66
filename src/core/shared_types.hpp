// The constants and types of the shared GLSL/C++ code (shaders/common/limits.glsl,
// types.glsl) as C++, for headers that need them without the functions (shared_code.hpp).
#pragma once

#include "core/glsl_compat.hpp"

namespace parallax::shader {

#include "shared_types.inc"

}  // namespace parallax::shader
