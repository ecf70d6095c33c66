// "spikes": the stress case for grazing views. An 8 x 8 grid of cells per tile on a low floor;
// each cell holds a narrow cone, a narrow square pyramid (both with their tips at D = 1), or a
// flat-topped square block with vertical walls (a height discontinuity). Lengths below are in
// cell units, q is the position relative to the cell's centre, in [-0.5, 0.5)^2.
#include <algorithm>
#include <cmath>

#include "core/procedural_common.hpp"

namespace parallax::procedural {
namespace {

constexpr int kCells = 8;
constexpr float kSpikeRadius = 0.30f;  // base radius of cones and pyramids, tip at the centre
constexpr float kBlockHalfSize = 0.36f;
constexpr float kRimWidth = 0.04f;  // the outer band of a block's top, painted in wall colour
constexpr float kFloorLow = 0.03f;  // floor D spans [kFloorLow, kFloorLow + 0.04]

enum class Feature { cone, pyramid, block };

Feature feature_of(int x, int y) {
    const float r = random01(x, y, 31);
    return r < 0.3f ? Feature::block : (r < 0.65f ? Feature::cone : Feature::pyramid);
}

// The palette, linear; computed once.
struct Palette {
    glm::vec3 floor = srgb(0.20f, 0.24f, 0.28f);
    glm::vec3 cone = srgb(0.75f, 0.43f, 0.22f);     // copper base ...
    glm::vec3 pyramid = srgb(0.18f, 0.56f, 0.55f);  // ... or teal base ...
    glm::vec3 tip = srgb(0.97f, 0.94f, 0.82f);      // ... fading to a pale tip
    glm::vec3 wall = srgb(0.45f, 0.10f, 0.10f);
    glm::vec3 tops[3] = {srgb(0.93f, 0.78f, 0.25f), srgb(0.90f, 0.86f, 0.72f),
                         srgb(0.92f, 0.52f, 0.20f)};
};

glm::vec4 spike_texel(glm::vec2 st) {
    static const Palette palette;
    const glm::vec2 p = st * float(kCells);
    const glm::vec2 q = p - glm::floor(p) - 0.5f;
    const int x = wrap_index(int(std::floor(p.x)), kCells);
    const int y = wrap_index(int(std::floor(p.y)), kCells);
    const float floor_height = kFloorLow + 0.04f * tile_fbm(st, 32, 3, 32);
    const float chebyshev = std::max(std::abs(q.x), std::abs(q.y));

    const Feature feature = feature_of(x, y);
    if (feature == Feature::block && chebyshev < kBlockHalfSize) {
        const float height = 0.45f + 0.35f * random01(x, y, 35);
        const bool rim = chebyshev > kBlockHalfSize - kRimWidth;
        const glm::vec3 top = palette.tops[int(random01(x, y, 34) * 3.0f)];
        return glm::vec4(rim ? palette.wall : top, height);
    }
    if (feature != Feature::block) {
        const bool cone = feature == Feature::cone;
        const float k = 1.0f - (cone ? glm::length(q) : chebyshev) / kSpikeRadius;
        if (k > 0.0f) {
            const glm::vec3 base = cone ? palette.cone : palette.pyramid;
            return glm::vec4(glm::mix(base, palette.tip, k * k),
                             floor_height + (1.0f - floor_height) * k);
        }
    }
    return glm::vec4(palette.floor * (0.8f + 0.4f * tile_fbm(st, 64, 3, 33)), floor_height);
}

}  // namespace

ImageF generate_spikes(int size) {
    return render_tile(size, spike_texel);
}

}  // namespace parallax::procedural
