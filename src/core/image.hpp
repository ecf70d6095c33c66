// In-memory images: 8-bit, 16-bit or float samples, 1 to 4 interleaved channels, rows top to
// bottom (row 0 is the top of the picture, as in PNG and EXR files). Plain data, public fields.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace parallax {

template <class Sample>
struct Image {
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<Sample> samples;  // width * height * channels, interleaved

    Image() = default;
    Image(int w, int h, int c, Sample fill = Sample{})
        : width(w), height(h), channels(c), samples(std::size_t(w) * h * c, fill) {}

    bool empty() const { return samples.empty(); }
    std::size_t index(int x, int y, int c = 0) const {
        return (std::size_t(y) * width + x) * channels + c;
    }
    Sample& at(int x, int y, int c = 0) { return samples[index(x, y, c)]; }
    const Sample& at(int x, int y, int c = 0) const { return samples[index(x, y, c)]; }
};

using ImageU8 = Image<std::uint8_t>;
using ImageU16 = Image<std::uint16_t>;
using ImageF = Image<float>;

}  // namespace parallax
