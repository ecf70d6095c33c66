// Small height fields and the cone maps' definitions in double, for the cone bakes' tests
// (tests/bake/cone_map_test.cpp, relaxed_cone_map_test.cpp): the bilinear field at any point of
// the tiling plane, a point's distance from a cell, which cells a quadrant's rays reach, the cap.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "bake/max_pyramid.hpp"
#include "core/texture.hpp"

namespace parallax::testing {

// Row-major heights of a width x height material (texel (x, y) at index y width + x).
inline Texture2D heights_texture(int width, int height, const std::vector<float>& heights) {
    TextureLevel level{width, height, {}};
    for (float h : heights) {
        level.texels.push_back(glm::vec4(0.0f, 0.0f, 0.0f, h));
    }
    Texture2D t;
    t.levels.push_back(level);
    return t;
}

// Noise, or (levels > 0) heights on `levels` + 1 steps: plateaus, one-texel walls and cliffs.
inline Texture2D random_field(int width, int height, unsigned seed, int levels = 0) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<float> h(std::size_t(width * height));
    for (float& v : h) {
        v = levels > 0 ? float(int(unit(rng) * float(levels + 1))) / float(levels) : unit(rng);
        v = std::min(v, 1.0f);
    }
    return heights_texture(width, height, h);
}

// Blocks of block x block texels at random heights: flat tops with cliffs between them, the
// fields relaxed cones are wider on (bricks and cobbles have such tops).
inline Texture2D block_field(int width, int height, unsigned seed, int block) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<float> tops(std::size_t((width / block + 1) * (height / block + 1)));
    for (float& v : tops) {
        v = unit(rng);
    }
    std::vector<float> h(std::size_t(width * height));
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            h[std::size_t(y * width + x)] =
                tops[std::size_t((y / block) * (width / block + 1) + x / block)];
        }
    }
    return heights_texture(width, height, h);
}

// The bilinear field at cell-space point (x, y) of the plane, wrapped, in double; at a cell's far
// edge the next cell's patch gives the same value.
inline double field(const MaxPyramid& p, double x, double y) {
    const double fx = std::floor(x), fy = std::floor(y);
    const int i = int(fx - std::floor(fx / p.width) * p.width);
    const int j = int(fy - std::floor(fy / p.height) * p.height);
    const glm::vec4 c = p.corners[std::size_t(j * p.width + i)];
    const double s = x - fx, u = y - fy;
    return (1 - s) * (1 - u) * c.r + s * (1 - u) * c.g + (1 - s) * u * c.b + s * u * c.a;
}

inline double distance_to_cell(int i, int j, double x, double y) {
    return std::max(std::max({0.0, x - (i + 1), i - x}), std::max({0.0, y - (j + 1), j - y}));
}

// Whether a ray of quadrant q (ray_quadrant) can reach the cell at offset (dx, dy) from C.
inline bool reaches(int q, int dx, int dy) {
    return ((q & 1) != 0 ? dx >= 0 : dx <= 0) && ((q & 2) != 0 ? dy >= 0 : dy <= 0);
}

// The bake's cap on a cell's ratios; +infinity where nothing rises above the apex (the bake
// stores kUnboundedConeRatio there).
inline double cap_of(const MaxPyramid& p, float apex) {
    const float top =
        p.top_level == 0
            ? std::max({p.corners[0].r, p.corners[0].g, p.corners[0].b, p.corners[0].a})
            : p.maxima.back()[0];
    return top > apex ? double(std::min(p.width, p.height) - 1) / (double(top) - apex)
                      : std::numeric_limits<double>::infinity();
}

// What the branch-and-bound must give for one cell and quadrant: the least `patch_ratio(corners,
// offset, ceiling)` over every patch of the 3 x 3 tiles around cell (i, j) that the quadrant's
// rays reach, starting from the cap, rounded down to float (the bakes' rounding).
template <typename PatchRatio>
float least_over_the_tiles(const MaxPyramid& p, int i, int j, int q, double cap,
                           PatchRatio patch_ratio) {
    const int w = p.width, h = p.height;
    double best = cap;
    for (int y = -h; y < 2 * h; ++y) {
        for (int x = -w; x < 2 * w; ++x) {
            if (!reaches(q, x - i, y - j)) {
                continue;
            }
            const int ci = ((x % w) + w) % w, cj = ((y % h) + h) % h;
            best = std::min(best, patch_ratio(p.corners[std::size_t(cj * w + ci)],
                                              glm::ivec2(x - i, y - j), best));
        }
    }
    float rounded = float(best);
    if (double(rounded) > best) {
        rounded = std::nextafter(rounded, 0.0f);
    }
    return rounded;
}

}  // namespace parallax::testing
