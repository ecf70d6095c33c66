// Reading and writing image files: PNG through libpng, OpenEXR through the OpenEXR library
// (docs/image_io.md says why these two). Loading never converts colour spaces: a PNG's samples
// come back as stored, scaled to [0, 1], and an EXR's as stored; the caller (e.g. the material
// loader) decides what the numbers mean. Every failure is a parallax::Error naming the file.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/image.hpp"

namespace parallax {

enum class ImageFormat { png, exr };

// The file's format, decided by its signature bytes (never by its extension). Throws when the
// file is missing, unreadable, empty or neither a PNG nor an OpenEXR file.
ImageFormat image_file_format(const std::filesystem::path& path);

// PNG: 8 or 16 bit, grey, grey+alpha, RGB or RGBA (palette and low bit depths are expanded to
// 8-bit RGB(A) or grey; a tRNS chunk becomes an alpha channel), samples divided by 255 or
// 65535. OpenEXR: the channels R,G,B[,A], or Y[,A], or R[,A] alone, half or float, as float.
// Channels as in the file (1 to 4); row 0 is the top of the picture.
ImageF load_image(const std::filesystem::path& path);

// One channel of an image file, as a 1-channel image, chosen by name: any channel of an OpenEXR
// file ("height", "displacement.Y"); R, G, B or A of a colour PNG, Y or A of a grey one. Samples
// as load_image gives them. Throws naming the file and the channels it has when none is `name`.
ImageF load_image_channel(const std::filesystem::path& path, const std::string& name);

// Writes 1 to 4 channels (grey, grey+alpha, RGB, RGBA) with `bits` 8 or 16 per sample; values
// are clamped to [0, 1] and rounded to the nearest code. The file appears only when complete.
void save_png(const std::filesystem::path& path, const ImageF& image, int bits = 8);

// One named float channel of an OpenEXR file: width * height values, row 0 at the top.
struct ExrChannel {
    std::string name;
    std::vector<float> values;
};

// Writes 32-bit float channels with ZIP compression; the file appears only when complete.
// OpenEXR stores channels sorted by name, whatever the order given here.
void save_exr(const std::filesystem::path& path, int width, int height,
              const std::vector<ExrChannel>& channels);

// Every channel of an OpenEXR file, converted to float, in the file's (alphabetical) order.
std::vector<ExrChannel> load_exr_channels(const std::filesystem::path& path, int& width,
                                          int& height);

}  // namespace parallax
