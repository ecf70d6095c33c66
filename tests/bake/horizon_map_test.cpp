// The horizon map (src/bake/horizon_map.hpp) and its file (horizon_map_file.hpp): the exact
// slope of each cell's quadratic equals a brute-force march along the ray at 1/512 of a cell to
// the march's own resolution, and is never below it, on random fields of square and odd sizes and
// one-texel posts; closed forms for a post seen along an axis and across the tile's edge; the
// codes are the slopes' stored form and the textures put each where the shader reads it; the
// file round-trips and reports damage; the cache path covers every key input.
#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "bake/horizon_map.hpp"
#include "bake/horizon_map_file.hpp"
#include "bake/horizon_map_textures.hpp"
#include "core/error.hpp"
#include "core/shared_types.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"
#include "support/text_file.hpp"

namespace parallax {
namespace {

constexpr std::uint64_t kHash = 0x0123456789abcdefull;

Texture2D heights_texture(int width, int height, const std::vector<float>& heights) {
    TextureLevel level{width, height, {}};
    for (const float h : heights) {
        level.texels.push_back(glm::vec4(0.0f, 0.0f, 0.0f, h));
    }
    Texture2D t;
    t.levels.push_back(level);
    return t;
}

Texture2D random_heights(int width, int height, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<float> h;
    for (int i = 0; i < width * height; ++i) {
        h.push_back(unit(rng));
    }
    return heights_texture(width, height, h);
}

// One-texel posts of height 1 on a floor of 0.2, at random texels (sharp features).
Texture2D posts(int width, int height, int count, unsigned seed) {
    std::mt19937 rng(seed);
    std::vector<float> h(std::size_t(width * height), 0.2f);
    for (int i = 0; i < count; ++i) {
        h[rng() % h.size()] = 1.0f;
    }
    return heights_texture(width, height, h);
}

double bilinear(const HeightField& f, double x, double y) {
    const double x0 = std::floor(x), y0 = std::floor(y);
    const double ax = x - x0, ay = y - y0;
    const int i = int(x0), j = int(y0);
    return (1 - ax) * (1 - ay) * f.at(i, j) + ax * (1 - ay) * f.at(i + 1, j) +
           (1 - ax) * ay * f.at(i, j + 1) + ax * ay * f.at(i + 1, j + 1);
}

// The largest (h(t) - h0) / t at t = δ, 2δ, ... up to 1 uv, δ = 1/512 of a cell's width along
// the ray (heights per uv unit, at least 0).
double marched_slope(const HeightField& f, int x, int y, double phi) {
    const double dx = f.width * std::cos(phi), dy = f.height * std::sin(phi);
    const double step = 1.0 / 512.0 / std::max(std::fabs(dx), std::fabs(dy));
    const double h0 = f.at(x, y);
    double best = 0.0;
    for (double t = step; t <= 1.0; t += step) {
        best = std::max(best, (bilinear(f, x + t * dx, y + t * dy) - h0) / t);
    }
    return best;
}

TEST(HorizonMap, ExactSlopeMatchesAFineMarchOnRandomFieldsAndPosts) {
    int compared = 0;
    double worst = 0.0;
    for (const auto& [field_texture, name] : {std::pair{random_heights(16, 16, 1), "noise 16x16"},
                                              std::pair{random_heights(13, 9, 2), "noise 13x9"},
                                              std::pair{posts(24, 24, 12, 3), "posts 24x24"}}) {
        const HeightField f = level0_heights(field_texture);
        std::mt19937 rng(7);
        for (int n = 0; n < 60; ++n) {
            const int x = int(rng() % unsigned(f.width)), y = int(rng() % unsigned(f.height));
            const double phi = 2.0 * std::numbers::pi * double(rng() % 64) / 64.0;
            const double exact = horizon_slope(f, x, y, phi);
            const double marched = marched_slope(f, x, y, phi);
            // A march sample never exceeds the maximum; the march misses it by at most the slope's
            // change over half a step (1/1024 of a cell), well under 0.01 height per cell here.
            const double per_cell = std::max(f.width, f.height);
            EXPECT_GE(exact, marched - 1e-9) << name << " at " << x << "," << y << " phi " << phi;
            EXPECT_LE(exact - marched, 0.01 * per_cell)
                << name << " at " << x << "," << y << " phi " << phi;
            worst = std::max(worst, (exact - marched) / per_cell);
            ++compared;
        }
    }
    std::printf(
        "%d rays: the exact slope exceeds the 1/512-cell march by at most %.2e heights "
        "per cell\n",
        compared, worst);
}

TEST(HorizonMap, PostsAlongAnAxisAndAcrossTheTileEdgeHaveTheirClosedForm) {
    // A post of height 1 at texel (3, 2) on a floor of 0 in an 8 x 8 tile: seen from (0, 2) along
    // +u it is 3 texels = 3/8 uv away, slope 8/3; from (6, 2) along +u it is 5 texels on, across
    // the tile's edge (texel 3 of the next tile): 8/5; along -u from (6, 2) it is 3 texels back.
    std::vector<float> h(64, 0.0f);
    h[2 * 8 + 3] = 1.0f;
    const HeightField f = level0_heights(heights_texture(8, 8, h));
    EXPECT_NEAR(horizon_slope(f, 0, 2, 0.0), 8.0 / 3.0, 1e-9);
    EXPECT_NEAR(horizon_slope(f, 6, 2, 0.0), 8.0 / 5.0, 1e-9);
    EXPECT_NEAR(horizon_slope(f, 6, 2, std::numbers::pi), 8.0 / 3.0, 1e-9);
    // Straight along +v from (3, 7) the post is 3 texels on, across the edge.
    EXPECT_NEAR(horizon_slope(f, 3, 7, std::numbers::pi / 2.0), 8.0 / 3.0, 1e-9);
    // From the post's top nothing is higher: a flat horizon.
    EXPECT_EQ(horizon_slope(f, 3, 2, 0.3), 0.0);
    // A non-square tile: 8 x 4 texels, the post at (0, 1) seen from (0, 3) along +v, 2 rows of
    // 1/4 uv each: slope 2.
    std::vector<float> g(32, 0.0f);
    g[1 * 8 + 0] = 1.0f;
    EXPECT_NEAR(
        horizon_slope(level0_heights(heights_texture(8, 4, g)), 0, 3, std::numbers::pi / 2.0), 2.0,
        1e-9);
}

TEST(HorizonMap, CodesAreTheStoredElevationsAndTexturesHoldThemWhereTheShaderReads) {
    EXPECT_EQ(horizon_code(0.0), 0);
    // atan(0.05 * 20) = 45°: half a right angle, 127.5 rounds to 128.
    EXPECT_EQ(horizon_code(20.0), 128);
    EXPECT_EQ(horizon_code(1e30), 255);
    const Texture2D material = random_heights(12, 10, 4);
    const HorizonMap map = bake_horizon_map(material, 8);
    ASSERT_EQ(map.codes.size(), 12u * 10u * 8u);
    const HeightField f = level0_heights(material);
    for (const auto& [x, y] : {std::pair{0, 0}, std::pair{11, 9}, std::pair{5, 3}}) {
        for (int k = 0; k < 8; ++k) {
            const std::uint8_t code = map.codes[(std::size_t(y) * 12 + std::size_t(x)) * 8 + k];
            EXPECT_EQ(code, horizon_code(horizon_slope(f, x, y, 2.0 * std::numbers::pi * k / 8)));
        }
    }
    const HorizonMapTextures textures = make_horizon_map_textures(map, kHash);
    EXPECT_EQ(textures.angles.layers, 2);
    EXPECT_EQ(textures.params.azimuths, 8);
    EXPECT_EQ(textures.angles.storage, TexelStorage::rgba16f);
    const std::size_t texel = 3 * 12 + 5;
    for (int k = 0; k < 8; ++k) {
        // code / 255 to half-float precision (2^-12 relative, a 16th of the code's step).
        EXPECT_NEAR(textures.angles.texels[std::size_t(k / 4) * 120 + texel][k % 4],
                    float(map.codes[texel * 8 + std::size_t(k)]) / 255.0f, 1.0f / 4096.0f);
    }
}

TEST(HorizonMap, AzimuthCountsOutsideTheLayoutAreRefused) {
    const Texture2D material = random_heights(4, 4, 5);
    for (const int bad : {0, 6, 36}) {
        try {
            bake_horizon_map(material, bad);
            ADD_FAILURE() << bad << " azimuths accepted";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("a multiple of 4 in [4, 32]"), std::string::npos)
                << e.what();
        }
    }
}

TEST(HorizonMapFile, RoundTripIsExactAndDamageIsAnErrorNamingTheFault) {
    testing::TempDir dir;
    const std::filesystem::path good = dir / "good.pxhorizon";
    const HorizonMap map = bake_horizon_map(random_heights(7, 5, 6), 12);
    write_horizon_map_file(good, map, kHash);
    const HorizonMapFile read = read_horizon_map_file(good, kHash);
    EXPECT_EQ(read.map.width, 7);
    EXPECT_EQ(read.map.height, 5);
    EXPECT_EQ(read.map.azimuths, 12);
    EXPECT_EQ(read.map.codes, map.codes);
    EXPECT_THROW(write_horizon_map_file(good, map, kHash), Error);  // never overwritten unasked
    testing::expect_baked_frame_faults(
        dir.path(), good, "is not a horizon map file", 60, kHash + 1,
        [](const std::filesystem::path& path, std::optional<std::uint64_t> hash) {
            read_horizon_map_file(path, hash);
        });
}

TEST(HorizonMapFile, CachePathFollowsXdgAndEveryKeyInput) {
    testing::TempDir dir;
    setenv("XDG_CACHE_HOME", dir.path().c_str(), 1);
    const std::filesystem::path base = horizon_map_cache_path(kHash, 256, 256, 8);
    EXPECT_EQ(base.parent_path(), dir.path() / "parallax" / "horizon");
    EXPECT_EQ(base.extension(), ".pxhorizon");
    const std::set<std::filesystem::path> paths = {
        base, horizon_map_cache_path(kHash + 1, 256, 256, 8),
        horizon_map_cache_path(kHash, 128, 256, 8), horizon_map_cache_path(kHash, 256, 128, 8),
        horizon_map_cache_path(kHash, 256, 256, 16)};
    EXPECT_EQ(paths.size(), 5u);
}

}  // namespace
}  // namespace parallax
