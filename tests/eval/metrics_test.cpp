// compare_frames on hand-built frame pairs whose answers are known in closed form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include <tbb/task_arena.h>

#include "core/color.hpp"
#include "core/error.hpp"
#include "core/frame_io.hpp"
#include "eval/metrics.hpp"
#include "eval/metrics_ssim.hpp"

namespace parallax {
namespace {

// A w x h frame, every pixel uncovered and black.
Frame blank(int w, int h) {
    Frame f;
    f.width = w;
    f.height = h;
    f.color = ImageF(w, h, 3, 0.0f);
    const std::size_t n = std::size_t(w) * h;
    for (std::vector<float>* plane :
         {&f.u, &f.v, &f.depth, &f.mask, &f.fetches, &f.shadow, &f.part}) {
        plane->assign(n, 0.0f);
    }
    return f;
}

// Every pixel covered, uv a tiled ramp beyond [0, 1] (as unwrapped uv are).
Frame covered(int w, int h) {
    Frame f = blank(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const std::size_t i = std::size_t(y) * w + x;
            f.mask[i] = 1.0f;
            f.u[i] = 7.3f + 0.01f * float(x);
            f.v[i] = -2.2f + 0.01f * float(y);
        }
    }
    return f;
}

// Linear colour whose display encoding is `encoded` in every channel (grey).
void set_display_grey(Frame& f, std::size_t i, float encoded) {
    const float linear = srgb_to_linear(encoded);
    for (int c = 0; c < 3; ++c) {
        f.color.samples[i * 3 + c] = linear;
    }
}

// Uniform in [0, 1) from the raw 32-bit output: the same sequence on every platform, which
// std::uniform_real_distribution does not promise.
float unit(std::mt19937& rng) {
    return float(rng()) / 4294967296.0f;
}

// Smooth grey texture in [0.3, 0.7]: SSIM windows see structure, and noise of up to 0.2 added
// to it stays inside [0, 1], so no clamping bends the comparison.
float smooth_grey(int x, int y) {
    return 0.5f + 0.2f * std::sin(float(x) / 3.0f) * std::cos(float(y) / 4.0f);
}

// A covered frame with random grey display colour in [0.2, 0.8] and random shadows.
Frame textured(int w, int h, std::uint32_t seed) {
    Frame f = covered(w, h);
    std::mt19937 rng(seed);
    for (std::size_t i = 0; i < f.mask.size(); ++i) {
        set_display_grey(f, i, 0.2f + 0.6f * unit(rng));
        f.shadow[i] = unit(rng) < 0.3f ? 1.0f : 0.0f;
    }
    return f;
}

TEST(CompareFrames, IdenticalFramesHaveNoError) {
    // 7x5 is smaller than the 11x11 SSIM window: every window is clipped at the border.
    for (const glm::ivec2& size : {glm::ivec2(24, 16), glm::ivec2(7, 5)}) {
        const Frame f = textured(size.x, size.y, 1);
        PixelErrors maps;
        const FrameMetrics m = compare_frames(f, f, {256, 256}, &maps);
        EXPECT_EQ(m.compared_pixels, std::int64_t(size.x) * size.y);
        EXPECT_EQ(m.uv_mean, 0.0);  // exact: du = 0 - floor(0 + 0.5)
        EXPECT_EQ(m.uv_max, 0.0);
        EXPECT_EQ(m.coverage_mismatch, 0.0);
        EXPECT_EQ(m.color_rmse, 0.0);          // exact: every delta is a - a
        EXPECT_EQ(m.color_psnr, 99.0);         // the stated value for identical frames
        EXPECT_NEAR(m.color_ssim, 1.0, 1e-6);  // numerator and denominator are the same floats
        EXPECT_EQ(m.shadow_mismatch, 0.0);
        for (float e : maps.color_error) {
            EXPECT_EQ(e, 0.0f);
        }
    }
}

TEST(CompareFrames, ConstantUvShiftIsThatManyTexels) {
    // Float uv near |u| = 8 resolve 4.8e-7 uv: 3e-5 of a 64-texel texture.
    constexpr double kTol = 1e-4;
    const glm::ivec2 texels(64, 32);
    const Frame truth = covered(20, 10);
    struct Case {
        float du, dv, texels;  // shift in texels along u, v; expected error
    };
    for (const Case c : {Case{2.5f, 0.0f, 2.5f}, Case{0.0f, -7.0f, 7.0f}, Case{3.0f, 4.0f, 5.0f}}) {
        Frame technique = truth;
        for (std::size_t i = 0; i < truth.u.size(); ++i) {
            technique.u[i] += c.du / float(texels.x);
            technique.v[i] += c.dv / float(texels.y);
        }
        const FrameMetrics m = compare_frames(technique, truth, texels);
        EXPECT_NEAR(m.uv_mean, c.texels, kTol);
        EXPECT_NEAR(m.uv_p95, c.texels, kTol);
        EXPECT_NEAR(m.uv_p99, c.texels, kTol);
        EXPECT_NEAR(m.uv_max, c.texels, kTol);
        EXPECT_EQ(m.uv_over_1_texel, 1.0);  // every shift above is > 1 texel
    }
}

TEST(CompareFrames, ShiftAcrossTheWrapIsTheShortWay) {
    // 0.999 and 0.001 in float are off by < 6e-8 uv, 1.5e-5 of a 256-texel texture.
    constexpr double kTol = 1e-4;
    Frame technique = covered(1, 1);
    Frame truth = covered(1, 1);
    // 0.998 apart in uv is 0.002 the other way round: 0.512 texels, not 255.488. Whole periods
    // more (unwrapped uv of another tile) change nothing.
    for (const glm::vec2& pair : {glm::vec2(0.999f, 0.001f), glm::vec2(0.001f, 0.999f),
                                  glm::vec2(3.001f, 0.999f), glm::vec2(-1.999f, 0.999f)}) {
        technique.u[0] = pair.x;
        truth.u[0] = pair.y;
        technique.v[0] = truth.v[0] = 0.5f;
        const FrameMetrics m = compare_frames(technique, truth, {256, 256});
        EXPECT_NEAR(m.uv_max, 0.512, kTol) << pair.x << " vs " << pair.y;
    }
}

TEST(CompareFrames, CoverageMismatchCountsPixelsCoveredByExactlyOne) {
    // 8x8: the technique covers rows 0-5, truth rows 2-7; rows 2-5 (32 px) are covered by
    // both, rows 0-1 and 6-7 (32 px) by exactly one, all 64 by either.
    Frame technique = covered(8, 8);
    Frame truth = covered(8, 8);
    for (int x = 0; x < 8; ++x) {
        for (int y : {6, 7}) {
            technique.mask[std::size_t(y) * 8 + x] = 0.0f;
        }
        for (int y : {0, 1}) {
            truth.mask[std::size_t(y) * 8 + x] = 0.0f;
        }
    }
    PixelErrors maps;
    const FrameMetrics m = compare_frames(technique, truth, {64, 64}, &maps);
    EXPECT_EQ(m.compared_pixels, 32);
    EXPECT_DOUBLE_EQ(m.coverage_mismatch, 32.0 / 64.0);  // a ratio of small integers
    int flagged = 0;
    for (std::uint8_t c : maps.coverage_mismatch) {
        flagged += c;
    }
    EXPECT_EQ(flagged, 32);
}

TEST(CompareFrames, ColourOffsetGivesClosedFormRmseAndPsnr) {
    // The sRGB round trip through linear colour in float is good to ~1e-6; PSNR then moves by
    // 8.7 dB per unit of relative RMSE error, so 1e-3 dB covers it.
    constexpr double kRmseTol = 1e-5;
    constexpr double kPsnrTol = 1e-3;
    Frame technique = blank(10, 6);
    Frame truth = blank(10, 6);
    for (std::size_t i = 0; i < truth.mask.size(); ++i) {
        set_display_grey(technique, i, 0.5f);
        set_display_grey(truth, i, 0.4f);
    }
    PixelErrors maps;
    FrameMetrics m = compare_frames(technique, truth, {64, 64}, &maps);
    EXPECT_NEAR(m.color_rmse, 0.1, kRmseTol);   // every channel of every pixel off by 0.1
    EXPECT_NEAR(m.color_psnr, 20.0, kPsnrTol);  // 10 log10(1 / 0.01)
    for (float e : maps.color_error) {
        EXPECT_NEAR(e, 0.1f, kRmseTol);
    }
    // Flat images: no variance, so SSIM is its luminance term (2 a b + C1) / (a² + b² + C1).
    const double c1 = 1e-4;
    EXPECT_NEAR(m.color_ssim, (2 * 0.5 * 0.4 + c1) / (0.5 * 0.5 + 0.4 * 0.4 + c1), kRmseTol);

    // 0.3 in one channel of half the pixels: MSE = 0.09 / 6, RMSE 0.12247, PSNR 18.239 dB.
    technique = truth;
    for (std::size_t i = 0; i < truth.mask.size(); i += 2) {
        technique.color.samples[i * 3 + 1] = srgb_to_linear(0.7f);
    }
    m = compare_frames(technique, truth, {64, 64});
    EXPECT_NEAR(m.color_rmse, std::sqrt(0.09 / 6.0), kRmseTol);
    EXPECT_NEAR(m.color_psnr, 10.0 * std::log10(6.0 / 0.09), kPsnrTol);
}

TEST(CompareFrames, PsnrIsCappedAt99) {
    Frame technique = blank(10, 10);
    Frame truth = blank(10, 10);
    for (std::size_t i = 0; i < truth.color.samples.size(); ++i) {
        technique.color.samples[i] = truth.color.samples[i] = 0.5f;
    }
    technique.color.samples[0] = 0.5001f;  // ~8e-5 in display: MSE 2e-11, uncapped 107 dB
    const FrameMetrics m = compare_frames(technique, truth, {64, 64});
    EXPECT_GT(m.color_rmse, 0.0);   // the frames do differ
    EXPECT_EQ(m.color_psnr, 99.0);  // the cap, exactly
}

// compare_frames encodes inside its parallel pass; this holds it to color_for_display.
TEST(CompareFrames, ColourIsComparedAsColorForDisplayEncodesIt) {
    Frame technique = blank(9, 7);
    Frame truth = blank(9, 7);
    std::mt19937 rng(7);
    for (std::size_t i = 0; i < truth.color.samples.size(); ++i) {
        technique.color.samples[i] = 1.2f * unit(rng);  // some over 1, clamped like the PNG
        truth.color.samples[i] = unit(rng);
    }
    const ImageF a = color_for_display(technique);
    const ImageF b = color_for_display(truth);
    double squared = 0.0;
    for (std::size_t i = 0; i < a.samples.size(); ++i) {
        const double d =
            std::clamp(a.samples[i], 0.0f, 1.0f) - std::clamp(b.samples[i], 0.0f, 1.0f);
        squared += d * d;
    }
    // The same float deltas summed in another order: equal to ~1e-15 relative.
    EXPECT_NEAR(compare_frames(technique, truth, {64, 64}).color_rmse,
                std::sqrt(squared / double(a.samples.size())), 1e-12);
}

TEST(CompareFrames, ColourIsClampedAsThePngStoresIt) {
    Frame technique = blank(4, 4);
    Frame truth = blank(4, 4);
    for (std::size_t i = 0; i < truth.color.samples.size(); ++i) {
        technique.color.samples[i] = 4.0f;  // over-exposed: the PNG holds 255 either way
        truth.color.samples[i] = 1.0f;
    }
    const FrameMetrics m = compare_frames(technique, truth, {64, 64});
    EXPECT_NEAR(m.color_rmse, 0.0, 1e-6);  // both encode to 1 (1.0 itself to 1 within 1e-7)
}

// SSIM straight from its definition, in double: every pixel's 11x11 Gaussian window (sigma 1.5)
// clipped to the image and renormalised.
double direct_ssim(const std::vector<float>& a, const std::vector<float>& b, int w, int h) {
    double total = 0.0;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            double weight = 0, ma = 0, mb = 0, aa = 0, bb = 0, ab = 0;
            for (int j = std::max(0, y - 5); j <= std::min(h - 1, y + 5); ++j) {
                for (int i = std::max(0, x - 5); i <= std::min(w - 1, x + 5); ++i) {
                    const double g = std::exp(-((i - x) * (i - x) + (j - y) * (j - y)) / 4.5);
                    const double va = a[std::size_t(j) * w + i];
                    const double vb = b[std::size_t(j) * w + i];
                    weight += g;
                    ma += g * va;
                    mb += g * vb;
                    aa += g * va * va;
                    bb += g * vb * vb;
                    ab += g * va * vb;
                }
            }
            ma /= weight;
            mb /= weight;
            const double var_a = aa / weight - ma * ma;
            const double var_b = bb / weight - mb * mb;
            const double cov = ab / weight - ma * mb;
            const double c1 = 1e-4;
            const double c2 = 9e-4;
            total += (2 * ma * mb + c1) * (2 * cov + c2) /
                     ((ma * ma + mb * mb + c1) * (var_a + var_b + c2));
        }
    }
    return total / double(w * h);
}

