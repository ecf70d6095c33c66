// "cobbles": rounded stones on a jittered 6 x 6 grid per tile (cellular / Voronoi pattern), each
// stone a dome over its cell, separated by low gaps of earth. Lengths below are in cell units.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/procedural_common.hpp"

namespace parallax::procedural {
namespace {

constexpr int kCells = 6;
constexpr float kJitter = 0.7f;  // feature points lie within +-0.35 of their cell's centre
constexpr float kGapHalfWidth = 0.05f;
constexpr float kDomeWidth = 0.32f;  // distance from the gap over which a stone rises
constexpr float kGapLow = 0.08f;     // gap D spans [kGapLow, kGapLow + 0.12]

// Each cell's feature point relative to the cell's corner; cells outside the tile repeat it.
struct Jitter {
    glm::vec2 offset[kCells][kCells];
};

const Jitter& jitter() {
    static const Jitter table = [] {
        Jitter t;
        for (int y = 0; y < kCells; ++y) {
            for (int x = 0; x < kCells; ++x) {
                t.offset[y][x] =
                    0.5f + kJitter * (glm::vec2(random01(x, y, 11), random01(x, y, 12)) - 0.5f);
            }
        }
        return t;
    }();
    return table;
}

glm::vec2 feature_point(glm::ivec2 cell) {
    return glm::vec2(cell) +
           jitter().offset[wrap_index(cell.y, kCells)][wrap_index(cell.x, kCells)];
}

// The nearest feature point's cell (wrapped into the tile), the distance to that point, and
// the exact distance to the Voronoi border: the nearest bisector between it and any other point.
struct Cell {
    glm::ivec2 id;
    float centre_distance;
    float edge_distance;
};

Cell nearest_cell(glm::vec2 p) {
    const glm::ivec2 home(glm::floor(p));
    glm::ivec2 nearest = home;
    float nearest_d2 = std::numeric_limits<float>::max();
    // With points within +-0.35 of their centres, the nearest lies in the 3 x 3 neighbourhood.
    for (int j = -1; j <= 1; ++j) {
        for (int i = -1; i <= 1; ++i) {
            const glm::ivec2 c = home + glm::ivec2(i, j);
            const glm::vec2 d = feature_point(c) - p;
            const float d2 = glm::dot(d, d);
            if (d2 < nearest_d2) {
                nearest_d2 = d2;
                nearest = c;
            }
        }
    }
    const glm::vec2 a = feature_point(nearest);
    float edge = std::numeric_limits<float>::max();
    // Every neighbour whose bisector can be nearest lies in the 5 x 5 around the nearest cell.
    for (int j = -2; j <= 2; ++j) {
        for (int i = -2; i <= 2; ++i) {
            if (i == 0 && j == 0) {
                continue;
            }
            const glm::vec2 b = feature_point(nearest + glm::ivec2(i, j));
            edge = std::min(edge, glm::dot(0.5f * (a + b) - p, glm::normalize(b - a)));
        }
    }
    return {glm::ivec2(wrap_index(nearest.x, kCells), wrap_index(nearest.y, kCells)),
            std::sqrt(nearest_d2), edge};
}

glm::vec4 cobble_texel(glm::vec2 st) {
    const Cell cell = nearest_cell(st * float(kCells));
    const float gap_height = kGapLow + 0.12f * tile_fbm(st, 32, 3, 21);
    // Irregular outlines: the border distance wobbles by up to +-0.05 cell.
    const float edge = cell.edge_distance - kGapHalfWidth + (tile_fbm(st, 12, 3, 23) - 0.5f) * 0.1f;
    if (edge <= 0.0f) {
        static const glm::vec3 kEarth = srgb(0.27f, 0.23f, 0.18f);
        return glm::vec4(kEarth * (0.7f + 0.6f * tile_fbm(st, 64, 3, 22)), gap_height);
    }

    // Quarter-circle rise from the gap, then a gentle crown towards the stone's centre.
    const float h = std::min(edge / kDomeWidth, 1.0f);
    const float dome = std::sqrt(h * (2.0f - h));
    const float crown = 1.0f - 0.12f * cell.centre_distance * cell.centre_distance;
    const float top = 0.88f + 0.12f * random01(cell.id.x, cell.id.y, 24);
    const float surface = top * crown - 0.05f * tile_fbm(st, 24, 4, 25);
    const float height = gap_height + (surface - gap_height) * dome;

    static const glm::vec3 kPalette[4] = {srgb(0.55f, 0.54f, 0.52f), srgb(0.60f, 0.54f, 0.47f),
                                          srgb(0.52f, 0.42f, 0.33f), srgb(0.49f, 0.50f, 0.52f)};
    const glm::vec3 base = kPalette[int(random01(cell.id.x, cell.id.y, 26) * 4.0f)];
    const float brightness = 0.75f + 0.4f * random01(cell.id.x, cell.id.y, 27);
    const float mottle = 0.8f + 0.4f * tile_fbm(st, 48, 4, 28);
    const glm::vec3 colour = base * brightness * mottle * (0.65f + 0.35f * dome);
    return glm::vec4(colour, height);
}

}  // namespace

ImageF generate_cobbles(int size) {
    return render_tile(size, cobble_texel);
}

}  // namespace parallax::procedural
