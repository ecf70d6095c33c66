#include "frame_renderer.hpp"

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
                             VdmSourceOptions vdm_options)
    : truth_options_(truth_options), vdm_options_(std::move(vdm_options)) {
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
        return render_truth(scene, *truth_);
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

}  // namespace parallax::cli
