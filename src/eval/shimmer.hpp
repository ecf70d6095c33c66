// Temporal stability of an animation (issue 9; docs/metrics.md, "Shimmer"): how much its colour
// changes from one frame to the next, and how much more (or less) a technique's animation
// changes than the antialiased truth's animation of the same camera path. The camera moves, so
// the truth changes too (texture sliding past, parallax); what a technique adds on top is
// aliasing that crawls and flickers, and intersection errors that jump between frames.
#pragma once

#include <vector>

#include "core/image.hpp"

namespace parallax {

// The mean over consecutive frame pairs (i, i + 1), i in [0, n - 2] (no wrap to frame 0), over
// all pixels and the 3 channels, of |a - b|, with the frames display-encoded (sRGB, as
// color_for_display gives them) and each sample clamped to [0, 1] as the PNG clamps: units of
// the encoded value, 1 = full scale (x 255 for 8-bit steps). 0 for fewer than 2 frames. Throws
// Error unless all frames have 3 channels and one size.
double mean_frame_change(const std::vector<ImageF>& frames);

// mean_frame_change(technique) - mean_frame_change(truth): positive when the technique's
// animation changes more than the truth's (shimmer), negative when less (blurred, or missing
// motion the truth has). Throws Error unless both have the same frame count and frame size.
double shimmer(const std::vector<ImageF>& technique, const std::vector<ImageF>& truth);

}  // namespace parallax
