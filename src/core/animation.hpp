// Animated WebP output (the compare report's orbit animations): one file a browser plays in an
// <img>, smaller than a GIF and without a GIF's 256-colour palette, through libwebp's
// WebPAnimEncoder.
#pragma once

#include <filesystem>
#include <vector>

#include "core/image.hpp"

namespace parallax {

// Writes `frames` (3 channels, display-encoded in [0, 1], all of one size) as a lossy
// (quality 80), endlessly looping animated WebP, each frame shown for `frame_ms` milliseconds.
// The file appears only when complete. Throws parallax::Error naming the file on an empty or
// mixed-size frame list, a bad frame_ms or an encoder failure.
void save_animated_webp(const std::filesystem::path& path, const std::vector<ImageF>& frames,
                        int frame_ms);

}  // namespace parallax
