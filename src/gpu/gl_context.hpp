// A headless OpenGL 4.5 core context through EGL, with no window: the vendor driver where a GPU
// exists, Mesa's llvmpipe on machines without one (EGL_EXT_device_enumeration lists both).
// libepoxy loads every GL and EGL entry point.
#pragma once

#include <string>
#include <string_view>

namespace parallax {

// Whether the GL_TIMER query of a context whose GL_RENDERER is `renderer` measures its draws:
// not on a software rasterizer (Mesa's llvmpipe, softpipe, swrast), which draws on the CPU
// before the query ends and reports about 0.01 ms for a draw that took tens of milliseconds of
// wall time. Where it does not, only wall time means anything (bench and the viewer say so).
bool timer_measures_draws(std::string_view renderer);

class HeadlessGlContext {
  public:
    // Throws parallax::Error saying what is missing when no device gives a 4.5 core context.
    HeadlessGlContext();
    ~HeadlessGlContext();
    HeadlessGlContext(const HeadlessGlContext&) = delete;
    HeadlessGlContext& operator=(const HeadlessGlContext&) = delete;

    // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile)
    // Mesa 22.3.6".
    const std::string& renderer() const { return renderer_; }

  private:
    void* display_ = nullptr;
    void* context_ = nullptr;
    std::string renderer_;
};

}  // namespace parallax
