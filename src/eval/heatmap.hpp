// The uv-error heat map of the compare report: per pixel, how many texels the texel a technique
// shows is away from the one the true surface shows, on one fixed colour scale for every frame
// of every report, so two heat maps can be compared by eye.
//
// The scale (docs/compare.md): position t = log2(1 + e) / log2(1 + 16) for an error of e texels,
// clamped to [0, 1], so 0 texels is the dark end, 1 texel sits at t = 0.24, 4 texels at 0.57 and
// 16 or more texels at the bright end; colour = the "inferno" ramp (perceptually uniform, dark to
// bright, readable in grey-scale print) at t. Pixels neither frame covers are grey; pixels only
// one frame covers (a wrong silhouette) are magenta, a colour the ramp never reaches.
#pragma once

#include <string>

#include "core/glm_config.hpp"
#include "core/image.hpp"
#include "eval/metrics.hpp"

namespace parallax {

inline constexpr float kHeatMaxTexels = 16.0f;  // errors at and above this are the brightest
inline const glm::vec3 kHeatUncovered{0.32f, 0.32f, 0.32f};
inline const glm::vec3 kHeatCoverageMismatch{1.0f, 0.0f, 1.0f};

// Where an error of `texels` (>= 0) lies on the colour bar, in [0, 1].
float heat_scale_position(float texels);
// The display-encoded (sRGB) colour of an error of `texels`.
glm::vec3 heat_color(float texels);

// The heat map of `errors`: 3 channels, display-encoded, the frames' size.
ImageF uv_error_heatmap(const PixelErrors& errors);

// The colour scale as a self-contained inline SVG element `width` pixels wide: the ramp with
// tick labels in texels, and swatches for "neither covers" and "coverage mismatch".
std::string heat_legend_svg(int width);

}  // namespace parallax
