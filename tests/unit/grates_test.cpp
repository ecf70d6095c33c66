// The "grates" material: walls exactly one and two texels wide and single-texel posts at D = 1
// over a floor at D = 0.15, laid out in texels, so they keep their width at every size and
// across the tile's seam.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "core/procedural_materials.hpp"

namespace parallax {
namespace {

bool is_top(const ImageF& rgba, int x, int y) {
    const int n = rgba.width;
    return rgba.at((x % n + n) % n, (y % n + n) % n, 3) == 1.0f;
}

// Texels at D = 1 in a straight line through (x, y) along (dx, dy), wrapping around the tile
// as repeat wrap does; at most the tile's side.
int run_length(const ImageF& rgba, int x, int y, int dx, int dy) {
    const int n = rgba.width;
    int length = 1;
    for (int k = 1; k < n && is_top(rgba, x + k * dx, y + k * dy); ++k) {
        ++length;
    }
    for (int k = 1; k < n && length < n && is_top(rgba, x - k * dx, y - k * dy); ++k) {
        ++length;
    }
    return length;
}

// Texels at D = 1, by what they belong to: the count across (the shorter run through the
// texel) is the feature's width; the count along tells walls (at least 8 long) from posts.
struct FeatureCounts {
    int wall1 = 0;  // texels of walls one texel wide
    int wall2 = 0;  // ... two texels wide
    int post = 0;   // single texels with floor all round (8 neighbours)
    int other = 0;  // anything else at D = 1: wider blobs, crossings, short stubs
};

FeatureCounts count_features(const ImageF& rgba) {
    FeatureCounts counts;
    for (int y = 0; y < rgba.height; ++y) {
        for (int x = 0; x < rgba.width; ++x) {
            if (!is_top(rgba, x, y)) {
                continue;
            }
            const int across_x = run_length(rgba, x, y, 1, 0);
            const int across_y = run_length(rgba, x, y, 0, 1);
            const int across = std::min(across_x, across_y);
            const int along = std::max(across_x, across_y);
            int neighbours = 0;
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    neighbours += (dx != 0 || dy != 0) && is_top(rgba, x + dx, y + dy);
                }
            }
            if (along == 1 && neighbours == 0) {
                ++counts.post;
            } else if (across == 1 && along >= 8) {
                ++counts.wall1;
            } else if (across == 2 && along >= 8) {
                ++counts.wall2;
            } else {
                ++counts.other;
            }
        }
    }
    return counts;
}

TEST(Grates, HeightIsTwoLevelFloorAndTop) {
    // Exactly two values: the walls and posts at D = 1 and the floor at 0.15, so every feature's
    // edge is the full step of 0.85 (0.0425 uv at the sweep's depth scale of 0.05).
    for (const int size : {8, 100, 128}) {
        const Material m = builtin_material("grates", size);
        int tops = 0;
        for (int y = 0; y < size; ++y) {
            for (int x = 0; x < size; ++x) {
                const float d = m.rgba.at(x, y, 3);
                ASSERT_TRUE(d == 1.0f || d == 0.15f) << size << ": " << x << "," << y << " " << d;
                tops += d == 1.0f;
            }
        }
        EXPECT_GT(tops, 0) << size;
    }
}

// Counted across each wall, with wrap-around runs, so a wall that merged with another (also
// across the seam, from the next tile) would count as wider. Every texel at D = 1 is part of a
// one- or two-texel wall or a post, at 128 and 512; and 16 times the area holds exactly 16 times
// the features, because the layout is in texels (cells of 16, the same mix of kinds).
TEST(Grates, WallsAreOneAndTwoTexelsWideAtEverySize) {
    const FeatureCounts small = count_features(builtin_material("grates", 128).rgba);
    const FeatureCounts large = count_features(builtin_material("grates", 512).rgba);
    for (const FeatureCounts& c : {small, large}) {
        EXPECT_EQ(c.other, 0);
        EXPECT_GT(c.wall1, 0);
        EXPECT_GT(c.wall2, 0);
        EXPECT_GT(c.post, 0);
        EXPECT_EQ(c.wall2 % 2, 0);  // whole pairs of texels
    }
    EXPECT_EQ(large.wall1, 16 * small.wall1);
    EXPECT_EQ(large.wall2, 16 * small.wall2);
    EXPECT_EQ(large.post, 16 * small.post);
    // 128^2 holds 64 cells, 16 of each kind; a one-texel-wall cell has 3 walls of 11 texels, a
    // mixed cell 2 of each width, a two-texel-wall cell 2 pairs, a post cell 4 x 4 posts.
    EXPECT_EQ(small.wall1, 16 * (3 + 2) * 11);
    EXPECT_EQ(small.wall2, 16 * (2 + 1) * 2 * 11);
    EXPECT_EQ(small.post, 16 * 16);
}

// A size that is not a multiple of the 16-texel cell gives cells of 16 and 17 texels: the
// features are still 1 and 2 texels wide, and nothing else is at D = 1.
TEST(Grates, UnevenCellsKeepTheWidths) {
    const FeatureCounts c = count_features(builtin_material("grates", 100).rgba);
    EXPECT_EQ(c.other, 0);
    EXPECT_GT(c.wall1, 0);
    EXPECT_GT(c.wall2, 0);
    EXPECT_GT(c.post, 0);
}

}  // namespace
}  // namespace parallax
