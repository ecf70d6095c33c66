// The GLSL samplers of src/core/glsl_compat.hpp against values computed by hand from GL 4.5's
// rules (section 8.14): texel centres at +0.5, wrap before filtering, bilinear weights,
// box-filtered mip levels, lambda = log2(rho), trilinear blending, clamping at the last level, and
// make_texture's image-row flip.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/glsl_compat.hpp"
#include "core/texture.hpp"

namespace parallax::shader {
namespace {

// Bilinear weights that are exactly 0, 0.5 or 1 and sums of a few small integers are exact in
// float, so these comparisons only need room for the rounding of x * (1 - a) + y * a.
constexpr float kExact = 1e-6f;

// An image whose texel (x, y) of the *texture* (row 0 = bottom, v near 0) holds value(x, y) in
// every channel; it undoes make_texture's row flip so the hand computations below read in
// texture rows.
template <class F>
ImageF image_in_texture_rows(int width, int height, F value) {
    ImageF image(width, height, 4);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            for (int c = 0; c < 4; ++c) {
                image.at(x, height - 1 - y, c) = value(x, y);
            }
        }
    }
    return image;
}

// 4x4, texel (x, y) = x + 10 y: every texel distinct, so a wrong texel shows.
Texture2D grid4(Wrap wrap, Filter filter = Filter::linear) {
    return make_texture(image_in_texture_rows(4, 4, [](int x, int y) { return float(x + 10 * y); }),
                        wrap, filter);
}

// 8x8 whose value depends on the column only: x^2 (0, 1, 4, ..., 49). Not linear, so box filtering
// and bilinear interpolation do not commute and every level reads differently. Level 1 columns:
// 0.5, 6.5, 20.5, 42.5; level 2: 3.5, 31.5; level 3: 17.5.
Texture2D squares8(Wrap wrap = Wrap::clamp_to_edge, MipFilter mip = MipFilter::linear) {
    return make_texture(image_in_texture_rows(8, 8, [](int x, int) { return float(x * x); }), wrap,
                        Filter::linear, mip);
}

vec2 texel_centre(int x, int y, int width, int height) {
    return vec2((float(x) + 0.5f) / float(width), (float(y) + 0.5f) / float(height));
}

float lod0(const Texture2D& t, vec2 uv) {
    return textureLod(sampler2D{&t}, uv, 0.0f).x;
}

TEST(Sampler, BilinearAtTexelCentreReturnsTheTexel) {
    for (Wrap wrap : {Wrap::repeat, Wrap::clamp_to_edge}) {
        const Texture2D t = grid4(wrap);
        for (int y = 0; y < 4; ++y) {
            for (int x = 0; x < 4; ++x) {
                const vec4 s = textureLod(sampler2D{&t}, texel_centre(x, y, 4, 4), 0.0f);
                for (int c = 0; c < 4; ++c) {
                    EXPECT_NEAR(s[c], float(x + 10 * y), kExact) << x << "," << y << " c" << c;
                }
            }
        }
    }
}

TEST(Sampler, BilinearHalfWayBetweenCentresAverages) {
    const Texture2D t = grid4(Wrap::clamp_to_edge);
    // u = 2/4 lies on the boundary between columns 1 and 2, half-way between their centres.
    EXPECT_NEAR(lod0(t, vec2(2.0f / 4, texel_centre(0, 1, 4, 4).y)), 0.5f * (11 + 12), kExact);
    // v = 3/4: between rows 2 and 3 of column 0.
    EXPECT_NEAR(lod0(t, vec2(texel_centre(0, 0, 4, 4).x, 3.0f / 4)), 0.5f * (20 + 30), kExact);
    // The corner shared by texels (1,1), (2,1), (1,2), (2,2): the average of the four.
    EXPECT_NEAR(lod0(t, vec2(0.5f, 0.5f)), 0.25f * (11 + 12 + 21 + 22), kExact);
    // A quarter of the way from centre (1,1) to centre (2,1): weights 3/4 and 1/4.
    EXPECT_NEAR(lod0(t, vec2((1.5f + 0.25f) / 4, 1.5f / 4)), 0.75f * 11 + 0.25f * 12, kExact);
}