TEST(MeanSsim, SeparableFilteringMatchesTheDirectWindows) {
    // Float moments against double ones: ~1e-6 apart on values in [0, 1].
    constexpr double kTol = 1e-5;
    std::mt19937 rng(6);
    // 30x17 has interior and clipped windows; 6x4 only clipped ones.
    for (const glm::ivec2& size : {glm::ivec2(30, 17), glm::ivec2(6, 4)}) {
        std::vector<float> a(std::size_t(size.x) * size.y);
        std::vector<float> b(a.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            a[i] = unit(rng);
            b[i] = std::clamp(a[i] + 0.3f * (unit(rng) - 0.5f), 0.0f, 1.0f);
        }
        EXPECT_NEAR(mean_ssim(a, b, size.x, size.y), direct_ssim(a, b, size.x, size.y), kTol);
    }
}

TEST(CompareFrames, SsimOfAContrastInvertedCopyIsNegative) {
    const Frame truth = textured(32, 32, 2);
    Frame technique = truth;
    for (std::size_t i = 0; i < truth.mask.size(); ++i) {
        set_display_grey(technique, i, 1.0f - linear_to_srgb(truth.color.samples[i * 3]));
    }
    const FrameMetrics m = compare_frames(technique, truth, {64, 64});
    // Inversion makes every window's covariance -variance: the structure term is about -1
    // (measured: -0.957).
    EXPECT_LT(m.color_ssim, 0.0);
    EXPECT_GT(m.color_ssim, -1.0);  // SSIM's range
}

