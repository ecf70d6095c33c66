// SSIM by separable Gaussian filtering of the five window moments (a, b, a², b², ab), fused per
// output row: the vertical pass forms the moments of the row's window columns from the rows of
// a and b (still in cache from the row before), the horizontal pass blurs those five lines, and
// the SSIM map is summed at once. O(window width) work per pixel, no full-size intermediates.
#include "eval/metrics_ssim.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace parallax {
namespace {

constexpr int kRadius = 5;  // 11 taps
constexpr int kTaps = 2 * kRadius + 1;
constexpr double kSigma = 1.5;
constexpr float kC1 = 0.01f * 0.01f;  // (K1 L)², L = 1
constexpr float kC2 = 0.03f * 0.03f;  // (K2 L)²
constexpr int kMoments = 5;           // a, b, a², b², ab

using Kernel = std::array<float, kTaps>;

Kernel gaussian() {
    Kernel g{};
    double sum = 0.0;
    for (int j = 0; j < kTaps; ++j) {
        sum += g[j] =
            float(std::exp(-double((j - kRadius) * (j - kRadius)) / (2.0 * kSigma * kSigma)));
    }
    for (float& w : g) {
        w = float(w / sum);
    }
    return g;
}

// Taps of `g` centred at `x` that fall inside [0, n): [first, last).
void taps_inside(int x, int n, int& first, int& last) {
    first = x - kRadius < 0 ? kRadius - x : 0;
    last = x + kRadius >= n ? kRadius + n - x : kTaps;
}

// One clipped window: the taps inside [0, n), divided by their weight.
float blur_clipped(const float* in, int x, int n, const Kernel& g) {
    int first = 0;
    int last = 0;
    taps_inside(x, n, first, last);
    float sum = 0.0f;
    float weight = 0.0f;
    for (int j = first; j < last; ++j) {
        sum += g[j] * in[x + j - kRadius];
        weight += g[j];
    }
    return sum / weight;
}

// out[x] = sum of g[j] in[x + j - R] over the taps inside the line, divided by their weight.
void blur_line(const float* in, float* out, int n, const Kernel& g) {
    for (int x = kRadius; x < n - kRadius; ++x) {
        out[x] = 0.0f;
    }
    // Taps outermost so that the inner loop runs along x and vectorises.
    for (int j = 0; j < kTaps; ++j) {
        for (int x = kRadius; x < n - kRadius; ++x) {
            out[x] += g[j] * in[x + j - kRadius];
        }
    }
    const int left_end = std::min(kRadius, n);
    for (int x = 0; x < left_end; ++x) {
        out[x] = blur_clipped(in, x, n, g);
    }
    for (int x = std::max(left_end, n - kRadius); x < n; ++x) {
        out[x] = blur_clipped(in, x, n, g);
    }
}

// Adds g times the five moments of one row of a and b to the five column lines. The pointers
// are restrict (the rows and lines never overlap), which lets the loop vectorise.
void add_moments(const float* __restrict a, const float* __restrict b, float g, std::size_t n,
                 float* __restrict sum_a, float* __restrict sum_b, float* __restrict sum_aa,
                 float* __restrict sum_bb, float* __restrict sum_ab) {
    for (std::size_t x = 0; x < n; ++x) {
        // Products in this order give aa == bb == ab bit for bit when a == b, so an image
        // compared with itself scores exactly 1.
        const float ga = g * a[x];
        const float gb = g * b[x];
        sum_a[x] += ga;
        sum_b[x] += gb;
        sum_aa[x] += ga * a[x];
        sum_bb[x] += gb * b[x];
        sum_ab[x] += ga * b[x];
    }
}

// The SSIM map along one line from its window moments (into a float line, so that the
// divisions vectorise; the caller sums it in double).
void ssim_line(const float* __restrict mu_a, const float* __restrict mu_b,
               const float* __restrict aa, const float* __restrict bb, const float* __restrict ab,
               std::size_t n, float* __restrict out) {
    for (std::size_t x = 0; x < n; ++x) {
        // Float moments: E[a²] - mu² loses ~1e-7 to cancellation, far below C2 = 9e-4, so the
        // denominators stay positive.
        const float var_a = aa[x] - mu_a[x] * mu_a[x];
        const float var_b = bb[x] - mu_b[x] * mu_b[x];
        const float cov = ab[x] - mu_a[x] * mu_b[x];
        out[x] = ((2.0f * mu_a[x] * mu_b[x] + kC1) * (2.0f * cov + kC2)) /
                 ((mu_a[x] * mu_a[x] + mu_b[x] * mu_b[x] + kC1) * (var_a + var_b + kC2));
    }
}

}  // namespace

double mean_ssim(std::span<const float> a, std::span<const float> b, int width, int height) {
    if (width <= 0 || height <= 0) {
        return 1.0;
    }
    const Kernel g = gaussian();
    const std::size_t w = std::size_t(width);

    // Row sums in a vector, added in order afterwards: the mean does not depend on TBB's split.
    std::vector<double> row_sums(std::size_t(height), 0.0);
    tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
        std::vector<float> column(w * kMoments);  // vertically blurred moments, line by line
        std::vector<float> window(w * kMoments);  // and then horizontally: the window moments
        std::vector<float> ssim(w);
        for (int y = rows.begin(); y < rows.end(); ++y) {
            int first = 0;
            int last = 0;
            taps_inside(y, height, first, last);
            float weight = 0.0f;
            for (int j = first; j < last; ++j) {
                weight += g[j];
            }
            std::fill(column.begin(), column.end(), 0.0f);
            for (int j = first; j < last; ++j) {
                const std::size_t row = std::size_t(y + j - kRadius) * w;
                add_moments(&a[row], &b[row], g[j] / weight, w, &column[0], &column[w],
                            &column[2 * w], &column[3 * w], &column[4 * w]);
            }
            for (int m = 0; m < kMoments; ++m) {
                blur_line(&column[m * w], &window[m * w], width, g);
            }
            ssim_line(&window[0], &window[w], &window[2 * w], &window[3 * w], &window[4 * w], w,
                      ssim.data());
            double sum = 0.0;
            for (float s : ssim) {
                sum += s;
            }
            row_sums[std::size_t(y)] = sum;
        }
    });
    double total = 0.0;
    for (double s : row_sums) {
        total += s;
    }
    return total / (double(w) * double(height));
}

}  // namespace parallax
