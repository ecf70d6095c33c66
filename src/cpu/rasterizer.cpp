#include "cpu/rasterizer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

namespace parallax {

TileRect TileBins::rect(int tile, int width, int height) const {
    const int tx = tile % tiles_x;
    const int ty = tile / tiles_x;
    return {tx * kTileSize, ty * kTileSize, std::min((tx + 1) * kTileSize, width),
            std::min((ty + 1) * kTileSize, height)};
}

TileBins bin_triangles(const std::vector<ScreenTriangle>& triangles, int width, int height) {
    TileBins bins;
    bins.tiles_x = (width + kTileSize - 1) / kTileSize;
    bins.tiles_y = (height + kTileSize - 1) / kTileSize;
    bins.triangles.resize(std::size_t(bins.tiles_x) * bins.tiles_y);
    for (int i = 0; i < int(triangles.size()); ++i) {
        const ScreenTriangle& t = triangles[i];
        const glm::vec2 lo = glm::min(glm::min(t.screen[0], t.screen[1]), t.screen[2]);
        const glm::vec2 hi = glm::max(glm::max(t.screen[0], t.screen[1]), t.screen[2]);
        // Pixel centres inside [lo, hi] are those with index in [ceil(lo - .5), floor(hi - .5)].
        const float px0 = std::max(std::ceil(lo.x - 0.5f), 0.0f);
        const float py0 = std::max(std::ceil(lo.y - 0.5f), 0.0f);
        const float px1 = std::min(std::floor(hi.x - 0.5f), float(width - 1));
        const float py1 = std::min(std::floor(hi.y - 0.5f), float(height - 1));
        if (!(px0 <= px1 && py0 <= py1)) {
            continue;  // off screen, or covers no pixel centre
        }
        for (int ty = int(py0) / kTileSize; ty <= int(py1) / kTileSize; ++ty) {
            for (int tx = int(px0) / kTileSize; tx <= int(px1) / kTileSize; ++tx) {
                bins.triangles[std::size_t(ty) * bins.tiles_x + tx].push_back(i);
            }
        }
    }
    return bins;
}

namespace {

// Twice the signed area of (a, b, p): the edge function of edge a -> b.
float edge(glm::vec2 a, glm::vec2 b, glm::vec2 p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// The edge test of `covers` in integer type I: exact as long as products of coordinate
// differences fit.
template <class I>
bool covers_exactly(const ScreenTriangle& t, std::int64_t px, std::int64_t py) {
    const auto edge_function = [&](int a, int b, I qx, I qy) {
        return I(t.fixed[b][0] - t.fixed[a][0]) * (qy - I(t.fixed[a][1])) -
               I(t.fixed[b][1] - t.fixed[a][1]) * (qx - I(t.fixed[a][0]));
    };
    const I area = edge_function(0, 1, I(t.fixed[2][0]), I(t.fixed[2][1]));
    const int sign = area > 0 ? 1 : -1;  // orient every edge so the inside is positive
    for (int i = 0; i < 3; ++i) {
        const int a = i;
        const int b = (i + 1) % 3;
        const I e = edge_function(a, b, I(px), I(py)) * sign;
        if (e > 0) {
            continue;
        }
        const std::int64_t dx = (t.fixed[b][0] - t.fixed[a][0]) * sign;
        const std::int64_t dy = (t.fixed[b][1] - t.fixed[a][1]) * sign;
        const bool top_left = dy < 0 || (dy == 0 && dx > 0);
        if (e < 0 || !top_left) {
            return false;
        }
    }
    return true;
}

}  // namespace

bool covers(const ScreenTriangle& t, int x, int y) {
    constexpr std::int64_t kHalf = std::int64_t(1) << (kSubpixelBits - 1);
    const std::int64_t px = (std::int64_t(x) << kSubpixelBits) + kHalf;
    const std::int64_t py = (std::int64_t(y) << kSubpixelBits) + kHalf;
    // Differences of coordinates under 2^30 multiply within int64; farther vertices (a
    // triangle reaching far off screen) take the 128-bit path.
    constexpr std::int64_t kSmall = std::int64_t(1) << 29;
    bool small = true;
    for (int i = 0; i < 3; ++i) {
        small = small && std::llabs(t.fixed[i][0]) < kSmall && std::llabs(t.fixed[i][1]) < kSmall;
    }
    return small ? covers_exactly<std::int64_t>(t, px, py) : covers_exactly<Int128>(t, px, py);
}

glm::vec3 screen_weights(const ScreenTriangle& t, glm::vec2 p) {
    return glm::vec3(edge(t.screen[1], t.screen[2], p), edge(t.screen[2], t.screen[0], p),
                     edge(t.screen[0], t.screen[1], p)) *
           t.inv_area2;
}

glm::vec3 perspective_weights(const ScreenTriangle& t, glm::vec3 screen) {
    const glm::vec3 w = screen * glm::vec3(t.inv_w[0], t.inv_w[1], t.inv_w[2]);
    return w / (w.x + w.y + w.z);
}

void rasterize_tile(const std::vector<ScreenTriangle>& triangles, const std::vector<int>& bin,
                    const TileRect& rect, std::vector<int>& visible) {
    const int w = rect.x1 - rect.x0;
    const int h = rect.y1 - rect.y0;
    visible.assign(std::size_t(w) * h, -1);
    float depth[kTileSize * kTileSize];
    std::fill(depth, depth + w * h, std::numeric_limits<float>::infinity());
    for (const int index : bin) {
        const ScreenTriangle& t = triangles[index];
        const glm::vec2 lo = glm::min(glm::min(t.screen[0], t.screen[1]), t.screen[2]);
        const glm::vec2 hi = glm::max(glm::max(t.screen[0], t.screen[1]), t.screen[2]);
        // Clamped as floats first: a vertex near the near plane can project far off screen.
        const int x0 = int(std::max(float(rect.x0), std::ceil(lo.x - 0.5f)));
        const int y0 = int(std::max(float(rect.y0), std::ceil(lo.y - 0.5f)));
        const int x1 = int(std::min(float(rect.x1 - 1), std::floor(hi.x - 0.5f)));
        const int y1 = int(std::min(float(rect.y1 - 1), std::floor(hi.y - 0.5f)));
        for (int y = y0; y <= y1; ++y) {
            for (int x = x0; x <= x1; ++x) {
                if (!covers(t, x, y)) {
                    continue;
                }
                const glm::vec3 b = screen_weights(t, glm::vec2(float(x) + 0.5f, float(y) + 0.5f));
                const float z = b.x * t.ndc_depth[0] + b.y * t.ndc_depth[1] + b.z * t.ndc_depth[2];
                const int i = (y - rect.y0) * w + (x - rect.x0);
                if (z < depth[i] && z <= 1.0f) {
                    depth[i] = z;
                    visible[i] = index;
                }
            }
        }
    }
}

int covering_triangle_behind(const std::vector<ScreenTriangle>& triangles,
                             const std::vector<int>& bin, int x, int y, float front_depth,
                             int front) {
    const glm::vec2 centre(float(x) + 0.5f, float(y) + 0.5f);
    float nearest = std::numeric_limits<float>::infinity();
    int found = -1;
    bool after_front = false;  // bin order: an equal depth counts as behind once past `front`
    for (const int index : bin) {
        if (index == front) {
            after_front = true;
            continue;
        }
        const ScreenTriangle& t = triangles[index];
        if (!covers(t, x, y)) {
            continue;
        }
        const glm::vec3 b = screen_weights(t, centre);
        const float z = b.x * t.ndc_depth[0] + b.y * t.ndc_depth[1] + b.z * t.ndc_depth[2];
        const bool behind = z > front_depth || (z == front_depth && after_front);
        if (behind && z < nearest && z <= 1.0f) {
            nearest = z;
            found = index;
        }
    }
    return found;
}

}  // namespace parallax
