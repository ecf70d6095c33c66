// Per-pixel and per-frame error of a technique's frame against the truth frame of the same view
// (issue 3): wrap-aware uv error in texels, coverage mismatch, colour error (RMSE, PSNR, SSIM),
// shadow mismatch, part mismatch (which shape of a several-shape mesh is seen), and the
// technique's cost. docs/metrics.md defines each metric and says why.
#pragma once

#include <cstdint>
#include <vector>

#include "core/frame.hpp"
#include "core/glm_config.hpp"

namespace parallax {

// Per-pixel maps, row-major like the frames. uv error is -1 where the two frames do not both
// cover the pixel (so no map ever holds NaN). compare_frames resizes the planes; one object
// reused across calls keeps their memory warm.
struct PixelErrors {
    int width = 0;
    int height = 0;
    std::vector<float> uv_error_texels;
    std::vector<std::uint8_t> coverage_mismatch;  // 1: exactly one of the two covers it
    std::vector<float> color_error;               // |delta| of display-encoded RGB, max channel
    std::vector<std::uint8_t> shadow_mismatch;    // 1: both cover it, shadow AOVs differ by more
                                                  // than half the light
};

// A pixel is covered where mask > 0.5; its shadow is the fraction of the light hidden from it.
// Colour is compared as the PNG holds it: color_for_display's sRGB encoding, clamped to [0, 1]
// (not rounded to 8 bits).
struct FrameMetrics {
    std::int64_t compared_pixels = 0;  // covered by both
    double uv_mean = 0.0;              // texels, over compared pixels; 0 when none compared
    double uv_p95 = 0.0;               // nearest rank: the ceil(p N / 100)-th smallest
    double uv_p99 = 0.0;               // the same rule
    double uv_max = 0.0;               // texels, like the three above
    double uv_over_1_texel = 0.0;      // fraction of compared pixels with error > 1 texel
    double coverage_mismatch = 0.0;    // covered by exactly one / by either; 0 when by neither
    double color_rmse = 0.0;           // display-encoded RGB in [0, 1], all pixels and channels
    double color_psnr = 0.0;           // dB, 10 log10(1 / MSE), capped at 99 (identical: 99)
    double color_ssim = 0.0;           // mean SSIM of Rec. 709 luminance, 11x11 Gaussian window
    double shadow_mismatch = 0.0;      // mean over compared pixels of |shadow a - shadow b|:
                                       // the fraction whose shadow differs, for point lights
    double part_mismatch = 0.0;        // fraction of compared pixels that see another shape of
                                       // the mesh (Frame::part): where shapes meet or overlap
    double mean_fetches = 0.0;         // the technique's, per covered pixel
    int max_fetches = 0;               // the technique's, at any covered pixel
    double wall_seconds = 0.0;         // the technique's frame time
};

// `texture_size` is the material's level-0 size: uv errors are measured in its texels, and
// wrap-aware (uv differences are taken modulo whole texture periods). The frames must have the
// same size, planes of width * height samples and 3 colour channels; otherwise, or for a
// texture size below 1, throws Error. `per_pixel`, when given, is filled. Every number is the
// same whatever the thread count.
FrameMetrics compare_frames(const Frame& technique, const Frame& truth, glm::ivec2 texture_size,
                            PixelErrors* per_pixel = nullptr);

}  // namespace parallax
