#include "core/frame.hpp"

#include <algorithm>

#include "core/frame_shading.hpp"
#include "core/scene.hpp"

namespace parallax {

void prepare_frame(Frame& frame, const Scene& scene) {
    const SceneDescription& d = scene.description;
    frame.width = d.width;
    frame.height = d.height;
    frame.view = d.camera.view();
    frame.projection = d.camera.projection(float(d.width) / float(d.height));
    frame.stats = FrameStats{};
    // Sized only: renderers write every pixel, covered or not, so a reused frame costs no
    // clearing (at 1280x720 the planes are 37 MB, and zeroing them took half a frame's time).
    const std::size_t pixels = std::size_t(d.width) * d.height;
    frame.color.width = d.width;
    frame.color.height = d.height;
    frame.color.channels = 3;
    frame.color.samples.resize(pixels * 3);
    for (std::vector<float>* plane : {&frame.u, &frame.v, &frame.depth, &frame.mask, &frame.fetches,
                                      &frame.shadow, &frame.part}) {
        plane->resize(pixels);
    }
}

void write_background(Frame& frame, std::size_t i) {
    std::copy(kBackground, kBackground + 3, &frame.color.samples[i * 3]);
    frame.u[i] = frame.v[i] = frame.depth[i] = frame.mask[i] = frame.fetches[i] = 0.0f;
    frame.shadow[i] = frame.part[i] = 0.0f;
}

void write_covered(Frame& frame, std::size_t i, const CoveredPixel& p) {
    frame.color.samples[i * 3 + 0] = p.color.r;
    frame.color.samples[i * 3 + 1] = p.color.g;
    frame.color.samples[i * 3 + 2] = p.color.b;
    frame.u[i] = p.uv.x;
    frame.v[i] = p.uv.y;
    frame.depth[i] = p.depth;
    frame.mask[i] = 1.0f;
    frame.fetches[i] = float(p.fetches);
    frame.shadow[i] = p.shadow;
    frame.part[i] = float(p.part);
}

void finish_stats(Frame& frame, std::int64_t shading_fetches) {
    FrameStats& s = frame.stats;
    double fetch_sum = 0.0;
    for (std::size_t i = 0; i < frame.mask.size(); ++i) {
        if (frame.mask[i] > 0.0f) {
            ++s.covered_pixels;
            fetch_sum += frame.fetches[i];
            s.max_fetches = std::max(s.max_fetches, int(frame.fetches[i]));
        }
    }
    if (s.covered_pixels > 0) {
        s.mean_fetches = fetch_sum / double(s.covered_pixels);
        s.mean_shading_fetches = double(shading_fetches) / double(s.covered_pixels);
    }
}

}  // namespace parallax