TEST(CompareFrames, SsimFallsAsNoiseGrows) {
    Frame truth = covered(48, 40);
    for (int y = 0; y < 40; ++y) {
        for (int x = 0; x < 48; ++x) {
            set_display_grey(truth, std::size_t(y) * 48 + x, smooth_grey(x, y));
        }
    }
    std::mt19937 rng(3);
    std::vector<float> noise(truth.mask.size());
    for (float& n : noise) {
        n = 2.0f * unit(rng) - 1.0f;
    }
    double previous = 1.0;
    for (const float amplitude : {0.01f, 0.03f, 0.1f, 0.2f}) {
        Frame technique = truth;
        for (std::size_t i = 0; i < noise.size(); ++i) {
            set_display_grey(technique, i,
                             linear_to_srgb(truth.color.samples[i * 3]) + amplitude * noise[i]);
        }
        const double ssim = compare_frames(technique, truth, {64, 64}).color_ssim;
        // The steps measure 1 -> 0.995 -> 0.957 -> 0.678 -> 0.353; a drop of at least 2e-3 per
        // step is far above SSIM's float error (~1e-6).
        EXPECT_LT(ssim, previous - 2e-3) << "amplitude " << amplitude;
        previous = ssim;
    }
}

TEST(CompareFrames, ShadowMismatchIsAFractionOfComparedPixels) {
    Frame technique = covered(4, 4);
    Frame truth = covered(4, 4);
    for (std::size_t i : {1, 6, 11}) {
        technique.shadow[i] = 1.0f;
    }
    technique.shadow[0] = truth.shadow[0] = 1.0f;  // both in shadow: agrees
    truth.shadow[15] = 1.0f;
    technique.mask[15] = 0.0f;  // differs, but not compared
    PixelErrors maps;
    const FrameMetrics m = compare_frames(technique, truth, {64, 64}, &maps);
    EXPECT_DOUBLE_EQ(m.shadow_mismatch, 3.0 / 15.0);  // a ratio of small integers
    EXPECT_EQ(maps.shadow_mismatch[6], 1);
    EXPECT_EQ(maps.shadow_mismatch[15], 0);
}

