// Renders frames of any technique for the CLI: shared techniques on the CPU or the GPU
// (--backend), `truth` on the CPU with Embree, its micro-mesh built on first use and reused
// while the displaced surface stays the same (other views, lights, sizes).
#pragma once

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "core/scene.hpp"
#include "cpu/frame.hpp"
#include "gpu/gpu_renderer.hpp"
#include "truth/truth_renderer.hpp"

namespace parallax::cli {

class FrameRenderer {
  public:
    // backend: "cpu" or "gpu" (parallax::Error naming --backend otherwise). The GPU context is
    // opened here, so a machine without one fails before any work.
    explicit FrameRenderer(const std::string& backend, TruthOptions truth_options = {});

    Frame render(const Scene& scene);
    // "cpu", or "gpu (<GL renderer string>)".
    std::string describe() const;

  private:
    std::unique_ptr<GpuRenderer> gpu_;
    TruthOptions truth_options_;
    std::unique_ptr<TruthScene> truth_;
    std::string truth_key_;
};

// The flag that picks the backend, for commands that render.
void add_backend_flag(CLI::App& app, std::string& backend);

}  // namespace parallax::cli
