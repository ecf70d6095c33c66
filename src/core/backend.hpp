// Which renderer draws the shared techniques: one choice, one parser, for every command (render,
// gallery, compare, bench) and the sweep. `truth` is always ray traced on the CPU.
#pragma once

#include <string_view>

namespace parallax {

enum class Backend {
    cpu,  // the CPU reference renderer (src/cpu/)
    gpu,  // OpenGL 4.5 through EGL (src/gpu/): the GPU's driver, or Mesa llvmpipe without one
};

// "cpu" or "gpu", as the --backend flag spells it.
const char* backend_name(Backend backend);
// Throws parallax::Error naming --backend when `text` is neither.
Backend parse_backend(std::string_view text);

}  // namespace parallax
