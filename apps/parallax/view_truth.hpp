// The viewer's truth snapshot (issue 14, item 5; docs/viewer.md): the ray-traced truth of the
// view on screen (truth/truth_renderer.hpp: the micro-mesh BVH, then one ray per pixel centre,
// shadow rays when the scene has shadows), rendered on a worker thread so the window stays
// responsive, then shown beside the technique's frame or as their difference
// (view_display.hpp). A snapshot belongs to one view: once the camera, light, material, mesh,
// depth or window size move, it no longer matches and the technique's frame alone is shown
// until the next one.
#pragma once

#include <chrono>
#include <future>
#include <string>

#include "core/frame.hpp"
#include "core/scene.hpp"

namespace parallax::cli {

// What of a scene its truth depends on (not the technique nor its parameters), as one string:
// equal keys, the same truth frame.
std::string truth_view_key(const SceneDescription& scene);

class TruthSnapshot {
  public:
    TruthSnapshot() = default;
    ~TruthSnapshot();  // waits for a running render (it cannot be cancelled)
    TruthSnapshot(const TruthSnapshot&) = delete;
    TruthSnapshot& operator=(const TruthSnapshot&) = delete;

    // Starts the truth of `scene` (a copy: the window's size, its camera now), unless one runs;
    // then that one finishes first and this request is dropped (status() says so).
    void take(const Scene& scene);
    // On the GL thread, once per frame: a finished render's colour becomes texture(). `wait`:
    // block until a running render is done (scripted runs). Its errors are rethrown when
    // waiting; otherwise status() shows them.
    void poll(bool wait);
    // The snapshot's linear colour as a GL texture (RGBA32F, GL's row order), 0 before the first;
    // it matches `scene` when truth_view_key says so.
    unsigned texture() const { return texture_; }
    bool matches(const SceneDescription& scene) const;
    // "ray tracing the truth: 3 s", why the last one failed, "truth of an earlier view: press T",
    // or "" when the snapshot matches the view.
    std::string status(const SceneDescription& scene) const;

  private:
    std::future<Frame> running_;
    bool busy_ = false;
    std::string running_key_;
    std::chrono::steady_clock::time_point started_;
    std::string key_;  // of texture_
    std::string failed_;
    unsigned texture_ = 0;
    int width_ = 0, height_ = 0;
};

}  // namespace parallax::cli
