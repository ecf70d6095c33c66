// Renders frames of any technique: shared techniques on the CPU or the GPU (Backend), `truth` on
// the CPU with Embree, its micro-mesh built on first use and reused while the displaced surface
// stays the same (other views, lights, sizes); techniques that read baked data get it from a
// BakedDataSource (a table file, the cache, or a bake), kept while its scene key stays the same.
// The one place that picks a renderer and attaches baked data: the CLI's commands and the
// sweep use it.
#pragma once

#include <memory>
#include <string>

#include "bake/bakers.hpp"
#include "core/backend.hpp"
#include "core/frame.hpp"
#include "core/scene.hpp"
#include "gpu/gpu_renderer.hpp"
#include "truth/truth_renderer.hpp"

namespace parallax {

class FrameRenderer {
  public:
    // The GPU context is opened here, so a machine without one fails before any work.
    explicit FrameRenderer(Backend backend, TruthOptions truth_options = {},
                           BakeSettings bake_settings = {},
                           TruthRenderOptions truth_render_options = {});

    // Gives the scene the baked data its technique reads (the same objects while their scene
    // keys stay the same), so that what is written with the frame (its sidecar) knows it too.
    void attach_baked_data(Scene& scene);
    // The same for every kind in `kinds` (e.g. of all the techniques a sweep renders).
    void attach_baked_data(Scene& scene, DataKinds kinds);
    // A scene without the baked data its technique reads is rendered from a copy with it.
    Frame render(const Scene& scene);
    // "cpu", or "gpu (<GL renderer string>)".
    std::string describe() const;
    // The GPU renderer (for draws without read-back, e.g. timing); null on the CPU backend.
    GpuRenderer* gpu() { return gpu_.get(); }

  private:
    std::unique_ptr<GpuRenderer> gpu_;
    TruthOptions truth_options_;
    TruthRenderOptions truth_render_options_;
    std::unique_ptr<TruthScene> truth_;
    std::string truth_key_;
    BakedDataSource baked_;
};

}  // namespace parallax
