// compare_frames (issue 3; docs/metrics.md). One parallel pass over rows forms every per-pixel
// quantity and per-row partial sums; the rows are then added in order, so the result does not
// depend on how TBB splits the work. SSIM and the uv percentiles follow on the pass's outputs.
#include "eval/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/color.hpp"
#include "core/error.hpp"
#include "eval/metrics_ssim.hpp"

namespace parallax {
namespace {

// 10 log10(1 / MSE) grows without bound as MSE -> 0; the cap gives identical frames a finite
// PSNR and keeps PSNR monotone in MSE (it is reached at MSE 1.26e-10, below any 8-bit step).
constexpr double kPsnrCap = 99.0;

constexpr float kRec709[3] = {0.2126f, 0.7152f, 0.0722f};

// Planes reused across calls on a thread: fresh multi-megabyte buffers cost more in page faults
// (about 40 ms of CPU per 1280x720 call on the project's VM) than all the arithmetic. Taken out
// while in use, so that a call nested on the same thread (a TBB worker may run another task
// while it waits) finds it empty and allocates its own.
struct Scratch {
    std::vector<float> uv_error;  // when the caller wants no maps
    std::vector<float> luma_a;
    std::vector<float> luma_b;
    std::vector<float> compared;  // the uv errors of compared pixels, for the percentiles
};
thread_local Scratch cached_scratch;

// The planes the pass writes; the last three are null where the caller asked for no maps.
struct Planes {
    float* uv_error = nullptr;  // -1 where not compared
    float* luma_a = nullptr;
    float* luma_b = nullptr;
    std::uint8_t* coverage = nullptr;
    float* color = nullptr;
    std::uint8_t* shadow = nullptr;
};

struct Sums {
    std::int64_t compared = 0;
    std::int64_t either = 0;
    std::int64_t exactly_one = 0;
    std::int64_t over_1_texel = 0;
    std::int64_t other_part = 0;
    double shadow_difference = 0.0;  // the sum of |shadow a - shadow b|
    double uv_sum = 0.0;
    double uv_max = 0.0;
    double color_squared = 0.0;

