// The cone map (src/bake/cone_map.hpp) and its file (cone_map_file.hpp): every cell's cone holds
// no point of the bilinear field, sampled densely over the 3 x 3 tiles around it, and is as wide
// as the samples allow (the bake is exact, the samples only approach the least ratio from above);
// one patch's least ratio is its boundary's, sampled finely; the branch-and-bound gives what
// every patch of the tiles gives; closed forms at a one-texel post and across a tile's edge; the
// texture holds each cell's cones in half floats that only narrow them; the file round-trips bit
// for bit and reports damage.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "bake/cone_map.hpp"
#include "bake/cone_map_file.hpp"
#include "bake/cone_map_textures.hpp"
#include "bake/max_pyramid.hpp"
#include "core/error.hpp"
#include "core/half_float.hpp"
#include "support/cone_fields.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"
#include "support/text_file.hpp"

namespace parallax {
namespace {

using testing::cap_of;
using testing::distance_to_cell;
using testing::field;
using testing::heights_texture;
using testing::random_field;
using testing::reaches;

constexpr std::uint64_t kHash = 0x0123456789abcdefull;

// The test: no sampled point of the field that a ray of a quadrant can reach lies inside
// that quadrant's cone (the cones are conservative), and the least sampled ratio is at most
// 1 / 24 + 1 % above the cone's (the cones are tight). The exact least ratio is often a limit, not
// a value: at a corner of C where a patch touching C comes down to the apex's height, d and h - m
// both tend to 0 and their ratio to d' / h' (0.5 exactly for a patch with corners 0, 1, 1, 0
// touching C at its 0 corner); a grid of 24 samples per cell side comes within a factor
// 1 / (1 - 1/24) of it.
TEST(ConeMap, NoPointOfTheFieldIsInsideACone) {
    const struct {
        int width, height, levels;
    } cases[] = {{6, 5, 0}, {7, 4, 3}, {8, 8, 1}, {5, 7, 0}};
    unsigned seed = 1;
    constexpr int kSteps = 24;
    for (const auto& c : cases) {
        const MaxPyramid p = bake_max_pyramid(random_field(c.width, c.height, seed++, c.levels));
        const ConeMap map = bake_cone_map(p);
        ASSERT_EQ(map.cells.size(), std::size_t(c.width * c.height));
        double loosest = 0.0;
        for (int j = 0; j < c.height; ++j) {
            for (int i = 0; i < c.width; ++i) {
                const ConeCell cone = map.cells[std::size_t(j * c.width + i)];
                const glm::vec4 own = p.corners[std::size_t(j * c.width + i)];
                EXPECT_EQ(cone.apex, std::max({own.r, own.g, own.b, own.a}));
                std::array<double, 4> least;
                least.fill(cap_of(p, cone.apex));
                for (int y = -c.height; y < 2 * c.height; ++y) {
                    for (int x = -c.width; x < 2 * c.width; ++x) {
                        for (int b = 0; b <= kSteps; ++b) {
                            for (int a = 0; a <= kSteps; ++a) {
                                const double px = x + double(a) / kSteps;
                                const double py = y + double(b) / kSteps;
                                const double rise = field(p, px, py) - cone.apex;
                                if (rise <= 0.0) {
                                    continue;
                                }
                                const double d = distance_to_cell(i, j, px, py);
                                for (int q = 0; q < 4; ++q) {
                                    if (!reaches(q, x - i, y - j)) {
                                        continue;
                                    }
                                    ASSERT_GE(d, double(cone.ratios[q]) * rise - 1e-9)
                                        << c.width << "x" << c.height << " cell " << i << "," << j
                                        << " quadrant " << q << ": the field enters the cone at "
                                        << px << "," << py;
                                    least[std::size_t(q)] =
                                        std::min(least[std::size_t(q)], d / rise);
                                }
                            }
                        }
                    }
                }
                for (int q = 0; q < 4; ++q) {
                    const double r = cone.ratios[q];
                    if (r < kUnboundedConeRatio) {
                        EXPECT_LE(least[std::size_t(q)], r * (1.0 + 1.0 / kSteps + 0.01))
                            << "cell " << i << "," << j << " quadrant " << q;
                        loosest = std::max(loosest, least[std::size_t(q)] / r - 1.0);
                    }
                }
            }
        }
        std::printf("%dx%d: samples' least ratio at most %.2f %% above the cones'\n", c.width,
                    c.height, 100.0 * loosest);
    }
}

// One patch: the closed form equals the least ratio over its boundary and its equal-distance
// line sampled at 20 000 points each (the true minimum lies on them), from below by at most
// 1e-6 relative; no interior sample is lower.
TEST(ConeMap, PatchRatioIsTheLeastOverThePatch) {
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::uniform_int_distribution<int> offset(-3, 3);
    int compared = 0;
    for (int n = 0; n < 300; ++n) {
        const glm::vec4 corners(unit(rng), unit(rng), unit(rng), unit(rng));
        const glm::ivec2 o(offset(rng), offset(rng));
        if (o == glm::ivec2(0)) {
            continue;
        }
        const double apex = 0.6 * unit(rng);
        const auto h = [&](double s, double u) {
            return (1 - s) * (1 - u) * corners.r + s * (1 - u) * corners.g +
                   (1 - s) * u * corners.b + s * u * corners.a;
        };
        const auto ratio = [&](double s, double u) {
            const double rise = h(s, u) - apex;
            return rise > 0.0 ? distance_to_cell(0, 0, o.x + s, o.y + u) / rise
                              : std::numeric_limits<double>::infinity();
        };
        double sampled = std::numeric_limits<double>::infinity();
        constexpr int kFine = 20000;
        for (int k = 0; k <= kFine; ++k) {
            const double a = double(k) / kFine;
            sampled = std::min({sampled, ratio(a, 0), ratio(a, 1), ratio(0, a), ratio(1, a)});
            // The lines where the two axes' distances are equal cross the patch diagonally.
            sampled = std::min({sampled, ratio(a, a), ratio(a, 1 - a)});
            for (int shift = -3; shift <= 3; ++shift) {
                const double u = a + shift;
                if (u >= 0 && u <= 1) {
                    sampled = std::min({sampled, ratio(a, u), ratio(a, 1 - u)});
                }
            }
        }
        const double exact = patch_cone_ratio(corners, o, apex);
        for (int k = 0; k < 2000; ++k) {
            ASSERT_GE(ratio(unit(rng), unit(rng)), exact * (1 - 1e-9));
        }
        if (std::isinf(sampled)) {
            EXPECT_TRUE(std::isinf(exact));
            continue;
        }
        EXPECT_LE(exact, sampled * (1 + 1e-9)) << "offset " << o.x << "," << o.y;
        EXPECT_GE(exact, sampled * (1 - 1e-6)) << "offset " << o.x << "," << o.y;
        ++compared;
    }
    EXPECT_GT(compared, 100);
}

// The branch-and-bound reaches every patch that lowers a ratio: it gives, bit for bit, the least
// of patch_cone_ratio over every cell of the 3 x 3 tiles that the quadrant's rays reach, capped.
TEST(ConeMap, SearchEqualsEveryPatchOfTheTiles) {
    unsigned seed = 20;
    for (const auto& [w, h] : {std::pair{16, 16}, std::pair{13, 9}, std::pair{32, 5}}) {
        ++seed;  // odd seeds: four height steps, even: noise
        const MaxPyramid p = bake_max_pyramid(random_field(w, h, seed, seed % 2 ? 4 : 0));
        const ConeMap map = bake_cone_map(p);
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
                            return patch_cone_ratio(corners, offset, cone.apex, best);
                        });
                    EXPECT_EQ(cone.ratios[q], expected)
                        << w << "x" << h << " cell " << i << "," << j << " quadrant " << q;
                }
            }
        }
    }
}

