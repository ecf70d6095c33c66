// A contact sheet: equally sized images in a grid, each with a caption strip above it, as one
// image a person can take in at a glance (the gallery's gallery.png, report figures).
#pragma once

#include <string>
#include <vector>

#include "core/image.hpp"

namespace parallax {

struct ContactSheetTile {
    const ImageF* image;  // 3 channels, display-encoded (what a PNG holds)
    std::string caption;  // one line, ASCII
};

// All tiles must have the size and channel count of the first; throws parallax::Error if not.
ImageF contact_sheet(const std::vector<ContactSheetTile>& tiles, int columns);

}  // namespace parallax
