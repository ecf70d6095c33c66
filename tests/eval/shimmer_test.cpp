// mean_frame_change and shimmer on synthetic frame sequences whose answers are known in closed
// form (docs/metrics.md, "Shimmer").
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.hpp"
#include "eval/shimmer.hpp"

namespace parallax {
namespace {

// n frames of w x h; frame k is `odd` in its first `flicker_pixels` pixels' green channel when k
// is odd, `even` otherwise, and 0.3 everywhere else.
std::vector<ImageF> flicker(int n, int w, int h, int flicker_pixels, float even, float odd) {
    std::vector<ImageF> frames;
    for (int k = 0; k < n; ++k) {
        ImageF f(w, h, 3, 0.3f);
        for (int i = 0; i < flicker_pixels; ++i) {
            f.samples[std::size_t(i) * 3 + 1] = k % 2 ? odd : even;
        }
        frames.push_back(f);
    }
    return frames;
}

// Sums of a few hundred terms in double: 1e-12 covers their rounding with a wide margin.
constexpr double kTolerance = 1e-12;

TEST(Shimmer, StaticSequenceChangesNothing) {
    const std::vector<ImageF> still(10, ImageF(16, 9, 3, 0.42f));
    EXPECT_EQ(mean_frame_change(still), 0.0);
    EXPECT_EQ(shimmer(still, still), 0.0);
}

TEST(Shimmer, FlickerGivesItsAnalyticMean) {
    // 24 of 16 x 9 = 144 pixels flip between 0.2 and 0.7 in one of 3 channels every frame: each
    // pair changes 0.5 in 24 of 432 samples, so the mean is 0.5 * 24 / 432 = 1/36.
    const std::vector<ImageF> frames = flicker(9, 16, 9, 24, 0.2f, 0.7f);
    EXPECT_NEAR(mean_frame_change(frames), 0.5 * 24.0 / 432.0, 1e-8);  // 0.7f - 0.2f in float
    // Against a static truth of the same length the whole change is shimmer; the other way
    // round it is negative (the technique would change less than the truth).
    const std::vector<ImageF> still(9, ImageF(16, 9, 3, 0.3f));
    EXPECT_NEAR(shimmer(frames, still), mean_frame_change(frames), kTolerance);
    EXPECT_NEAR(shimmer(still, frames), -mean_frame_change(frames), kTolerance);
}

TEST(Shimmer, FullScaleFlickerIsOne) {
    // Every sample between 0 and 1 every frame: the largest possible value, 1.
    std::vector<ImageF> frames;
    for (int k = 0; k < 5; ++k) {
        frames.push_back(ImageF(4, 3, 3, k % 2 ? 1.0f : 0.0f));
    }
    EXPECT_EQ(mean_frame_change(frames), 1.0);
}

TEST(Shimmer, SamplesAreClampedAsThePngClampsThem) {
    // Encoded 1.5 and 1.0 look the same in the PNG (and the WebP): no change. -0.5 and 0 too.
    const std::vector<ImageF> bright = flicker(4, 8, 8, 64, 1.5f, 1.0f);
    EXPECT_EQ(mean_frame_change(bright), 0.0);
    const std::vector<ImageF> dark = flicker(4, 8, 8, 64, -0.5f, 0.0f);
    EXPECT_EQ(mean_frame_change(dark), 0.0);
}

TEST(Shimmer, OneChangeInALongSequenceIsAveragedOverThePairs) {
    // Frames 0-4 are 0.2, frames 5-9 are 0.6, in every sample: one pair of 9 changes by 0.4.
    std::vector<ImageF> frames;
    for (int k = 0; k < 10; ++k) {
        frames.push_back(ImageF(5, 5, 3, k < 5 ? 0.2f : 0.6f));
    }
    EXPECT_NEAR(mean_frame_change(frames), (0.6 - 0.2) / 9.0, 1e-8);  // 0.6f - 0.2f in float
}

TEST(Shimmer, FewerThanTwoFramesChangeNothing) {
    EXPECT_EQ(mean_frame_change({}), 0.0);
    EXPECT_EQ(mean_frame_change({ImageF(3, 3, 3, 0.5f)}), 0.0);
}

TEST(Shimmer, MismatchedFramesAreErrors) {
    const std::vector<ImageF> a(3, ImageF(8, 8, 3, 0.5f));
    std::vector<ImageF> mixed = a;
    mixed[2] = ImageF(8, 7, 3, 0.5f);
    EXPECT_THROW(mean_frame_change(mixed), Error);
    EXPECT_THROW(mean_frame_change(std::vector<ImageF>(2, ImageF(8, 8, 4, 0.5f))), Error);
    EXPECT_THROW(shimmer(a, std::vector<ImageF>(4, ImageF(8, 8, 3, 0.5f))), Error);
    try {
        shimmer(a, std::vector<ImageF>(3, ImageF(9, 8, 3, 0.5f)));
        ADD_FAILURE() << "expected an Error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("different sizes"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace parallax
