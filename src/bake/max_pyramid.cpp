#include "bake/max_pyramid.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace parallax {

int max_pyramid_top_level(int width, int height) {
    int level = 0;
    while ((1 << level) < std::max(width, height)) {
        ++level;
    }
    return level;
}

MaxPyramid bake_max_pyramid(const Texture2D& material) {
    const TextureLevel& heights = material.levels.at(0);
    if (heights.width < 1 || heights.height < 1 || heights.width > kMaxPyramidSide ||
        heights.height > kMaxPyramidSide) {
        throw Error("maxmip: the material is " + std::to_string(heights.width) + " x " +
                    std::to_string(heights.height) + " texels; the max pyramid takes 1 to " +
                    std::to_string(kMaxPyramidSide) + " per side");
    }
    MaxPyramid p;
    p.width = heights.width;
    p.height = heights.height;
    p.top_level = max_pyramid_top_level(p.width, p.height);
    const auto h = [&](int x, int y) {
        return heights
            .texels[std::size_t(y % p.height) * std::size_t(p.width) + std::size_t(x % p.width)]
            .a;
    };
    p.corners.resize(std::size_t(p.width) * std::size_t(p.height));
    for (int y = 0; y < p.height; ++y) {
        for (int x = 0; x < p.width; ++x) {
            p.corners[std::size_t(y) * std::size_t(p.width) + std::size_t(x)] =
                glm::vec4(h(x, y), h(x + 1, y), h(x, y + 1), h(x + 1, y + 1));
        }
    }
    build_max_levels(p);
    return p;
}

void build_max_levels(MaxPyramid& p) {
    // Level k's node (x, y) is the max over its children (2x + i, 2y + j) of level k - 1 that
    // exist (i, j in {0, 1}); level 0's "maximum" is the cell's largest corner.
    const auto level0_max = [&](int x, int y) {
        const glm::vec4 c = p.corners[std::size_t(y) * std::size_t(p.width) + std::size_t(x)];
        return std::max(std::max(c.r, c.g), std::max(c.b, c.a));
    };
    p.maxima.resize(std::size_t(p.top_level));
    for (int level = 1; level <= p.top_level; ++level) {
        const int nx = p.nodes_x(level);
        const int ny = p.nodes_y(level);
        const int child_nx = p.nodes_x(level - 1);
        const int child_ny = p.nodes_y(level - 1);
        std::vector<float>& out = p.maxima[std::size_t(level - 1)];
        out.assign(std::size_t(nx) * std::size_t(ny), 0.0f);
        for (int y = 0; y < ny; ++y) {
            for (int x = 0; x < nx; ++x) {
                float m = std::numeric_limits<float>::lowest();
                for (int cy = 2 * y; cy < std::min(2 * y + 2, child_ny); ++cy) {
                    for (int cx = 2 * x; cx < std::min(2 * x + 2, child_nx); ++cx) {
                        m = std::max(m, level == 1 ? level0_max(cx, cy)
                                                   : p.maxima[std::size_t(level - 2)]
                                                             [std::size_t(cy) * child_nx + cx]);
                    }
                }
                out[std::size_t(y) * std::size_t(nx) + std::size_t(x)] = m;
            }
        }
    }
}

}  // namespace parallax