    void add(const Sums& s) {
        compared += s.compared;
        either += s.either;
        exactly_one += s.exactly_one;
        over_1_texel += s.over_1_texel;
        other_part += s.other_part;
        shadow_difference += s.shadow_difference;
        uv_sum += s.uv_sum;
        uv_max = std::max(uv_max, s.uv_max);
        color_squared += s.color_squared;
    }
};

// mask holds 0 or 1; 0.5 splits them whatever rounding a file round trip adds.
bool covers(float mask) {
    return mask > 0.5f;
}

// The texture repeats with period 1 in uv, so whole periods of difference are no error. floor
// (one SSE4.1 instruction, where std::round is a libm call) rounds ties up, not away from 0:
// at a tie the error is 0.5 periods either way.
double wrapped(double d) {
    return d - std::floor(d + 0.5);
}

// What the PNG holds before 8-bit rounding: color_for_display's encoding (linear_to_srgb of each
// sample; a test holds the two equal), clamped to [0, 1] as save_png clamps. Encoded here inside
// the parallel pass: color_for_display's two serial full-frame copies cost more than the rest
// of compare_frames. The clamp also bounds every colour term, whatever the linear values.
float display(float linear) {
    return std::clamp(linear_to_srgb(linear), 0.0f, 1.0f);
}

// Every per-pixel quantity of pixels [begin, end) into the planes, and their sums.
Sums compare_pixels(const Frame& a, const Frame& b, glm::dvec2 texels, std::size_t begin,
                    std::size_t end, const Planes& out) {
    Sums s;
    for (std::size_t i = begin; i < end; ++i) {
        const bool covered_a = covers(a.mask[i]);
        const bool covered_b = covers(b.mask[i]);
        s.either += covered_a || covered_b;
        s.exactly_one += covered_a != covered_b;
        bool shadow_differs = false;
        float error = -1.0f;
        if (covered_a && covered_b) {
            const double du = wrapped(double(a.u[i]) - b.u[i]) * texels.x;
            const double dv = wrapped(double(a.v[i]) - b.v[i]) * texels.y;
            // Sums from the stored float, so that p99 <= max holds exactly.
            error = float(std::sqrt(du * du + dv * dv));
            ++s.compared;
            s.uv_sum += error;
            s.uv_max = std::max(s.uv_max, double(error));
            s.over_1_texel += error > 1.0f;
            // Part indices are small whole numbers; rounding absorbs a file round trip.
            s.other_part += std::lround(a.part[i]) != std::lround(b.part[i]);
            // Fractions of the light hidden: 0 or 1 for a point light, where the difference is
            // whether they differ; a penumbra's partial values count by how much.
            const float shadow_difference =
                std::abs(std::clamp(a.shadow[i], 0.0f, 1.0f) - std::clamp(b.shadow[i], 0.0f, 1.0f));
            s.shadow_difference += shadow_difference;
            shadow_differs = shadow_difference > 0.5f;
        }
        out.uv_error[i] = error;

        float largest = 0.0f;
        float luma_a = 0.0f;
        float luma_b = 0.0f;
        for (int c = 0; c < 3; ++c) {
            const float ea = display(a.color.samples[i * 3 + c]);
            const float eb = display(b.color.samples[i * 3 + c]);
            const float d = ea - eb;
            s.color_squared += double(d) * d;
            largest = std::max(largest, std::abs(d));
            luma_a += kRec709[c] * ea;
            luma_b += kRec709[c] * eb;
        }
        out.luma_a[i] = luma_a;
        out.luma_b[i] = luma_b;
        if (out.coverage) {
            out.coverage[i] = covered_a != covered_b;
            out.color[i] = largest;
            out.shadow[i] = shadow_differs;
        }
    }
    return s;
}

void check_frame(const Frame& frame, const char* role) {
    const std::size_t pixels = std::size_t(std::max(frame.width, 0)) * std::max(frame.height, 0);
    const bool planes_ok = frame.u.size() == pixels && frame.v.size() == pixels &&
                           frame.mask.size() == pixels && frame.shadow.size() == pixels &&
                           frame.part.size() == pixels;
    const bool color_ok = frame.color.width == frame.width && frame.color.height == frame.height &&
                          frame.color.channels == 3 && frame.color.samples.size() == pixels * 3;
    if (frame.width < 0 || frame.height < 0 || !planes_ok || !color_ok) {
        throw Error(std::string("compare_frames: the ") + role + " frame's colour or AOV planes " +
                    "do not match its size " + std::to_string(frame.width) + "x" +
                    std::to_string(frame.height));
    }
}

// Nearest rank: the ceil(p N / 100)-th smallest value (integer arithmetic, so 95 % of 100
// values is exactly the 95th). Always one of the values, with no interpolation rule to choose.
double nearest_rank(std::vector<float>& values, int percent) {
    const std::size_t rank = (std::size_t(percent) * values.size() + 99) / 100;
    const auto nth = values.begin() + std::ptrdiff_t(rank - 1);
    std::nth_element(values.begin(), nth, values.end());
    return *nth;
}

}  // namespace

FrameMetrics compare_frames(const Frame& technique, const Frame& truth, glm::ivec2 texture_size,
                            PixelErrors* per_pixel) {
    check_frame(technique, "technique");
    check_frame(truth, "truth");
    if (technique.width != truth.width || technique.height != truth.height) {
        throw Error("compare_frames: the technique frame is " + std::to_string(technique.width) +
                    "x" + std::to_string(technique.height) + " but the truth frame is " +
                    std::to_string(truth.width) + "x" + std::to_string(truth.height));
    }
    if (texture_size.x < 1 || texture_size.y < 1) {
        throw Error("compare_frames: the texture size " + std::to_string(texture_size.x) + "x" +
                    std::to_string(texture_size.y) + " has no texels");
    }
    const int width = truth.width;
    const int height = truth.height;
    const std::size_t pixels = std::size_t(width) * height;

    Scratch scratch = std::move(cached_scratch);
    std::vector<float>& uv_error = per_pixel ? per_pixel->uv_error_texels : scratch.uv_error;
    // Resized only: the pass writes every sample before anything reads it.
    for (std::vector<float>* plane : {&uv_error, &scratch.luma_a, &scratch.luma_b}) {
        plane->resize(pixels);
    }
    Planes planes{uv_error.data(), scratch.luma_a.data(), scratch.luma_b.data()};
    if (per_pixel) {
        per_pixel->width = width;
        per_pixel->height = height;
        per_pixel->coverage_mismatch.resize(pixels);
        per_pixel->color_error.resize(pixels);
        per_pixel->shadow_mismatch.resize(pixels);
        planes.coverage = per_pixel->coverage_mismatch.data();
        planes.color = per_pixel->color_error.data();
        planes.shadow = per_pixel->shadow_mismatch.data();
    }

    std::vector<Sums> rows(static_cast<std::size_t>(height));
    tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& r) {
        for (int y = r.begin(); y < r.end(); ++y) {
            const std::size_t begin = std::size_t(y) * width;
            rows[std::size_t(y)] = compare_pixels(technique, truth, glm::dvec2(texture_size), begin,
                                                  begin + width, planes);
        }
    });
    Sums total;
    for (const Sums& s : rows) {
        total.add(s);
    }

    FrameMetrics m;
    m.compared_pixels = total.compared;
    if (total.compared > 0) {
        const double n = double(total.compared);
        m.uv_mean = total.uv_sum / n;
        m.uv_max = total.uv_max;
        m.uv_over_1_texel = double(total.over_1_texel) / n;
        m.shadow_mismatch = total.shadow_difference / n;
        m.part_mismatch = double(total.other_part) / n;
        scratch.compared.clear();
        for (float e : uv_error) {
            if (e >= 0.0f) {
                scratch.compared.push_back(e);
            }
        }
        m.uv_p99 = nearest_rank(scratch.compared, 99);
        m.uv_p95 = nearest_rank(scratch.compared, 95);
    }
    if (total.either > 0) {
        m.coverage_mismatch = double(total.exactly_one) / double(total.either);
    }
    const double mse = pixels > 0 ? total.color_squared / (3.0 * double(pixels)) : 0.0;
    m.color_rmse = std::sqrt(mse);
    m.color_psnr = mse > 0.0 ? std::min(kPsnrCap, 10.0 * std::log10(1.0 / mse)) : kPsnrCap;
    m.color_ssim = mean_ssim(scratch.luma_a, scratch.luma_b, width, height);
    m.mean_fetches = technique.stats.mean_fetches;
    m.max_fetches = technique.stats.max_fetches;
    m.wall_seconds = technique.stats.wall_seconds;

    cached_scratch = std::move(scratch);
    return m;
}

}  // namespace parallax
