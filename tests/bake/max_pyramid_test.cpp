// The max pyramid (src/bake/max_pyramid.hpp) and its file (max_pyramid_file.hpp): every node
// equals a brute-force maximum over the corners of the cells it covers, wrapped, on square,
// power-of-two, odd and one-texel sizes; the textures put each node where the shader's
// texelFetch reads it, at GL's mip sizes; the file round-trips bit for bit and reports damage.
#include <algorithm>
#include <random>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "bake/max_pyramid.hpp"
#include "bake/max_pyramid_file.hpp"
#include "bake/max_pyramid_textures.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"
#include "support/text_file.hpp"

namespace parallax {
namespace {

constexpr std::uint64_t kHash = 0xfedcba9876543210ull;

Texture2D random_heights(int width, int height, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    TextureLevel level{width, height, {}};
    for (int i = 0; i < width * height; ++i) {
        level.texels.push_back(glm::vec4(0.0f, 0.0f, 0.0f, unit(rng)));
    }
    Texture2D t;
    t.levels.push_back(level);
    return t;
}

float height_at(const Texture2D& t, int x, int y) {
    const TextureLevel& l = t.levels[0];
    return l.texels[std::size_t((y % l.height) * l.width + x % l.width)].a;
}

// The largest corner of any cell in [x0, x1) x [y0, y1), corners wrapped.
float brute_max(const Texture2D& t, int x0, int x1, int y0, int y1) {
    float m = -1.0f;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            for (int j = 0; j <= 1; ++j) {
                for (int i = 0; i <= 1; ++i) {
                    m = std::max(m, height_at(t, x + i, y + j));
                }
            }
        }
    }
    return m;
}

const std::pair<int, int> kSizes[] = {{16, 16}, {12, 10}, {7, 5}, {1, 1}, {1, 9}, {33, 4}};

TEST(MaxPyramid, EveryNodeIsTheMaximumOverItsCellsCorners) {
    unsigned seed = 1;
    for (const auto& [w, h] : kSizes) {
        const Texture2D t = random_heights(w, h, seed++);
        const MaxPyramid p = bake_max_pyramid(t);
        ASSERT_EQ(p.top_level, max_pyramid_top_level(w, h));
        EXPECT_EQ(p.nodes_x(p.top_level), 1);
        EXPECT_EQ(p.nodes_y(p.top_level), 1);
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                const glm::vec4 c = p.corners[std::size_t(y * w + x)];
                EXPECT_EQ(c, glm::vec4(height_at(t, x, y), height_at(t, x + 1, y),
                                       height_at(t, x, y + 1), height_at(t, x + 1, y + 1)));
            }
        }
        for (int k = 1; k <= p.top_level; ++k) {
            const int side = 1 << k;
            for (int y = 0; y < p.nodes_y(k); ++y) {
                for (int x = 0; x < p.nodes_x(k); ++x) {
                    const float expected = brute_max(t, x * side, std::min((x + 1) * side, w),
                                                     y * side, std::min((y + 1) * side, h));
                    EXPECT_EQ(p.maxima[std::size_t(k - 1)][std::size_t(y * p.nodes_x(k) + x)],
                              expected)
                        << w << "x" << h << " level " << k << " node " << x << "," << y;
                }
            }
        }
    }
}

TEST(MaxPyramid, TexturesHoldEachNodeWhereTexelFetchReadsIt) {
    const Texture2D t = random_heights(12, 10, 7);
    const MaxPyramid p = bake_max_pyramid(t);
    const MaxPyramidTextures textures = make_max_pyramid_textures(p, kHash);
    ASSERT_EQ(textures.pyramid.levels.size(), std::size_t(p.top_level) + 1);
    EXPECT_EQ(textures.params.width, 12);
    EXPECT_EQ(textures.params.height, 10);
    EXPECT_EQ(textures.params.top_level, 4);
    for (int k = 0; k <= p.top_level; ++k) {
        const TextureLevel& level = textures.pyramid.levels[std::size_t(k)];
        // GL's sizes for a 16 x 16 base: what glTexStorage2D allocates.
        EXPECT_EQ(level.width, std::max(1, 16 >> k));
        EXPECT_EQ(level.height, std::max(1, 16 >> k));
        for (int y = 0; y < p.nodes_y(k); ++y) {
            for (int x = 0; x < p.nodes_x(k); ++x) {
                const glm::vec4 texel = level.texels[std::size_t(y * level.width + x)];
                if (k == 0) {
                    EXPECT_EQ(texel, p.corners[std::size_t(y * 12 + x)]);
                } else {
                    EXPECT_EQ(texel.r,
                              p.maxima[std::size_t(k - 1)][std::size_t(y * p.nodes_x(k) + x)]);
                }
            }
        }
    }
}

