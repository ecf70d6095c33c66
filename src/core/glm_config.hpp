// The one place glm is configured. Every translation unit includes glm through this header, so
// the swizzle and SIMD settings (and with them the layout of glm types) agree everywhere.
// GLM_FORCE_SWIZZLE with GLM_FORCE_INTRINSICS gives GLSL's `v.xy` swizzle members on g++
// (glm enables anonymous-struct swizzles only where SIMD is on); GLM_FORCE_CTOR_INIT makes a
// default-constructed vector zero, so no shared code ever reads an uninitialised value.
#pragma once

#ifndef GLM_FORCE_SWIZZLE
#define GLM_FORCE_SWIZZLE
#endif
#ifndef GLM_FORCE_INTRINSICS
#define GLM_FORCE_INTRINSICS
#endif
#ifndef GLM_FORCE_CTOR_INIT
#define GLM_FORCE_CTOR_INIT
#endif

#include <glm/glm.hpp>
