// Resampling a tiling image to another size, for a texture set whose files differ in size
// (core/material.cpp): the material is one RGBA image, so its albedo and height must agree.
#pragma once

#include "core/image.hpp"

namespace parallax {

// `image` at width x height, each channel bilinear with repeat wrap, texel centres aligned
// ((x + 0.5) / width covers the same uv as in the source). Meant for enlarging: a technique reads
// a height map as its bilinear interpolation, so the enlarged map samples that same surface at
// its texel centres (a shrunk one would drop features; material.cpp never shrinks).
ImageF resample_bilinear_repeat(const ImageF& image, int width, int height);

}  // namespace parallax
