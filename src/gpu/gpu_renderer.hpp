// The GPU renderer: the same scene as the CPU renderer, drawn with OpenGL 4.5 core into an
// offscreen framebuffer with multiple render targets (colour; u, v, depth, mask; fetches,
// shadow), read back into the same Frame. The fragment shader is the shared technique code of
// shaders/ plus the glue in shaders/glsl/render.{vert,frag}.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "core/scene.hpp"
#include "cpu/frame.hpp"

namespace parallax {

class HeadlessGlContext;

class GpuRenderer {
  public:
    // Opens a headless context (gl_context.hpp); throws parallax::Error if there is none.
    GpuRenderer();
    ~GpuRenderer();
    GpuRenderer(const GpuRenderer&) = delete;
    GpuRenderer& operator=(const GpuRenderer&) = delete;

    const std::string& renderer() const;

    // Renders `scene` into `frame`. frame.stats.gpu_seconds is the draw's GPU time from a
    // GL_TIME_ELAPSED query; wall_seconds includes uploads and the read-back.
    void render(const Scene& scene, Frame& frame);
    Frame render(const Scene& scene);

  private:
    unsigned program_for(Technique technique);

    std::unique_ptr<HeadlessGlContext> context_;
    std::map<Technique, unsigned> programs_;
};

}  // namespace parallax
