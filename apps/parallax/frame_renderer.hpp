// Renders frames of any technique for the CLI: shared techniques on the CPU or the GPU
// (--backend), `truth` on the CPU with Embree, its micro-mesh built on first use and reused
// while the displaced surface stays the same (other views, lights, sizes); `vdm` with its table
// from --vdm-table or the cache (baked on a miss), kept while material and depth stay the same.
#pragma once

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "bake/vdm_source.hpp"
#include "core/frame.hpp"
#include "core/scene.hpp"
#include "gpu/gpu_renderer.hpp"
#include "truth/truth_renderer.hpp"

namespace parallax::cli {

class FrameRenderer {
  public:
    // backend: "cpu" or "gpu" (parallax::Error naming --backend otherwise). The GPU context is
    // opened here, so a machine without one fails before any work.
    explicit FrameRenderer(const std::string& backend, TruthOptions truth_options = {},
                           VdmSourceOptions vdm_options = {},
                           TruthRenderOptions truth_render_options = {});

    // Gives a vdm scene its table (the same object while material and depth stay the same),
    // so that what is written with the frame (its sidecar) knows the table too.
    void attach_table(Scene& scene);
    // A vdm scene without a table is rendered from a copy with attach_table's.
    Frame render(const Scene& scene);
    // "cpu", or "gpu (<GL renderer string>)".
    std::string describe() const;

  private:
    std::unique_ptr<GpuRenderer> gpu_;
    TruthOptions truth_options_;
    TruthRenderOptions truth_render_options_;
    std::unique_ptr<TruthScene> truth_;
    std::string truth_key_;
    VdmSourceOptions vdm_options_;
    std::shared_ptr<const VdmTextures> vdm_;
    std::string vdm_key_;
};

// The flag that picks the backend, for commands that render.
void add_backend_flag(CLI::App& app, std::string& backend);

// --truth-spp N: N x N rays per pixel for truth's colour (TruthRenderOptions::spp). Taken as
// text, so that every bad value gets the same one-line error:
// "--truth-spp: expected an integer in [1, 8], got X".
// `defaults` ends the help text: " (default: 1)".
void add_truth_spp_flag(CLI::App& app, std::string& spp, const std::string& defaults);
int parse_truth_spp(const std::string& text);

}  // namespace parallax::cli
