// The relaxed cone map (src/bake/relaxed_cone_map.hpp): rays from above a cell, in every
// quadrant and at every slope, never come out of the bilinear field while inside the cell's
// relaxed cone (the property the trace relies on); the cones are as wide as the sampled points
// where a ray could come out allow, and never narrower than the conservative cones; the
// branch-and-bound gives what every patch of the tiles gives; closed forms at a post (relaxed
// equals conservative, docs/techniques/relaxed-cone.md) and a plateau (wider); the file and
// textures keep the kind apart from the cone map's.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "bake/cone_map.hpp"
#include "bake/cone_map_file.hpp"
#include "bake/cone_map_textures.hpp"
#include "bake/max_pyramid.hpp"
#include "bake/relaxed_cone_map.hpp"
#include "core/error.hpp"
#include "support/cone_fields.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace parallax {
namespace {

using testing::cap_of;
using testing::distance_to_cell;
using testing::field;
using testing::heights_texture;
using testing::random_field;
using testing::reaches;

constexpr std::uint64_t kHash = 0x0123456789abcdefull;

// Noise (block 0, levels 0), steps (levels > 0) and blocks with flat tops (block > 0).
struct FieldCase {
    int width, height, levels, block;

    Texture2D make(unsigned seed) const {
        return block > 0 ? testing::block_field(width, height, seed, block)
                         : random_field(width, height, seed, levels);
    }
};
constexpr FieldCase kCases[] = {{6, 5, 0, 0}, {7, 4, 3, 0}, {9, 9, 0, 3}, {12, 8, 0, 4}};

// The gradient of the patch of cell (x, y) (any tile) at its coordinates (s, u) in [0, 1]: on
// a cell's edge each of the two patches that meet there gives its own, as the bake takes each
// patch closed.
glm::dvec2 patch_gradient(const MaxPyramid& p, int x, int y, double s, double u) {
    const int i = ((x % p.width) + p.width) % p.width;
    const int j = ((y % p.height) + p.height) % p.height;
    const glm::vec4 c = p.corners[std::size_t(j * p.width + i)];
    const double twist = double(c.r) - c.g - c.b + c.a;
    return {double(c.g) - c.r + twist * u, double(c.b) - c.r + twist * s};
}

// Whether a ray of quadrant q that starts over cell (i, j) can come out of the field at the
// point e = (x + s, y + u) of cell (x, y)'s patch: (e - start) . grad h < 0 for some start of
// the cell behind e in the quadrant's directions (least at a corner of that range).
bool ray_can_come_out(const MaxPyramid& p, int i, int j, int q, int x, int y, double s, double u) {
    const double ex = x + s, ey = y + u;
    const double lo_x = (q & 1) != 0 ? i : std::max(double(i), ex);
    const double hi_x = (q & 1) != 0 ? std::min(double(i + 1), ex) : i + 1;
    const double lo_y = (q & 2) != 0 ? j : std::max(double(j), ey);
    const double hi_y = (q & 2) != 0 ? std::min(double(j + 1), ey) : j + 1;
    if (lo_x > hi_x || lo_y > hi_y) {
        return false;
    }
    const glm::dvec2 g = patch_gradient(p, x, y, s, u);
    double least = std::numeric_limits<double>::infinity();
    for (const double sx : {lo_x, hi_x}) {
        for (const double sy : {lo_y, hi_y}) {
            least = std::min(least, (ex - sx) * g.x + (ey - sy) * g.y);
        }
    }
    return least < 0.0;
}

// The relaxed property, on random fields. Rays start over each cell at or above its
// largest corner and run, in each quadrant, through a point just under the field (by 2 % of its
// rise above the corner) inside the cell's cone, at slopes from 0.02 to 20 heights per cell;
// sampled every 1/64 cell while inside the cone, none passes from under the field to over it (by
// more than 1e-7, float rounding of the corners).
TEST(RelaxedConeMap, NoRayComesOutOfTheFieldInsideACone) {
    unsigned seed = 1;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int rays = 0;
    for (const FieldCase& c : kCases) {
        const MaxPyramid p = bake_max_pyramid(c.make(seed++));
        const ConeMap map = bake_relaxed_cone_map(p);
        for (int j = 0; j < c.height; ++j) {
            for (int i = 0; i < c.width; ++i) {
                const ConeCell cone = map.cells[std::size_t(j * c.width + i)];
                for (int q = 0; q < 4; ++q) {
                    const double r = cone.ratios[q];
                    for (int n = 0; n < 400; ++n) {
                        // A point of the field inside the cone, reached by the quadrant's rays.
                        const glm::dvec2 e(i + (3.0 * unit(rng) - 1.0) * c.width,
                                           j + (3.0 * unit(rng) - 1.0) * c.height);
                        const double rise = field(p, e.x, e.y) - cone.apex;
                        const glm::dvec2 behind((q & 1) != 0 ? std::min(e.x, i + 1.0) - i
                                                             : i + 1.0 - std::max(e.x, double(i)),
                                                (q & 2) != 0 ? std::min(e.y, j + 1.0) - j
                                                             : j + 1.0 - std::max(e.y, double(j)));
                        if (rise <= 0.0 || distance_to_cell(i, j, e.x, e.y) > r * rise ||
                            behind.x <= 0.0 || behind.y <= 0.0) {
                            continue;
                        }
                        // A start over the cell behind it, and the slope through 2 % under it.
                        const glm::dvec2 start((q & 1) != 0 ? i + unit(rng) * behind.x
                                                            : i + 1.0 - unit(rng) * behind.x,
                                               (q & 2) != 0 ? j + unit(rng) * behind.y
                                                            : j + 1.0 - unit(rng) * behind.y);
                        const double slope = 0.02 * std::pow(1000.0, unit(rng));
                        const double run = glm::length(e - start);
                        const double z0 = cone.apex + 0.98 * rise + slope * run;
                        if (run == 0.0) {
                            continue;
                        }
                        const glm::dvec2 w = (e - start) / run;
                        ++rays;
                        bool under = false;
                        for (int k = 1; k < 1 << 16; ++k) {
                            const double t = k / 64.0;
                            const glm::dvec2 at = start + t * w;
                            const double z = z0 - slope * t;
                            if (z < cone.apex ||
                                distance_to_cell(i, j, at.x, at.y) > r * (z - cone.apex)) {
                                break;  // out of the cone, for good: it is convex
                            }
                            const double gap = z - field(p, at.x, at.y);
                            under = under || gap < -1e-7;
                            ASSERT_FALSE(under && gap > 1e-7)
                                << c.width << "x" << c.height << " cell " << i << "," << j
                                << " quadrant " << q << ": a ray came out of the field at " << at.x
                                << "," << at.y;
                        }
                    }
                }
            }
        }
    }
    std::printf("%d rays through the field inside their cones\n", rays);
    EXPECT_GT(rays, 500);
}

// Sampled on a grid of 24 steps per cell side, edges included (each patch closed, with its own
// gradient), over the 3 x 3 tiles: no point where a ray of a quadrant could come out of the field
// lies inside that quadrant's cone, and each relaxed cone holds the conservative one (it excludes
// fewer points). How wide the cones are is the next test's: the region to exclude ends on
// hyperbolas, and the least ratio often lies in a sliver of it that a grid misses.
TEST(RelaxedConeMap, NoPointWhereARayComesOutIsInsideACone) {
    unsigned seed = 1;
    constexpr int kSteps = 24;
    int wider = 0;
    int cones = 0;
    for (const FieldCase& c : kCases) {
        const MaxPyramid p = bake_max_pyramid(c.make(seed++));
        const ConeMap map = bake_relaxed_cone_map(p);
        const ConeMap conservative = bake_cone_map(p);
        for (int j = 0; j < c.height; ++j) {
            for (int i = 0; i < c.width; ++i) {
                const ConeCell cone = map.cells[std::size_t(j * c.width + i)];
                const ConeCell narrow = conservative.cells[std::size_t(j * c.width + i)];
                EXPECT_EQ(cone.apex, narrow.apex);
                for (int q = 0; q < 4; ++q) {
                    EXPECT_GE(cone.ratios[q], narrow.ratios[q]);
                    wider += cone.ratios[q] > narrow.ratios[q] ? 1 : 0;
                    ++cones;
                }
                for (int y = -c.height; y < 2 * c.height; ++y) {
                    for (int x = -c.width; x < 2 * c.width; ++x) {
                        for (int b = 0; b <= kSteps; ++b) {
                            for (int a = 0; a <= kSteps; ++a) {
                                const double s = double(a) / kSteps, u = double(b) / kSteps;
                                const double rise = field(p, x + s, y + u) - cone.apex;
                                if (rise <= 0.0) {
                                    continue;
                                }
                                const double d = distance_to_cell(i, j, x + s, y + u);
                                for (int q = 0; q < 4; ++q) {
                                    if (reaches(q, x - i, y - j) &&
                                        ray_can_come_out(p, i, j, q, x, y, s, u)) {
                                        ASSERT_GE(d, double(cone.ratios[q]) * rise - 1e-9)
                                            << c.width << "x" << c.height << " cell " << i << ","
                                            << j << " quadrant " << q;
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    std::printf("%d of %d relaxed cones wider than the conservative ones\n", wider, cones);
    EXPECT_GT(wider, cones / 10);
}

// One patch, random corners, offsets and quadrants: patch_relaxed_ratio is at most the least
// ratio over 400 x 400 samples of the points to exclude (it is a lower bound, never wider), on
// average within 2 % of it and never below 70 % (its last pieces are 1/64 cell, and a piece takes
// its least ratio over all of it: where the rise above the apex is small, 0.1, a slope of one
// height per cell changes it by 15 % across a piece, and more where the rise is smaller; the
// worst of these 400 draws is 22 % below; the samples, 1/400 cell apart, approach the exact
// least from above).
TEST(RelaxedConeMap, PatchRatioIsTheLeastOverThePointsToExclude) {
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::uniform_int_distribution<int> offset(-3, 3);
    std::uniform_int_distribution<int> quadrant(0, 3);
    const int i = 0, j = 0;
    int compared = 0;
    double loosest = 0.0;
    double mean = 0.0;
    for (int n = 0; n < 400; ++n) {
        glm::vec4 corners;  // drawn in sequence: the same patches whatever the compiler
        for (int k = 0; k < 4; ++k) {
            corners[k] = unit(rng);
        }
        glm::ivec2 o;
        o.x = offset(rng);
        o.y = offset(rng);
        const int q = quadrant(rng);
        if (o == glm::ivec2(0) || !reaches(q, o.x, o.y)) {
            continue;
        }
        const double apex = 0.6 * unit(rng);
        const MaxPyramid one = bake_max_pyramid(heights_texture(1, 1, {0.0f}));
        MaxPyramid p = one;  // a 1 x 1 pyramid whose only patch has these corners
        p.corners[0] = corners;
        double sampled = std::numeric_limits<double>::infinity();
        constexpr int kFine = 400;
        for (int b = 0; b <= kFine; ++b) {
            for (int a = 0; a <= kFine; ++a) {
                const double s = double(a) / kFine, u = double(b) / kFine;
                const double rise = (1 - s) * (1 - u) * corners.r + s * (1 - u) * corners.g +
                                    (1 - s) * u * corners.b + s * u * corners.a - apex;
                if (rise > 0.0 && ray_can_come_out(p, i, j, q, o.x, o.y, s, u)) {
                    sampled = std::min(sampled, distance_to_cell(i, j, o.x + s, o.y + u) / rise);
                }
            }
        }
        const double bake = patch_relaxed_ratio(corners, o, q, apex);
        if (std::isinf(sampled)) {
            EXPECT_GE(bake, patch_cone_ratio(corners, o, apex));
            continue;
        }
        if (sampled == 0.0) {  // a point next to C above the apex: no cone at all
            EXPECT_EQ(bake, 0.0);
            continue;
        }
        EXPECT_LE(bake, sampled * (1 + 1e-9)) << "offset " << o.x << "," << o.y << " q " << q;
        EXPECT_GE(bake, sampled * 0.7) << "offset " << o.x << "," << o.y << " q " << q;
        loosest = std::max(loosest, 1.0 - bake / sampled);
        mean += 1.0 - bake / sampled;
        ++compared;
    }
    mean /= compared;
    std::printf(
        "%d patches: the bake %.2f %% below the samples' least on average, at most %.2f %%\n",
        compared, 100.0 * mean, 100.0 * loosest);
    EXPECT_LT(mean, 0.02);
    EXPECT_GT(compared, 50);
}

// The branch-and-bound reaches every patch that lowers a ratio: bit for bit the least of
// patch_relaxed_ratio over every cell of the 3 x 3 tiles that the quadrant's rays reach, capped.
TEST(RelaxedConeMap, SearchEqualsEveryPatchOfTheTiles) {
    unsigned seed = 20;
    for (const auto& [w, h] : {std::pair{16, 16}, std::pair{13, 9}, std::pair{32, 5}}) {
        ++seed;
        const MaxPyramid p = bake_max_pyramid(random_field(w, h, seed, seed % 2 ? 4 : 0));
        const ConeMap map = bake_relaxed_cone_map(p);
        for (int j = 0; j < h; ++j) {
            for (int i = 0; i < w; ++i) {
                const ConeCell cone = map.cells[std::size_t(j * w + i)];
                const double cap = cap_of(p, cone.apex);
                for (int q = 0; q < 4; ++q) {
                    if (std::isinf(cap)) {
                        EXPECT_EQ(cone.ratios[q], kUnboundedConeRatio);
                        continue;
                    }
                    const float expected = testing::least_over_the_tiles(
                        p, i, j, q, cap, [&](glm::vec4 corners, glm::ivec2 offset, double best) {
                            return patch_relaxed_ratio(corners, offset, q, cone.apex, best);
                        });
                    EXPECT_EQ(cone.ratios[q], expected)
                        << w << "x" << h << " cell " << i << "," << j << " quadrant " << q;
                }
            }
        }
    }
}

// A one-texel post (a tent) is limited at its peak, where the conservative cone is too: the
// same ratios. A ridge three texels wide (texels 4 to 6 of each row of a 12 x 12 floor at 0)
// has a flat top no ray comes out of: cell (1, j)'s relaxed cone towards +x reaches the far
// edge of the top, 4 cells away, where the conservative one stops at the near foot's top, 2
// away; towards -x the previous tile's ridge ends 9 cells away (conservative: 7).
TEST(RelaxedConeMap, ClosedFormsAtAPostAndARidge) {
    std::vector<float> floor(81, 0.0f);
    floor[4 * 9 + 4] = 1.0f;
    const MaxPyramid post = bake_max_pyramid(heights_texture(9, 9, floor));
    const ConeMap relaxed = bake_relaxed_cone_map(post);
    const ConeMap conservative = bake_cone_map(post);
    for (const int cell : {4 * 9 + 1, 4 * 9 + 2, 2 * 9 + 2, 6 * 9 + 7}) {
        EXPECT_EQ(relaxed.cells[std::size_t(cell)], conservative.cells[std::size_t(cell)])
            << "cell " << cell;
    }
    std::vector<float> ridge(144, 0.0f);
    for (int j = 0; j < 12; ++j) {
        for (int x = 4; x <= 6; ++x) {
            ridge[std::size_t(j * 12 + x)] = 1.0f;
        }
    }
    const MaxPyramid p = bake_max_pyramid(heights_texture(12, 12, ridge));
    const ConeCell wide = bake_relaxed_cone_map(p).cells[12 + 1];
    const ConeCell narrow = bake_cone_map(p).cells[12 + 1];
    for (const bool plus_y : {false, true}) {
        EXPECT_FLOAT_EQ(wide.ratios[ray_quadrant(true, plus_y)], 4.0f);
        EXPECT_FLOAT_EQ(narrow.ratios[ray_quadrant(true, plus_y)], 2.0f);
        EXPECT_FLOAT_EQ(wide.ratios[ray_quadrant(false, plus_y)], 9.0f);
        EXPECT_FLOAT_EQ(narrow.ratios[ray_quadrant(false, plus_y)], 7.0f);
    }
}

// The relaxed map's file is the cone map's layout under its own magic: it round-trips, and
// neither kind's reader takes the other's file.
TEST(RelaxedConeMap, FileAndTexturesKeepTheKindApart) {
    const ConeMap map = bake_relaxed_cone_map(bake_max_pyramid(random_field(7, 5, 3)));
    const testing::TempDir dir;
    const std::filesystem::path file = dir / "r.pxrcone";
    write_cone_map_file(file, map, kHash, false, DataKind::relaxed_cone);
    const ConeMapFile read = read_cone_map_file(file, kHash, DataKind::relaxed_cone);
    EXPECT_EQ(read.map.cells, map.cells);
    testing::expect_file_error([&] { read_cone_map_file(file, kHash, DataKind::cone); }, file,
                               "not a cone map file");
    write_cone_map_file(dir / "c.pxcone", map, kHash);
    testing::expect_file_error(
        [&] { read_cone_map_file(dir / "c.pxcone", kHash, DataKind::relaxed_cone); },
        dir / "c.pxcone", "not a relaxed cone map file");
    EXPECT_NE(cone_map_cache_path(kHash, 7, 5, DataKind::relaxed_cone),
              cone_map_cache_path(kHash, 7, 5, DataKind::cone));
    const ConeMapTextures textures = make_cone_map_textures(map, kHash, DataKind::relaxed_cone);
    EXPECT_EQ(textures.kind(), DataKind::relaxed_cone);
    shader::BakedData data{};
    textures.attach(data);
    EXPECT_EQ(data.relaxed_cone.cones.texture, &textures.cones);
    EXPECT_EQ(data.cone.cones.texture, nullptr);
}

}  // namespace
}  // namespace parallax
