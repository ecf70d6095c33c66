// mean_frame_change and shimmer (docs/metrics.md, "Shimmer"). Each frame pair is summed in
// double in pixel order, so the value does not depend on anything but the frames.
#include "eval/shimmer.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"

namespace parallax {
namespace {

void check_frames(const std::vector<ImageF>& frames) {
    for (const ImageF& f : frames) {
        if (f.channels != 3 || f.width != frames[0].width || f.height != frames[0].height ||
            f.samples.size() != std::size_t(f.width) * f.height * 3) {
            throw Error(fmt::format(
                "mean_frame_change: every frame must have 3 channels and the first frame's size "
                "{}x{}, got {}x{} with {} channels",
                frames[0].width, frames[0].height, f.width, f.height, f.channels));
        }
    }
}

float clamped(float encoded) {
    return std::clamp(encoded, 0.0f, 1.0f);
}

}  // namespace

double mean_frame_change(const std::vector<ImageF>& frames) {
    if (frames.size() < 2) {
        return 0.0;
    }
    check_frames(frames);
    const std::size_t samples = frames[0].samples.size();
    if (samples == 0) {
        return 0.0;
    }
    double total = 0.0;
    for (std::size_t k = 0; k + 1 < frames.size(); ++k) {
        const std::vector<float>& a = frames[k].samples;
        const std::vector<float>& b = frames[k + 1].samples;
        double pair = 0.0;
        for (std::size_t i = 0; i < samples; ++i) {
            pair += std::fabs(double(clamped(a[i])) - double(clamped(b[i])));
        }
        total += pair / double(samples);
    }
    return total / double(frames.size() - 1);
}

double shimmer(const std::vector<ImageF>& technique, const std::vector<ImageF>& truth) {
    const bool same_size =
        technique.empty() || truth.empty() ||
        (technique[0].width == truth[0].width && technique[0].height == truth[0].height);
    if (technique.size() != truth.size() || !same_size) {
        throw Error(fmt::format(
            "shimmer: the technique's and the truth's animations differ: {} and {} frames{}",
            technique.size(), truth.size(), same_size ? "" : ", of different sizes"));
    }
    return mean_frame_change(technique) - mean_frame_change(truth);
}

}  // namespace parallax
