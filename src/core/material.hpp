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

// How a material file's height data becomes D (docs/materials.md, "Your own texture sets").
// With the defaults D is the file's value.
struct HeightReading {
    // The channel that holds it (core/image_io.hpp, load_image_channel): an EXR channel's name,
    // or R, G, B, A (Y for grey) of a PNG. Empty: the height map's first channel, or the
    // material file's alpha.
    std::string channel;
    bool is_depth = false;  // the file stores depth: v = 1 - value, else v = value
    // The remap of Blender's Displacement node: the value v that lies on the coarse surface, and
    // the scale of the distance below it, D = 1 + scale * (v - midlevel), as scale * v +
    // (1 - scale * midlevel) so that the defaults give D = v exactly. D must land in [0, 1]
    // (the shell lies below the surface): outside, load_material names the file, the value and
    // the midlevel or scale that would fit.
    float midlevel = 1.0f;
    float scale = 1.0f;
};

// Without height_map: `albedo` holds the albedo in RGB (or grey) and the height in its alpha
// channel (or in reading.channel). With it: albedo from `albedo` (RGB, RGBA with A ignored, or
// grey replicated) and the height from the first channel of `height_map` (or reading.channel).
// PNG albedo is sRGB and decoded to linear; EXR albedo is taken as linear. Heights are never
// colour-converted. Files of different sizes are both enlarged to the larger width and the
// larger height (core/image_resample.hpp), never shrunk.
Material load_material(const std::filesystem::path& albedo,
                       const std::optional<std::filesystem::path>& height_map,
                       const HeightReading& reading = {});

}  // namespace parallax
