// Per-pixel and per-frame error of a technique's frame against the truth frame of the same view
// (issue 3): wrap-aware uv error in texels, coverage mismatch, colour error (RMSE, PSNR, SSIM),
// shadow mismatch, and the technique's cost.
#pragma once

#include <cstdint>
#include <vector>

#include "core/glm_config.hpp"
#include "cpu/frame.hpp"

namespace parallax {

// Per-pixel maps, row-major like the frames. uv error is -1 where the two frames do not both
// cover the pixel (so no map ever holds NaN).
struct PixelErrors {
    int width = 0;
    int height = 0;
    std::vector<float> uv_error_texels;
    std::vector<std::uint8_t> coverage_mismatch;  // 1: exactly one of the two covers it
    std::vector<float> color_error;               // |delta| of display-encoded RGB, max channel
    std::vector<std::uint8_t> shadow_mismatch;    // 1: both cover it, shadow AOVs differ
};

struct FrameMetrics {
    std::int64_t compared_pixels = 0;  // covered by both
    double uv_mean = 0.0;              // texels, over compared pixels
    double uv_p95 = 0.0;
    double uv_p99 = 0.0;
    double uv_max = 0.0;
    double uv_over_1_texel = 0.0;      // fraction of compared pixels
    double coverage_mismatch = 0.0;    // fraction of pixels covered by either
    double color_rmse = 0.0;           // display-encoded RGB in [0, 1], whole frame
    double color_psnr = 0.0;           // dB, whole frame; 99 when identical
    double color_ssim = 0.0;           // mean SSIM of luminance, whole frame
    double shadow_mismatch = 0.0;      // fraction of compared pixels
    double mean_fetches = 0.0;         // the technique's, per covered pixel
    int max_fetches = 0;
    double wall_seconds = 0.0;         // the technique's frame time
};

// `texture_size` is the material's level-0 size: uv errors are measured in its texels, and
// wrap-aware (uv differences are taken modulo whole texture periods).
FrameMetrics compare_frames(const Frame& technique, const Frame& truth, glm::ivec2 texture_size,
                            PixelErrors* per_pixel = nullptr);

}  // namespace parallax
