// Shared pieces of the built-in materials (procedural_*.cpp): integer hashing, tileable value
// noise, and the pixel loop. Everything works in tile coordinates st in [0, 1)^2 (s to the
// right, t down the picture, as rows run); anything periodic in st with period 1 tiles
// seamlessly under repeat wrap.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/color.hpp"
#include "core/glm_config.hpp"
#include "core/image.hpp"

namespace parallax::procedural {

// Chris Wellons' "lowbias32" integer hash: cheap, well mixed, identical on every platform.
inline std::uint32_t hash32(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

// A uniform value in [0, 1) for lattice point (x, y) and a seed already passed through hash32;
// 24 bits, exact in a float.
inline float random01_hashed(int x, int y, std::uint32_t hashed_seed) {
    const std::uint32_t h = hash32(std::uint32_t(x) ^ hash32(std::uint32_t(y) ^ hashed_seed));
    return float(h >> 8) * (1.0f / 16777216.0f);
}

inline float random01(int x, int y, std::uint32_t seed) {
    return random01_hashed(x, y, hash32(seed));
}

// i modulo n in [0, n), also for negative i: wrapping lattice indices makes patterns tile.
inline int wrap_index(int i, int n) {
    const int r = i % n;
    return r < 0 ? r + n : r;
}

// Value noise in [0, 1] on a period x period lattice over the tile, quintic interpolation
// (C2-continuous, so bump normals show no lattice creases).
inline float tile_noise(glm::vec2 st, int period, std::uint32_t seed) {
    const glm::vec2 q = st * float(period);
    const glm::vec2 cell = glm::floor(q);
    const glm::vec2 f = q - cell;
    const glm::vec2 w = f * f * f * (f * (f * 6.0f - 15.0f) + 10.0f);
    const int x0 = wrap_index(int(cell.x), period);
    const int y0 = wrap_index(int(cell.y), period);
    const int x1 = wrap_index(x0 + 1, period);
    const int y1 = wrap_index(y0 + 1, period);
    const std::uint32_t s = hash32(seed);
    const float top = glm::mix(random01_hashed(x0, y0, s), random01_hashed(x1, y0, s), w.x);
    const float bottom = glm::mix(random01_hashed(x0, y1, s), random01_hashed(x1, y1, s), w.x);
    return glm::mix(top, bottom, w.y);
}

// Fractal sum of `octaves` noise layers, each twice the frequency and half the amplitude of the
// last, normalised back to [0, 1] (values cluster around 0.5).
inline float tile_fbm(glm::vec2 st, int period, int octaves, std::uint32_t seed) {
    float sum = 0.0f;
    float amplitude = 1.0f;
    float total = 0.0f;
    for (int i = 0; i < octaves; ++i) {
        // Each octave gets its own hashed seed, so fbm calls with nearby seeds share no layer.
        sum +=
            amplitude * tile_noise(st, period << i, hash32(seed + 0x9e3779b9u * std::uint32_t(i)));
        total += amplitude;
        amplitude *= 0.5f;
    }
    return sum / total;
}

// Colours are authored as sRGB triples (as a painter picks them) and stored linear.
inline glm::vec3 srgb(float r, float g, float b) {
    return {srgb_to_linear(r), srgb_to_linear(g), srgb_to_linear(b)};
}

// Fills a size x size RGBA image from texel(st) -> (linear RGB, D), sampled at pixel centres
// and clamped to [0, 1].
template <class Texel>
ImageF render_tile(int size, Texel texel) {
    ImageF image(size, size, 4);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const glm::vec2 st((float(x) + 0.5f) / float(size), (float(y) + 0.5f) / float(size));
            const glm::vec4 value = glm::clamp(texel(st), glm::vec4(0.0f), glm::vec4(1.0f));
            for (int c = 0; c < 4; ++c) {
                image.at(x, y, c) = value[c];
            }
        }
    }
    return image;
}

ImageF generate_bricks(int size);
ImageF generate_cobbles(int size);
ImageF generate_spikes(int size);
ImageF generate_grates(int size);

}  // namespace parallax::procedural