TEST(Sampler, EdgeWithRepeatBlendsWithTheOppositeEdge) {
    const Texture2D t = grid4(Wrap::repeat);
    const float v_row1 = texel_centre(0, 1, 4, 4).y;
    // u = 0 is half a texel left of column 0's centre: half column 3 (wrapped), half column 0.
    EXPECT_NEAR(lod0(t, vec2(0.0f, v_row1)), 0.5f * (13 + 10), kExact);
    EXPECT_NEAR(lod0(t, vec2(1.0f, v_row1)), 0.5f * (13 + 10), kExact);
    // The same in v: v = 0 blends row 3 into row 0.
    EXPECT_NEAR(lod0(t, vec2(texel_centre(2, 0, 4, 4).x, 0.0f)), 0.5f * (32 + 2), kExact);
    // The corner (0,0) averages the four corner texels.
    EXPECT_NEAR(lod0(t, vec2(0.0f, 0.0f)), 0.25f * (0 + 3 + 30 + 33), kExact);
}

TEST(Sampler, EdgeWithClampToEdgeRepeatsTheEdgeTexel) {
    const Texture2D t = grid4(Wrap::clamp_to_edge);
    const float v_row1 = texel_centre(0, 1, 4, 4).y;
    EXPECT_NEAR(lod0(t, vec2(0.0f, v_row1)), 10.0f, kExact);
    EXPECT_NEAR(lod0(t, vec2(1.0f, v_row1)), 13.0f, kExact);
    EXPECT_NEAR(lod0(t, vec2(0.0f, 0.0f)), 0.0f, kExact);
    EXPECT_NEAR(lod0(t, vec2(1.0f, 1.0f)), 33.0f, kExact);
    // Far outside: the edge texel, not a blend with the opposite edge.
    EXPECT_NEAR(lod0(t, vec2(-0.7f, v_row1)), 10.0f, kExact);
    EXPECT_NEAR(lod0(t, vec2(1.8f, v_row1)), 13.0f, kExact);
    EXPECT_NEAR(lod0(t, vec2(2.3f, -4.0f)), 3.0f, kExact);
}

TEST(Sampler, NearestFilterPicksTheTexelContainingUv) {
    const Texture2D t = grid4(Wrap::repeat, Filter::nearest);
    // Anywhere inside texel (2,1), including just inside its edges.
    for (vec2 uv : {vec2(0.5f, 0.25f), vec2(0.74f, 0.49f), vec2(0.6f, 0.3f)}) {
        EXPECT_NEAR(lod0(t, uv), 12.0f, kExact) << uv.x << "," << uv.y;
    }
    EXPECT_NEAR(lod0(t, vec2(0.7499f, 0.25f)), 12.0f, kExact);
    EXPECT_NEAR(lod0(t, vec2(0.75f, 0.25f)), 13.0f, kExact);
    // Repeat wraps before picking: u = -0.1 is in column 3, u = 1.1 in column 0.
    EXPECT_NEAR(lod0(t, vec2(-0.1f, 0.25f)), 13.0f, kExact);
    EXPECT_NEAR(lod0(t, vec2(1.1f, 0.25f)), 10.0f, kExact);
}

TEST(Sampler, RepeatWrapsNegativeAndLargeUv) {
    const Texture2D t = grid4(Wrap::repeat);
    for (vec2 uv : {vec2(0.3f, 0.6f), vec2(0.05f, 0.95f), vec2(0.5f, 0.125f)}) {
        const float base = lod0(t, uv);
        for (vec2 shift : {vec2(1, 0), vec2(-1, 0), vec2(3, -2), vec2(-7, 5)}) {
            // Adding an integer moves uv by whole periods; only the rounding of uv + shift
            // (a few ulps of 8, about 1e-6 uv = 4e-6 texel, times the texel step of 10) differs.
            EXPECT_NEAR(lod0(t, uv + shift), base, 1e-4f)
                << uv.x << "," << uv.y << " + " << shift.x << "," << shift.y;
        }
    }
}

