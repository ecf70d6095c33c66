#include "view_truth.hpp"

#include <vector>

#include <epoxy/gl.h>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/technique_parameters.hpp"
#include "truth/truth_renderer.hpp"

namespace parallax::cli {

std::string truth_view_key(const SceneDescription& scene) {
    nlohmann::json key = scene_to_json(scene);
    // Truth reads none of these: one truth for every technique and parameter.
    for (const char* technique_only :
         {"technique", "height_lod", "shadow_method", "pixel_depth_offset"}) {
        key.erase(technique_only);
    }
    for (const TechniqueParameter& p : technique_parameters()) {
        key.erase(std::string(p.key));
    }
    return key.dump();
}

TruthSnapshot::~TruthSnapshot() {
    if (busy_) {
        running_.wait();
    }
    glDeleteTextures(1, &texture_);
}

void TruthSnapshot::take(const Scene& scene) {
    if (busy_) {
        return;
    }
    running_key_ = truth_view_key(scene.description);
    started_ = std::chrono::steady_clock::now();
    failed_.clear();
    running_ = std::async(std::launch::async, [copy = scene] {
        const TruthScene truth(copy);
        return render_truth(copy, truth);
    });
    busy_ = true;
}

void TruthSnapshot::poll(bool wait) {
    if (!busy_ ||
        (!wait && running_.wait_for(std::chrono::seconds(0)) != std::future_status::ready)) {
        return;
    }
    busy_ = false;
    Frame frame;
    try {
        frame = running_.get();
    } catch (const Error& e) {
        if (wait) {
            throw;
        }
        failed_ = std::string("the truth failed: ") + e.what();
        return;
    }
    // GL's rows run bottom to top, the frame's top to bottom.
    std::vector<float> texels(std::size_t(frame.width) * frame.height * 4, 1.0f);
    for (int y = 0; y < frame.height; ++y) {
        for (int x = 0; x < frame.width; ++x) {
            const std::size_t to = (std::size_t(frame.height - 1 - y) * frame.width + x) * 4;
            for (int c = 0; c < 3; ++c) {
                texels[to + c] = frame.color.at(x, y, c);
            }
        }
    }
    if (texture_ == 0 || width_ != frame.width || height_ != frame.height) {
        glDeleteTextures(1, &texture_);
        glCreateTextures(GL_TEXTURE_2D, 1, &texture_);
        glTextureStorage2D(texture_, 1, GL_RGBA32F, frame.width, frame.height);
        width_ = frame.width;
        height_ = frame.height;
    }
    glTextureSubImage2D(texture_, 0, 0, 0, frame.width, frame.height, GL_RGBA, GL_FLOAT,
                        texels.data());
    key_ = running_key_;
}

bool TruthSnapshot::matches(const SceneDescription& scene) const {
    return texture_ != 0 && key_ == truth_view_key(scene);
}

std::string TruthSnapshot::status(const SceneDescription& scene) const {
    if (busy_) {
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
        return fmt::format("ray tracing the truth of the view: {:.0f} s", seconds);
    }
    if (!failed_.empty()) {
        return failed_;
    }
    if (matches(scene)) {
        return "";
    }
    return texture_ == 0 ? "no truth yet: press T to ray trace this view"
                         : "the truth is of an earlier view: press T for this one";
}

}  // namespace parallax::cli
