#include "eval/frame_renderer.hpp"

#include "cpu/cpu_renderer.hpp"

namespace parallax {
namespace {

// What a truth micro-mesh depends on (TruthScene checks the same and refuses a mismatch).
std::string surface_key(const Scene& scene) {
    const SceneDescription& d = scene.description;
    return std::to_string(scene.material.hash) + "|" + d.mesh + "|" +
           std::to_string(d.mesh_segments) + "|" + std::to_string(d.uv_tiling.x) + "," +
           std::to_string(d.uv_tiling.y) + "|" + std::to_string(d.depth_scale);
}

}  // namespace

FrameRenderer::FrameRenderer(Backend backend, TruthOptions truth_options,
                             BakeSettings bake_settings, TruthRenderOptions truth_render_options)
    : truth_options_(truth_options),
      truth_render_options_(truth_render_options),
      baked_(std::move(bake_settings)) {
    if (backend == Backend::gpu) {
        gpu_ = std::make_unique<GpuRenderer>();
    }
}

void FrameRenderer::attach_baked_data(Scene& scene) {
    baked_.attach(scene);
}

void FrameRenderer::attach_baked_data(Scene& scene, DataKinds kinds) {
    baked_.attach(scene, kinds);
}

Frame FrameRenderer::render(const Scene& scene) {
    if (missing_baked_data(scene) != nullptr) {
        Scene with_data = scene;
        attach_baked_data(with_data);
        return render(with_data);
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

}  // namespace parallax