TEST(Sampler, MipChainSizes) {
    struct Case {
        int width, height;
        std::vector<ivec2> sizes;
    };
    const Case cases[] = {
        {8, 8, {{8, 8}, {4, 4}, {2, 2}, {1, 1}}},
        {5, 3, {{5, 3}, {2, 1}, {1, 1}}},  // floor halving, GL's rule for non-power-of-two
        {1, 8, {{1, 8}, {1, 4}, {1, 2}, {1, 1}}},
        {8, 1, {{8, 1}, {4, 1}, {2, 1}, {1, 1}}},
        {1, 1, {{1, 1}}},
    };
    for (const Case& c : cases) {
        const Texture2D t = make_texture(ImageF(c.width, c.height, 4, 0.0f));
        ASSERT_EQ(t.levels.size(), c.sizes.size()) << c.width << "x" << c.height;
        for (std::size_t l = 0; l < c.sizes.size(); ++l) {
            EXPECT_EQ(textureSize(sampler2D{&t}, int(l)), c.sizes[l])
                << c.width << "x" << c.height << " level " << l;
            EXPECT_EQ(t.levels[l].texels.size(), std::size_t(c.sizes[l].x * c.sizes[l].y));
        }
    }
}

TEST(Sampler, LevelContentsAreBoxAverages) {
    const auto value = [](int x, int y) { return float(x * x + 7 * y * y + x * y); };
    // 8x8: every level-(l+1) texel is the mean of its 2x2 block at level l.
    {
        const Texture2D t = make_texture(image_in_texture_rows(8, 8, value));
        const sampler2D s{&t};
        for (int l = 0; l + 1 < int(t.levels.size()); ++l) {
            const ivec2 size = textureSize(s, l + 1);
            for (int y = 0; y < size.y; ++y) {
                for (int x = 0; x < size.x; ++x) {
                    const float mean = 0.25f * (texelFetch(s, ivec2(2 * x, 2 * y), l).x +
                                                texelFetch(s, ivec2(2 * x + 1, 2 * y), l).x +
                                                texelFetch(s, ivec2(2 * x, 2 * y + 1), l).x +
                                                texelFetch(s, ivec2(2 * x + 1, 2 * y + 1), l).x);
                    // Values up to ~600, averaged: float rounding of a 4-term sum.
                    EXPECT_NEAR(texelFetch(s, ivec2(x, y), l + 1).x, mean, 1e-4f)
                        << "level " << l + 1 << " texel " << x << "," << y;
                }
            }
        }
        // Level 3 (1x1) is the mean of all 64 texels, computed here directly in double.
        double sum = 0;
        for (int y = 0; y < 8; ++y) {
            for (int x = 0; x < 8; ++x) {
                sum += value(x, y);
            }
        }
        EXPECT_NEAR(texelFetch(s, ivec2(0, 0), 3).x, sum / 64, 1e-3);  // rounding of 3 levels
    }
    // 5x3 -> 2x1: column 4 and row 2 are dropped.
    {
        const Texture2D t = make_texture(image_in_texture_rows(5, 3, value));
        const sampler2D s{&t};
        EXPECT_NEAR(texelFetch(s, ivec2(0, 0), 1).x,
                    0.25f * (value(0, 0) + value(1, 0) + value(0, 1) + value(1, 1)), 1e-4f);
        EXPECT_NEAR(texelFetch(s, ivec2(1, 0), 1).x,
                    0.25f * (value(2, 0) + value(3, 0) + value(2, 1) + value(3, 1)), 1e-4f);
        EXPECT_NEAR(texelFetch(s, ivec2(0, 0), 2).x,
                    0.5f * (texelFetch(s, ivec2(0, 0), 1).x + texelFetch(s, ivec2(1, 0), 1).x),
                    1e-4f);
    }
    // 1x8 -> 1x4: pairs of rows.
    {
        const Texture2D t = make_texture(image_in_texture_rows(1, 8, value));
        const sampler2D s{&t};
        for (int y = 0; y < 4; ++y) {
            EXPECT_NEAR(texelFetch(s, ivec2(0, y), 1).x,
                        0.5f * (value(0, 2 * y) + value(0, 2 * y + 1)), 1e-4f)
                << y;
        }
    }
}

// Samples of squares8 at u = 1.5/8, the centre of level-0 column 1 (clamp to edge):
//   level 0: 1
//   level 1: x = 0.75 -> x' = 0.25 between columns 0 and 1: 0.75 * 0.5 + 0.25 * 6.5 = 2
//   level 2: x = 0.375 -> x' = -0.125, both taps clamp to column 0: 3.5
//   level 3: 17.5
constexpr float kU = 1.5f / 8;

