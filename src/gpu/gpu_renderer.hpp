// The GPU renderer: the same scene as the CPU renderer, drawn with OpenGL 4.5 core into an
// offscreen framebuffer with multiple render targets (colour; u, v, depth, mask; fetches,
// shadow), read back into the same Frame. The fragment shader is the shared technique code of
// shaders/ plus the glue in shaders/glsl/render.{vert,frag}.
//
// It runs in its own headless context (the CLI, the tests) or in the context current on the
// calling thread (the viewer's window), where draw() leaves the targets as textures to display.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>

#include "core/frame.hpp"
#include "core/scene.hpp"

namespace parallax {

class HeadlessGlContext;

class GpuRenderer {
  public:
    // Tag for the constructor that renders into the caller's context.
    struct UseCurrentContext {};

    // The three RGBA32F render targets as OpenGL texture names, the image's size, rows from the
    // bottom as GL stores them.
    struct Targets {
        unsigned color = 0;  // linear RGB, 1; the background colour where the mesh is absent
        unsigned aov0 = 0;   // u, v, depth, mask
        unsigned aov1 = 0;   // technique fetches, shadow, shading fetches, 0
        int width = 0;
        int height = 0;
    };

    // Opens a headless context (gl_context.hpp); throws parallax::Error if there is none.
    GpuRenderer();
    // Uses the OpenGL context current on this thread, which must be 4.5 or later (throws
    // parallax::Error otherwise) and must stay current until the renderer is destroyed.
    explicit GpuRenderer(UseCurrentContext);
    ~GpuRenderer();
    GpuRenderer(const GpuRenderer&) = delete;
    GpuRenderer& operator=(const GpuRenderer&) = delete;

    // Another implementation of a technique's trace, for timing and checking ours against it
    // (parallax bench --reference-pom): a GLSL-only file under shaders/ (e.g.
    // "glsl/reference_pom.glsl"), assembled after the shared code and before render.frag, and
    // the function in it, with the techniques' signature, that render.frag calls instead of the
    // scene technique's own. The scene's technique still sets the parameters. Empty: the shared
    // technique functions.
    struct TechniqueSource {
        std::string file;
        std::string function;
        std::string defines;  // "#define ..." lines ahead of all the code (a test's probes)
    };
    // Later draws use `source`, whatever the scene's technique. Programs stay compiled, one per
    // file, function and defines, so a caller can alternate cheaply. A file that is not embedded or
    // does not compile fails at the next draw.
    void set_technique_source(const TechniqueSource& source);

    // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile)
    // Mesa 22.3.6".
    const std::string& renderer() const;

    // Draws `scene` into the targets without reading them back; returns the draw's GPU time in
    // seconds (GL_TIME_ELAPSED query). The mesh, the texture and the framebuffer stay on the GPU
    // between draws and are replaced only when the scene's mesh (name, segments), material
    // (hash) or image size change, so a viewer can draw every frame; the cache trusts that the
    // mesh and texture are what build_scene makes from those. Leaves the targets' framebuffer
    // bound, with depth test and back-face culling enabled, and the technique's program in use
    // with its textures bound.
    double draw(const Scene& scene);
    // The targets of the last draw (all zero before the first).
    const Targets& targets() const;
    // The names of the uniforms the last draw set with glUniform* (samplers are set by their
    // layout bindings instead); tests/gpu/uniforms_test.cpp checks that they cover every
    // active uniform of the program, so a forgotten one cannot read 0 on the GPU only.
    const std::set<std::string>& uniforms_set() const;

    // draw() and read-back into `frame`. frame.stats.gpu_seconds is the draw's GPU time;
    // wall_seconds includes uploads and the read-back.
    void render(const Scene& scene, Frame& frame);
    Frame render(const Scene& scene);

  private:
    struct GlObjects;

    // The technique's program; `depth_offset`: the variant that writes gl_FragDepth
    // (SceneDescription::pixel_depth_offset; the other keeps the early depth test).
    unsigned program_for(Technique technique, bool depth_offset);

    std::unique_ptr<HeadlessGlContext> context_;  // none with UseCurrentContext
    std::string renderer_;
    TechniqueSource source_;
    std::map<std::string, unsigned> programs_;  // by source (file, function, defines)
    std::set<std::string> uniforms_set_;
    std::unique_ptr<GlObjects> objects_;
};

}  // namespace parallax