// Under a disk light the shadow AOV is a share of the light (truth's penumbrae): the mismatch is
// the mean |difference| over compared pixels, so a hard 1 against a penumbra's 0.25 costs 0.75
// of a pixel, and the per-pixel map marks differences of more than half the light.
TEST(CompareFrames, ShadowMismatchCountsAPenumbraByTheShareOfLight) {
    Frame technique = covered(2, 2);
    Frame truth = covered(2, 2);
    truth.shadow = {0.25f, 0.5f, 1.0f, 0.0f};
    technique.shadow = {1.0f, 0.5f, 0.75f, 0.0f};
    PixelErrors maps;
    const FrameMetrics m = compare_frames(technique, truth, {64, 64}, &maps);
    EXPECT_DOUBLE_EQ(m.shadow_mismatch, (0.75 + 0.0 + 0.25 + 0.0) / 4.0);  // exact binary fractions
    EXPECT_EQ(maps.shadow_mismatch[0], 1);
    EXPECT_EQ(maps.shadow_mismatch[2], 0);
}

// Errors k = 1..n texels in a scrambled pixel order (u shifts of k / 256 are exact in float).
FrameMetrics errors_one_to(int n) {
    Frame truth = covered(n, 1);
    Frame technique = truth;
    for (int i = 0; i < n; ++i) {
        const int k = (i * 37) % n + 1;  // 37 is coprime to 20 and 100: a permutation
        truth.u[std::size_t(i)] = 0.25f;
        technique.u[std::size_t(i)] = 0.25f + float(k) / 256.0f;
    }
    return compare_frames(technique, truth, {256, 256});
}