TEST(Sampler, LodBlendsLevelsLinearly) {
    const Texture2D t = squares8();
    const sampler2D s{&t};
    const vec2 uv(kU, 0.3f);
    EXPECT_NEAR(textureLod(s, uv, 0.0f).x, 1.0f, kExact);
    EXPECT_NEAR(textureLod(s, uv, 1.0f).x, 2.0f, kExact);
    EXPECT_NEAR(textureLod(s, uv, 2.0f).x, 3.5f, kExact);
    EXPECT_NEAR(textureLod(s, uv, 0.5f).x, 1.5f, kExact);
    EXPECT_NEAR(textureLod(s, uv, 0.25f).x, 0.75f * 1 + 0.25f * 2, kExact);
    EXPECT_NEAR(textureLod(s, uv, 2.5f).x, 0.5f * 3.5f + 0.5f * 17.5f, kExact);
    // Negative lod magnifies from level 0.
    EXPECT_NEAR(textureLod(s, uv, -5.0f).x, 1.0f, kExact);
}

TEST(Sampler, LodClampsAtTheLastLevel) {
    const Texture2D t = squares8();
    const sampler2D s{&t};
    for (float lod : {3.0f, 3.5f, 100.0f, std::numeric_limits<float>::infinity()}) {
        EXPECT_NEAR(textureLod(s, vec2(kU, 0.3f), lod).x, 17.5f, kExact) << lod;
    }
}

TEST(Sampler, MipFilterNearestAndNone) {
    const Texture2D nearest = squares8(Wrap::clamp_to_edge, MipFilter::nearest);
    const Texture2D none = squares8(Wrap::clamp_to_edge, MipFilter::none);
    const vec2 uv(kU, 0.3f);
    // GL eq. 8.12: level 0 up to lambda = 0.5, then ceil(lambda + 0.5) - 1.
    EXPECT_NEAR(textureLod(sampler2D{&nearest}, uv, 0.4f).x, 1.0f, kExact);
    EXPECT_NEAR(textureLod(sampler2D{&nearest}, uv, 0.7f).x, 2.0f, kExact);
    EXPECT_NEAR(textureLod(sampler2D{&nearest}, uv, 1.4f).x, 2.0f, kExact);
    EXPECT_NEAR(textureLod(sampler2D{&nearest}, uv, 1.6f).x, 3.5f, kExact);
    EXPECT_NEAR(textureLod(sampler2D{&nearest}, uv, 50.0f).x, 17.5f, kExact);
    EXPECT_NEAR(textureLod(sampler2D{&none}, uv, 2.0f).x, 1.0f, kExact);
}

TEST(Sampler, TextureGradLambdaFromGradients) {
    const Texture2D t = squares8();
    const sampler2D s{&t};
    const vec2 uv(kU, 0.3f);
    const float texel = 1.0f / 8;
    // 2 texels per pixel along x -> rho = 2 -> lambda = 1 -> level 1.
    EXPECT_NEAR(textureGrad(s, uv, vec2(2 * texel, 0), vec2(0, 0)).x, 2.0f, kExact);
    // rho is the larger of the two gradient lengths: 4 texels along y -> level 2.
    EXPECT_NEAR(textureGrad(s, uv, vec2(texel, 0), vec2(0, 4 * texel)).x, 3.5f, kExact);
    // A diagonal gradient of length sqrt(2) texels -> lambda = 0.5 -> half level 0, half level 1.
    // log2 of the float sqrt(2) is 0.5 to ~1e-7, times the level difference of 1.
    EXPECT_NEAR(textureGrad(s, uv, vec2(texel, texel), vec2(0, 0)).x, 1.5f, 1e-5f);
    // Less than one texel per pixel magnifies: level 0.
    EXPECT_NEAR(textureGrad(s, uv, vec2(0.5f * texel, 0), vec2(0, 0.25f * texel)).x, 1.0f, kExact);
    // Zero and non-finite gradients fall back to level 0 rather than NaN.
    EXPECT_NEAR(textureGrad(s, uv, vec2(0), vec2(0)).x, 1.0f, kExact);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_NEAR(textureGrad(s, uv, vec2(nan, 0), vec2(0)).x, 1.0f, kExact);
}

