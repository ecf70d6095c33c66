#include "frame_renderer.hpp"

#include <charconv>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "core/error.hpp"
#include "cpu/cpu_renderer.hpp"

namespace parallax::cli {
namespace {

// What a truth micro-mesh depends on (TruthScene checks the same and refuses a mismatch).
std::string surface_key(const Scene& scene) {
    const SceneDescription& d = scene.description;
    return std::to_string(scene.material.hash) + "|" + d.mesh + "|" +
           std::to_string(d.mesh_segments) + "|" + std::to_string(d.uv_tiling) + "|" +
           std::to_string(d.depth_scale);
}

}  // namespace

FrameRenderer::FrameRenderer(const std::string& backend, TruthOptions truth_options,
                             VdmSourceOptions vdm_options, TruthRenderOptions truth_render_options)
    : truth_options_(truth_options),
      truth_render_options_(truth_render_options),
      vdm_options_(std::move(vdm_options)) {
    if (backend == "gpu") {
        gpu_ = std::make_unique<GpuRenderer>();
    } else if (backend != "cpu") {
        throw Error("--backend: expected cpu or gpu, got '" + backend + "'");
    }
}

void FrameRenderer::attach_table(Scene& scene) {
    if (scene.description.technique != Technique::vdm || scene.vdm) {
        return;
    }
    const std::string key =
        std::to_string(scene.material.hash) + "|" + std::to_string(scene.description.depth_scale);
    if (!vdm_ || key != vdm_key_) {
        vdm_ = vdm_for_scene(scene, vdm_options_);
        vdm_key_ = key;
    }
    scene.vdm = vdm_;
}

Frame FrameRenderer::render(const Scene& scene) {
    if (scene.description.technique == Technique::vdm && !scene.vdm) {
        Scene with_table = scene;
        attach_table(with_table);
        return render(with_table);
    }
    if (scene.description.technique == Technique::truth) {
        const std::string key = surface_key(scene);
        if (!truth_ || key != truth_key_) {
            truth_.reset();  // free the old micro-mesh before building the next
            truth_ = std::make_unique<TruthScene>(scene, truth_options_);
            truth_key_ = key;
        }
        return render_truth(scene, *truth_, truth_render_options_);
    }
    return gpu_ ? gpu_->render(scene) : render_cpu(scene);
}

std::string FrameRenderer::describe() const {
    return gpu_ ? "gpu (" + gpu_->renderer() + ")" : "cpu";
}

void add_backend_flag(CLI::App& app, std::string& backend) {
    app.add_option("--backend", backend,
                   "cpu (reference renderer) or gpu (OpenGL 4.5 through EGL: the GPU's driver, "
                   "or Mesa llvmpipe on machines without one); truth always runs on the CPU")
        ->capture_default_str();
}

void add_truth_spp_flag(CLI::App& app, std::string& spp, const std::string& defaults) {
    app.add_option("--truth-spp", spp,
                   "truth: N x N rays per pixel for the colour, each shaded at mip level 0 and "
                   "averaged (1: the pixel-centre ray at the technique's LOD); the AOVs come from "
                   "the centre ray" +
                       defaults);
}

int parse_truth_spp(const std::string& text) {
    int value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || value < 1 ||
        value > kMaxTruthSpp) {
        throw Error(
            fmt::format("--truth-spp: expected an integer in [1, {}], got {}", kMaxTruthSpp, text));
    }
    return value;
}

}  // namespace parallax::cli