// One post of height 1 at texel (4, 4) of a flat 9 x 9 floor at 0. Cell (2, 4) has corners at 0;
// towards +x the post's slope next to it rises 1 per cell, s / (s (1 - u)) >= 1: r = 1; towards
// -x the nearest post is the left tile's, its top at x = -5, 7 cells from the cell. Cell (1, 4)
// sees the post's top two cells away towards +x (r = 2) and 6 towards -x. A post at texel
// (0, 0) of an 8 x 8 floor lies one cell from cell (6, 0) in the next tile (x = 8), six cells
// back in its own: r = 1 towards +x only if the bake tiles.
TEST(ConeMap, ClosedFormsAtAPostAndAcrossTheTilesEdge) {
    const auto towards = [](const ConeCell& c, bool plus_x) {
        // The ratio both y quadrants of that x direction see (the posts lie in C's row).
        EXPECT_EQ(c.ratios[ray_quadrant(plus_x, false)], c.ratios[ray_quadrant(plus_x, true)]);
        return c.ratios[ray_quadrant(plus_x, false)];
    };
    std::vector<float> floor(81, 0.0f);
    floor[4 * 9 + 4] = 1.0f;
    const ConeMap post = bake_cone_map(bake_max_pyramid(heights_texture(9, 9, floor)));
    EXPECT_FLOAT_EQ(towards(post.cells[4 * 9 + 2], true), 1.0f);
    EXPECT_FLOAT_EQ(towards(post.cells[4 * 9 + 2], false), 7.0f);
    EXPECT_FLOAT_EQ(towards(post.cells[4 * 9 + 1], true), 2.0f);
    EXPECT_FLOAT_EQ(towards(post.cells[4 * 9 + 1], false), 6.0f);
    // A cell with the post as a corner: at the top, nothing rises above it.
    EXPECT_EQ(post.cells[4 * 9 + 4].apex, 1.0f);
    EXPECT_EQ(post.cells[4 * 9 + 4].ratios, glm::vec4(kUnboundedConeRatio));
    std::vector<float> edge(64, 0.0f);
    edge[0] = 1.0f;
    const ConeMap tiled = bake_cone_map(bake_max_pyramid(heights_texture(8, 8, edge)));
    EXPECT_FLOAT_EQ(towards(tiled.cells[6], true), 1.0f);
    EXPECT_FLOAT_EQ(towards(tiled.cells[6], false), 6.0f);
    EXPECT_FLOAT_EQ(towards(tiled.cells[3], true), 4.0f);   // texel 8 four cells on
    EXPECT_FLOAT_EQ(towards(tiled.cells[3], false), 3.0f);  // texel 0 three cells back
    // A flat field: nothing rises above any cell.
    const ConeMap flat =
        bake_cone_map(bake_max_pyramid(heights_texture(4, 3, std::vector(12, 0.3f))));
    for (const ConeCell& cell : flat.cells) {
        EXPECT_EQ(cell, (ConeCell{0.3f, glm::vec4(kUnboundedConeRatio)}));
    }
}