TEST(MaxPyramid, RefusesMaterialsBeyondTheTextureLimit) {
    Texture2D t;
    t.levels.push_back(TextureLevel{kMaxPyramidSide + 1, 1, {}});
    EXPECT_THROW(bake_max_pyramid(t), Error);
}

TEST(MaxPyramidFile, RoundTripIsExactAndNeverOverwritesUnlessAsked) {
    testing::TempDir dir;
    const MaxPyramid p = bake_max_pyramid(random_heights(7, 5, 3));
    write_max_pyramid_file(dir / "p.pxmaxmip", p, kHash);
    const MaxPyramidFile read = read_max_pyramid_file(dir / "p.pxmaxmip", kHash);
    EXPECT_EQ(read.material_hash, kHash);
    EXPECT_EQ(read.pyramid.width, 7);
    EXPECT_EQ(read.pyramid.height, 5);
    EXPECT_EQ(read.pyramid.top_level, p.top_level);
    EXPECT_EQ(read.pyramid.corners, p.corners);
    EXPECT_EQ(read.pyramid.maxima, p.maxima);
    EXPECT_THROW(write_max_pyramid_file(dir / "p.pxmaxmip", p, kHash), Error);
    testing::write_text(dir / "keep.pxmaxmip", "keep");
    EXPECT_THROW(write_max_pyramid_file(dir / "keep.pxmaxmip", p, kHash), Error);
    EXPECT_EQ(testing::read_text(dir / "keep.pxmaxmip"), "keep");
}

void expect_read_error(const std::filesystem::path& path, const std::string& part,
                       std::optional<std::uint64_t> hash = std::nullopt) {
    testing::expect_file_error([&] { read_max_pyramid_file(path, hash); }, path, part);
}

// The frame (magic, version, checksums) is baked_file.cpp's, tested in full by the distance file's
// tests; these are the faults of this file's own fields and payload.
TEST(MaxPyramidFile, DamageIsAnErrorNamingTheFault) {
    testing::TempDir dir;
    const std::filesystem::path good = dir / "good.pxmaxmip";
    write_max_pyramid_file(good, bake_max_pyramid(random_heights(7, 5, 3)), kHash);
    testing::expect_baked_frame_faults(
        dir.path(), good, "is not a max pyramid file", 60, kHash + 1,
        [](const std::filesystem::path& path, std::optional<std::uint64_t> hash) {
            read_max_pyramid_file(path, hash);
        });
    const std::string bytes = testing::read_text(good);
    // A header that claims the largest size over a small payload (its checksum made right): an
    // error from the file's size, before 4 GB are allocated for the payload.
    std::string huge = bytes;
    for (int offset : {12, 16}) {
        for (int i = 0; i < 4; ++i) {
            huge[std::size_t(offset + i)] = char((kMaxPyramidSide >> (8 * i)) & 0xff);
        }
    }
    const std::uint64_t checksum = fnv1a64(reinterpret_cast<const std::uint8_t*>(huge.data()), 36);
    for (int i = 0; i < 8; ++i) {
        huge[std::size_t(36 + i)] = char((checksum >> (8 * i)) & 0xff);
    }
    testing::write_text(dir / "huge", huge);
    expect_read_error(dir / "huge", "is truncated: expected 4652881280 bytes");
}

TEST(MaxPyramidFile, CachePathFollowsXdgAndEveryKeyInput) {
    testing::TempDir dir;
    setenv("XDG_CACHE_HOME", dir.path().c_str(), 1);
    const std::filesystem::path base = max_pyramid_cache_path(kHash, 512, 512);
    EXPECT_EQ(base.parent_path(), dir.path() / "parallax" / "maxmip");
    EXPECT_EQ(base.extension(), ".pxmaxmip");
    const std::set<std::filesystem::path> paths = {
        base, max_pyramid_cache_path(kHash + 1, 512, 512), max_pyramid_cache_path(kHash, 256, 512),
        max_pyramid_cache_path(kHash, 512, 256)};
    EXPECT_EQ(paths.size(), 4u);
}

}  // namespace
}  // namespace parallax