TEST(CompareFrames, PercentilesUseNearestRank) {
    // Every error is a whole number of texels, exact in float: the results are exact.
    FrameMetrics m = errors_one_to(100);
    EXPECT_EQ(m.uv_p95, 95.0);  // ceil(0.95 * 100) = 95th smallest
    EXPECT_EQ(m.uv_p99, 99.0);
    EXPECT_EQ(m.uv_max, 100.0);
    EXPECT_EQ(m.uv_mean, 50.5);
    EXPECT_EQ(m.uv_over_1_texel, 0.99);  // 1 texel itself is not over 1
    m = errors_one_to(20);
    EXPECT_EQ(m.uv_p95, 19.0);  // ceil(19.0) = 19th
    EXPECT_EQ(m.uv_p99, 20.0);  // ceil(19.8) = 20th: nearest rank rounds the rank up
}

TEST(CompareFrames, MapHoldsMinusOneWhereNotCompared) {
    Frame technique = covered(5, 3);
    Frame truth = covered(5, 3);
    technique.mask[2] = 0.0f;
    truth.mask[7] = 0.0f;
    technique.mask[9] = truth.mask[9] = 0.0f;
    PixelErrors maps;
    compare_frames(technique, truth, {64, 64}, &maps);
    ASSERT_EQ(maps.width, 5);
    ASSERT_EQ(maps.height, 3);
    ASSERT_EQ(maps.uv_error_texels.size(), 15u);
    for (std::size_t i = 0; i < 15; ++i) {
        const bool compared = i != 2 && i != 7 && i != 9;
        // Identical uv where compared: exactly 0; the marker is exactly -1.
        EXPECT_EQ(maps.uv_error_texels[i], compared ? 0.0f : -1.0f) << "pixel " << i;
    }
}

void expect_finite(const FrameMetrics& m) {
    for (double x :
         {m.uv_mean, m.uv_p95, m.uv_p99, m.uv_max, m.uv_over_1_texel, m.coverage_mismatch,
          m.color_rmse, m.color_psnr, m.color_ssim, m.shadow_mismatch}) {
        EXPECT_TRUE(std::isfinite(x));
    }
}

