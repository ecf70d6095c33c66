// "grates": thin features defined in texels, the case where a truth or a technique that is off
// by a texel is off by a whole feature. Walls exactly one and two texels wide and single-texel
// posts, at D = 1, over a flat floor at D = 0.15. Unlike the other built-in materials the
// layout is not a continuous pattern sampled at texel centres: it is laid out in texels, so a
// one-texel wall is one texel wide at every material size (docs/materials.md).
#include <algorithm>

#include "core/procedural_common.hpp"

namespace parallax::procedural {
namespace {

constexpr float kFloor = 0.15f;
constexpr float kTop = 1.0f;
// Cells of kCellTexels (16 to 31 when the size is not a multiple) hold one kind of feature
// each; below 16 texels the whole tile is one cell. Every cell keeps a floor margin of two
// texels at its start and three at its end, so features of neighbouring cells (and of the
// next tile, under repeat wrap) never touch and no wall gets wider than it was laid out.
constexpr int kCellTexels = 16;
constexpr int kMargin = 2;

enum class Feature { none, wall1, wall2, post };

// What lies at texel (i, j) of a cell of w x h texels whose features run along j (walls are
// columns i = const), for each kind of cell. Positions are counted from the margin.
Feature feature_at(int kind, int i, int j, int w, int h) {
    const int a = i - kMargin;
    const int b = j - kMargin;
    const int last_i = w - kMargin - 2;  // the last texel a feature may occupy (3 texels of
    const int last_j = h - kMargin - 2;  // floor follow it, 2 precede the next cell's)
    if (a < 0 || b < 0 || i > last_i || j > last_j) {
        return Feature::none;
    }
    switch (kind) {
        case 0:  // one-texel walls, 3 texels of floor apart
            return a % 4 == 0 ? Feature::wall1 : Feature::none;
        case 1:  // two-texel walls, 3 texels of floor apart; only whole pairs
            return a % 5 < 2 && i - a % 5 + 1 <= last_i ? Feature::wall2 : Feature::none;
        case 2:  // single-texel posts, 2 texels of floor apart both ways
            return a % 3 == 0 && b % 3 == 0 ? Feature::post : Feature::none;
        default:  // alternating one- and two-texel walls: 1, floor 2, 2, floor 2, ...
            switch (a % 7) {
                case 0:
                    return Feature::wall1;
                case 3:
                case 4:
                    return i - a % 7 + 4 <= last_i ? Feature::wall2 : Feature::none;
                default:
                    return Feature::none;
            }
    }
}

// The palette, linear; computed once.
struct Palette {
    glm::vec3 floor = srgb(0.16f, 0.19f, 0.24f);  // dark slate, mottled
    glm::vec3 wall1 = srgb(0.96f, 0.86f, 0.36f);  // pale yellow
    glm::vec3 wall2 = srgb(0.95f, 0.48f, 0.20f);  // orange
    glm::vec3 post = srgb(0.60f, 0.95f, 0.95f);   // pale cyan
};

}  // namespace

ImageF generate_grates(int size) {
    static const Palette palette;
    ImageF image(size, size, 4);
    const int cells = std::max(1, size / kCellTexels);
    const auto cell_start = [&](int k) { return k * size / cells; };
    for (int cy = 0; cy < cells; ++cy) {
        for (int cx = 0; cx < cells; ++cx) {
            // Every kind in every 2 x 2 block of cells, so any size with 4 cells has them all;
            // the walls' direction and the cell's brightness by hash.
            const int kind = (cx + 2 * cy) % 4;
            const bool rows = random01(cx, cy, 41) < 0.5f;
            const float brightness = 0.85f + 0.25f * random01(cx, cy, 42);
            const int x0 = cell_start(cx), x1 = cell_start(cx + 1);
            const int y0 = cell_start(cy), y1 = cell_start(cy + 1);
            for (int y = y0; y < y1; ++y) {
                for (int x = x0; x < x1; ++x) {
                    const int i = x - x0, j = y - y0, w = x1 - x0, h = y1 - y0;
                    const Feature f =
                        rows ? feature_at(kind, j, i, h, w) : feature_at(kind, i, j, w, h);
                    const glm::vec2 st((float(x) + 0.5f) / float(size),
                                       (float(y) + 0.5f) / float(size));
                    glm::vec4 texel(palette.floor * (0.8f + 0.4f * tile_fbm(st, 16, 3, 43)),
                                    kFloor);
                    if (f != Feature::none) {
                        const glm::vec3 top = f == Feature::wall1   ? palette.wall1
                                              : f == Feature::wall2 ? palette.wall2
                                                                    : palette.post;
                        texel = glm::vec4(glm::min(top * brightness, glm::vec3(1.0f)), kTop);
                    }
                    for (int c = 0; c < 4; ++c) {
                        image.at(x, y, c) = texel[c];
                    }
                }
            }
        }
    }
    return image;
}

}  // namespace parallax::procedural
