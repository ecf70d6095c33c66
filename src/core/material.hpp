// A material as every technique reads it (DESIGN.md, "The model"): one RGBA float image with
// the albedo in RGB (linear) and the height D in A. D is in [0, 1]: 1 touches the coarse surface
// (the top of the detail shell), 0 lies depth_scale below it. docs/materials.md has the details.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "core/image.hpp"

namespace parallax {

struct Material {
    std::string name;        // file stem, or the built-in material's name
    ImageF rgba;             // 4 channels, row 0 = top of the picture
    std::uint64_t hash = 0;  // material_hash(rgba): identifies the content for caches, sidecars
};

// FNV-1a 64 over the width, the height (each as 4 little-endian bytes) and every float sample
// (its IEEE bits, 4 little-endian bytes), so equal hashes mean equal content on any machine.
std::uint64_t material_hash(const ImageF& rgba);

// Without height_map: `albedo` holds the albedo in RGB (or grey) and the height in its alpha
// channel. With it: albedo from `albedo` (RGB, RGBA with A ignored, or grey replicated) and the
// height from the first channel of `height_map`, which must have the same size. PNG albedo is
// sRGB and decoded to linear; EXR albedo is taken as linear. Heights are never colour-converted.
// height_is_depth: the file stores depth, D = 1 - value.
Material load_material(const std::filesystem::path& albedo,
                       const std::optional<std::filesystem::path>& height_map,
                       bool height_is_depth);

}  // namespace parallax