TEST(CompareFrames, EmptyOverlapGivesZerosNotNaN) {
    Frame technique = covered(6, 4);
    Frame truth = covered(6, 4);
    for (std::size_t i = 0; i < truth.mask.size(); ++i) {
        (i % 6 < 3 ? technique : truth).mask[i] = 0.0f;  // technique right half, truth left
    }
    FrameMetrics m = compare_frames(technique, truth, {64, 64});
    expect_finite(m);
    EXPECT_EQ(m.compared_pixels, 0);
    EXPECT_EQ(m.uv_mean, 0.0);  // the stated value when none is compared
    EXPECT_EQ(m.uv_p99, 0.0);
    EXPECT_EQ(m.shadow_mismatch, 0.0);
    EXPECT_EQ(m.coverage_mismatch, 1.0);  // every covered pixel is covered by one only

    const Frame nothing = blank(6, 4);
    m = compare_frames(nothing, nothing, {64, 64});
    expect_finite(m);
    EXPECT_EQ(m.coverage_mismatch, 0.0);  // the stated value when neither covers anything
    EXPECT_EQ(m.color_psnr, 99.0);

    m = compare_frames(blank(0, 0), blank(0, 0), {64, 64});
    expect_finite(m);
    EXPECT_EQ(m.color_ssim, 1.0);  // no pixels: nothing differs
}

TEST(CompareFrames, ExtremeFiniteInputsStayFinite) {
    Frame technique = covered(13, 9);
    Frame truth = covered(13, 9);
    for (std::size_t i = 0; i < truth.mask.size(); ++i) {
        technique.u[i] = i % 2 ? 3.0e38f : -3.0e38f;
        technique.v[i] = 1.0e-38f;
        truth.u[i] = 1.5f;
        for (int c = 0; c < 3; ++c) {
            technique.color.samples[i * 3 + c] = i % 3 ? 3.0e38f : -3.0e38f;
        }
        technique.shadow[i] = 1.0e30f;
    }
    const FrameMetrics m = compare_frames(technique, truth, {1 << 20, 1 << 20});
    expect_finite(m);
    EXPECT_LE(m.uv_max, std::sqrt(2.0) * 0.5 * double(1 << 20));  // |wrapped d| <= 0.5
}

TEST(CompareFrames, CostComesFromTheTechniqueFrame) {
    Frame technique = covered(2, 2);
    Frame truth = covered(2, 2);
    technique.stats = {4, 3.25, 9, 5.0, 0.125};
    truth.stats = {4, 100.0, 200, 5.0, 10.0};
    const FrameMetrics m = compare_frames(technique, truth, {64, 64});
    EXPECT_EQ(m.mean_fetches, 3.25);  // copied, so exact
    EXPECT_EQ(m.max_fetches, 9);
    EXPECT_EQ(m.wall_seconds, 0.125);
}

TEST(CompareFrames, MismatchedSizesThrow) {
    EXPECT_THROW(compare_frames(covered(4, 4), covered(4, 5), {64, 64}), Error);
    Frame short_plane = covered(4, 4);
    short_plane.shadow.pop_back();
    EXPECT_THROW(compare_frames(short_plane, covered(4, 4), {64, 64}), Error);
    EXPECT_THROW(compare_frames(covered(4, 4), covered(4, 4), {0, 64}), Error);
}

TEST(CompareFrames, ResultDoesNotDependOnThreadCount) {
    const Frame truth = textured(160, 90, 4);
    Frame technique = textured(160, 90, 5);
    for (std::size_t i = 0; i < truth.u.size(); i += 3) {
        technique.u[i] += 0.01f * float(i % 7);
        technique.mask[i / 2] = 0.0f;
    }
    FrameMetrics one;
    tbb::task_arena(1).execute([&] { one = compare_frames(technique, truth, {512, 512}); });
    const FrameMetrics all = compare_frames(technique, truth, {512, 512});
    // Row sums are added in row order whatever the split: bit-for-bit equal.
    EXPECT_EQ(one.uv_mean, all.uv_mean);
    EXPECT_EQ(one.uv_p95, all.uv_p95);
    EXPECT_EQ(one.color_rmse, all.color_rmse);
    EXPECT_EQ(one.color_ssim, all.color_ssim);
}

}  // namespace
}  // namespace parallax
