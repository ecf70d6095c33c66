#include "core/image_resample.hpp"

#include <cmath>

namespace parallax {
namespace {

// The two source texels around texel centre `i` of `to` texels, and the weight of the second,
// for `from` texels along the same repeat-wrapped axis.
struct Taps {
    int first;
    int second;
    float weight;
};

Taps taps(int i, int to, int from) {
    const double position = (i + 0.5) * double(from) / double(to) - 0.5;
    const double floor = std::floor(position);
    const int first = int(floor);
    const auto wrap = [from](int k) { return ((k % from) + from) % from; };
    return {wrap(first), wrap(first + 1), float(position - floor)};
}

}  // namespace

ImageF resample_bilinear_repeat(const ImageF& image, int width, int height) {
    ImageF out(width, height, image.channels);
    for (int y = 0; y < height; ++y) {
        const Taps ty = taps(y, height, image.height);
        for (int x = 0; x < width; ++x) {
            const Taps tx = taps(x, width, image.width);
            for (int c = 0; c < image.channels; ++c) {
                const float top = image.at(tx.first, ty.first, c) * (1.0f - tx.weight) +
                                  image.at(tx.second, ty.first, c) * tx.weight;
                const float bottom = image.at(tx.first, ty.second, c) * (1.0f - tx.weight) +
                                     image.at(tx.second, ty.second, c) * tx.weight;
                out.at(x, y, c) = top * (1.0f - ty.weight) + bottom * ty.weight;
            }
        }
    }
    return out;
}

}  // namespace parallax
