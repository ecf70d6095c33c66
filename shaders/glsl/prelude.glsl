// GLSL side of the shared subset: the parameter qualifiers that C++ spells as references
// (src/core/glsl_compat.hpp defines the same macros).
#define INOUT(T) inout T
#define OUT(T) out T
