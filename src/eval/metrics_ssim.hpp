// Mean SSIM (Wang et al. 2004) of two single-channel images, for compare_frames.
#pragma once

#include <span>

namespace parallax {

// Both images `width` x `height` (spans of width * height samples), row-major, values in [0, 1]
// (dynamic range L = 1). Windows are 11x11 Gaussian (sigma 1.5), clipped at the image border with
// their weights renormalised, so every pixel has a window and images smaller than the window still
// work. 1 for an empty image (nothing differs).
double mean_ssim(std::span<const float> a, std::span<const float> b, int width, int height);

}  // namespace parallax