TEST(Sampler, TexelFetchReadsExactTexelsAndZeroOutOfRange) {
    const Texture2D t = grid4(Wrap::repeat);
    const sampler2D s{&t};
    EXPECT_EQ(texelFetch(s, ivec2(2, 3), 0), vec4(32.0f));
    EXPECT_EQ(texelFetch(s, ivec2(0, 0), 0), vec4(0.0f));
    // Level 1 texel (1,0) = mean of (2,0), (3,0), (2,1), (3,1) = (2 + 3 + 12 + 13) / 4.
    EXPECT_NEAR(texelFetch(s, ivec2(1, 0), 1).x, 7.5f, kExact);
    // Out of range texels or levels read as 0 whatever the wrap mode (no wrapping in texelFetch).
    for (ivec2 texel : {ivec2(-1, 0), ivec2(4, 0), ivec2(0, -1), ivec2(0, 4), ivec2(100, -100)}) {
        EXPECT_EQ(texelFetch(s, texel, 0), vec4(0.0f)) << texel.x << "," << texel.y;
    }
    EXPECT_EQ(texelFetch(s, ivec2(1, 1), 1), vec4(0.25f * (22 + 23 + 32 + 33)));
    EXPECT_EQ(texelFetch(s, ivec2(2, 0), 1), vec4(0.0f));  // level 1 is 2x2
    EXPECT_EQ(texelFetch(s, ivec2(0, 0), -1), vec4(0.0f));
    EXPECT_EQ(texelFetch(s, ivec2(0, 0), 3), vec4(0.0f));  // levels 0..2 only
}

TEST(Sampler, NonFiniteUvIsFiniteAndInsideTheTexelRange) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    for (Wrap wrap : {Wrap::repeat, Wrap::clamp_to_edge}) {
        for (Filter filter : {Filter::linear, Filter::nearest}) {
            const Texture2D t = grid4(wrap, filter);
            for (vec2 uv : {vec2(nan, 0.3f), vec2(0.3f, nan), vec2(nan, nan), vec2(inf, 0.5f),
                            vec2(-inf, -inf)}) {
                for (float lod : {0.0f, 1.5f, nan}) {
                    const vec4 r = textureLod(sampler2D{&t}, uv, lod);
                    for (int c = 0; c < 4; ++c) {
                        // Any filter result is a convex combination of texels, in [0, 33].
                        ASSERT_TRUE(std::isfinite(r[c]));
                        EXPECT_GE(r[c], 0.0f);
                        EXPECT_LE(r[c], 33.0f);
                    }
                }
            }
        }
    }
}

TEST(Sampler, ImageRowZeroIsTheTopOfUvSpace) {
    // A 3x2 picture with distinct, per-channel values; pixel (0,0) is its top-left corner.
    ImageF image(3, 2, 4);
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 3; ++x) {
            for (int c = 0; c < 4; ++c) {
                image.at(x, y, c) = float(100 * c + 10 * y + x);
            }
        }
    }
    const Texture2D t = make_texture(image, Wrap::clamp_to_edge);
    const sampler2D s{&t};
    // The top-left pixel is the texel at the corner uv (0, 1), and texel row height - 1.
    const vec4 top_left = textureLod(s, vec2(0.0f, 1.0f), 0.0f);
    const vec4 bottom_right = textureLod(s, vec2(1.0f, 0.0f), 0.0f);
    for (int c = 0; c < 4; ++c) {
        EXPECT_NEAR(top_left[c], image.at(0, 0, c), kExact);
        EXPECT_NEAR(bottom_right[c], image.at(2, 1, c), kExact);
        EXPECT_EQ(texelFetch(s, ivec2(0, 1), 0)[c], image.at(0, 0, c));
        EXPECT_EQ(texelFetch(s, ivec2(0, 0), 0)[c], image.at(0, 1, c));
    }
}

TEST(Sampler, MissingChannelsReadAsGl) {
    // GL 4.5 table 15.1: a one-channel texture reads (R, 0, 0, 1); two channels (R, G, 0, 1).
    ImageF one(1, 1, 1, 0.25f);
    ImageF two(1, 1, 2, 0.75f);
    const Texture2D t1 = make_texture(one);
    const Texture2D t2 = make_texture(two);
    EXPECT_EQ(texelFetch(sampler2D{&t1}, ivec2(0), 0), vec4(0.25f, 0.0f, 0.0f, 1.0f));
    EXPECT_EQ(texelFetch(sampler2D{&t2}, ivec2(0), 0), vec4(0.75f, 0.75f, 0.0f, 1.0f));
}

}  // namespace
}  // namespace parallax::shader