TEST(ConeMap, TexturesHoldEachCellWhereTexelFetchReadsIt) {
    const ConeMap map = bake_cone_map(bake_max_pyramid(random_field(7, 5, 9)));
    const ConeMapTextures textures = make_cone_map_textures(map, kHash);
    ASSERT_EQ(textures.cones.levels.size(), 1u);
    const TextureLevel& level = textures.cones.levels[0];
    ASSERT_EQ(level.width, 7);
    ASSERT_EQ(level.height, 10);  // rays towards -y read rows 0 .. 4, towards +y 5 .. 9
    EXPECT_EQ(textures.cones.storage, TexelStorage::rgba16f);
    for (std::size_t k = 0; k < map.cells.size(); ++k) {
        const ConeCell& c = map.cells[k];
        const glm::vec4 down(half_at_or_above(c.apex), half_at_or_below(c.ratios[0]),
                             half_at_or_below(c.ratios[1]), 1.0f);
        const glm::vec4 up(half_at_or_above(c.apex), half_at_or_below(c.ratios[2]),
                           half_at_or_below(c.ratios[3]), 1.0f);
        EXPECT_EQ(level.texels[k], down);
        EXPECT_EQ(level.texels[k + 35], up);
        // Rounding only narrows the cone: the apex no lower, no ratio wider.
        EXPECT_GE(down.r, c.apex);
        for (int q = 0; q < 2; ++q) {
            EXPECT_LE(down[1 + q], c.ratios[q]);
            EXPECT_LE(up[1 + q], c.ratios[2 + q]);
        }
    }
}

TEST(ConeMapFile, RoundTripIsExactAndNeverOverwritesUnlessAsked) {
    testing::TempDir dir;
    const ConeMap map = bake_cone_map(bake_max_pyramid(random_field(7, 5, 3)));
    write_cone_map_file(dir / "c.pxcone", map, kHash);
    const ConeMapFile read = read_cone_map_file(dir / "c.pxcone", kHash);
    EXPECT_EQ(read.material_hash, kHash);
    EXPECT_EQ(read.map.width, 7);
    EXPECT_EQ(read.map.height, 5);
    EXPECT_EQ(read.map.cells, map.cells);
    EXPECT_THROW(write_cone_map_file(dir / "c.pxcone", map, kHash), Error);
    testing::write_text(dir / "keep.pxcone", "keep");
    EXPECT_THROW(write_cone_map_file(dir / "keep.pxcone", map, kHash), Error);
    EXPECT_EQ(testing::read_text(dir / "keep.pxcone"), "keep");
}

// The frame (magic, version, checksums) is baked_file.cpp's, tested by the distance file's tests;
// these are this file's own faults.
TEST(ConeMapFile, DamageIsAnErrorNamingTheFault) {
    testing::TempDir dir;
    const std::filesystem::path good = dir / "good.pxcone";
    ConeMap map = bake_cone_map(bake_max_pyramid(random_field(7, 5, 3)));
    write_cone_map_file(good, map, kHash);
    const auto read = [](const std::filesystem::path& path, std::optional<std::uint64_t> hash) {
        read_cone_map_file(path, hash);
    };
    testing::expect_baked_frame_faults(dir.path(), good, "is not a cone map file", 50, kHash + 1,
                                       read);
    map.cells[3].ratios[2] = -1.0f;  // written whole, checksums right: only the value is wrong
    const std::filesystem::path negative = dir / "negative.pxcone";
    write_cone_map_file(negative, map, kHash);
    testing::expect_file_error([&] { read(negative, std::nullopt); }, negative,
                               "negative cone ratio");
}

TEST(ConeMapFile, CachePathFollowsXdgAndEveryKeyInput) {
    testing::TempDir dir;
    setenv("XDG_CACHE_HOME", dir.path().c_str(), 1);
    const std::filesystem::path base = cone_map_cache_path(kHash, 512, 512);
    EXPECT_EQ(base.parent_path(), dir.path() / "parallax" / "cone");
    EXPECT_EQ(base.extension(), ".pxcone");
    const std::set<std::filesystem::path> paths = {base, cone_map_cache_path(kHash + 1, 512, 512),
                                                   cone_map_cache_path(kHash, 256, 512),
                                                   cone_map_cache_path(kHash, 512, 256)};
    EXPECT_EQ(paths.size(), 4u);
}

}  // namespace
}  // namespace parallax
