#include "core/material.hpp"

#include <bit>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "core/color.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/image_io.hpp"

namespace parallax {
namespace {

std::string quoted(const std::filesystem::path& path) {
    return fmt::format("'{}'", path.string());
}

std::string size_text(const ImageF& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

// Writes the albedo of `source` (grey replicated, or its first three channels) into RGB of
// `rgba`, decoding sRGB when the file is a PNG.
void fill_albedo(ImageF& rgba, const ImageF& source, bool srgb, const std::filesystem::path& path) {
    const bool grey = source.channels < 3;
    for (int y = 0; y < source.height; ++y) {
        for (int x = 0; x < source.width; ++x) {
            for (int c = 0; c < 3; ++c) {
                const float value = source.at(x, y, grey ? 0 : c);
                if (!std::isfinite(value)) {
                    throw Error("albedo file " + quoted(path) +
                                " has a non-finite value at pixel (" + std::to_string(x) + ", " +
                                std::to_string(y) + ")");
                }
                rgba.at(x, y, c) = srgb ? srgb_to_linear(value) : value;
            }
        }
    }
}

// Writes channel `channel` of `source` into A of `rgba` as D, checking D is in [0, 1].
void fill_height(ImageF& rgba, const ImageF& source, int channel, bool height_is_depth,
                 const std::filesystem::path& path) {
    for (int y = 0; y < source.height; ++y) {
        for (int x = 0; x < source.width; ++x) {
            const float value = source.at(x, y, channel);
            if (!(value >= 0.0f && value <= 1.0f)) {
                throw Error("height file " + quoted(path) + " has the value " +
                            std::to_string(value) + " at pixel (" + std::to_string(x) + ", " +
                            std::to_string(y) + ") (expected heights in [0, 1])");
            }
            rgba.at(x, y, 3) = height_is_depth ? 1.0f - value : value;
        }
    }
}

}  // namespace

std::uint64_t material_hash(const ImageF& rgba) {
    std::uint64_t hash = fnv1a64_u32(std::uint32_t(rgba.width), kFnv1a64OffsetBasis);
    hash = fnv1a64_u32(std::uint32_t(rgba.height), hash);
    for (float sample : rgba.samples) {
        hash = fnv1a64_u32(std::bit_cast<std::uint32_t>(sample), hash);
    }
    return hash;
}

Material load_material(const std::filesystem::path& albedo,
                       const std::optional<std::filesystem::path>& height_map,
                       bool height_is_depth) {
    const bool albedo_is_srgb = image_file_format(albedo) == ImageFormat::png;
    const ImageF albedo_image = load_image(albedo);

    Material material;
    material.name = albedo.stem().string();
    material.rgba = ImageF(albedo_image.width, albedo_image.height, 4);
    fill_albedo(material.rgba, albedo_image, albedo_is_srgb, albedo);
    if (height_map) {
        const ImageF height_image = load_image(*height_map);
        if (height_image.width != albedo_image.width ||
            height_image.height != albedo_image.height) {
            throw Error("height file " + quoted(*height_map) + " is " + size_text(height_image) +
                        " but albedo file " + quoted(albedo) + " is " + size_text(albedo_image) +
                        " (expected the same size)");
        }
        fill_height(material.rgba, height_image, 0, height_is_depth, *height_map);
    } else {
        // Grey+alpha or RGBA: the alpha channel is the last one.
        if (albedo_image.channels != 2 && albedo_image.channels != 4) {
            throw Error("material file " + quoted(albedo) +
                        " has no alpha channel to hold the height; pass --height-map FILE");
        }
        fill_height(material.rgba, albedo_image, albedo_image.channels - 1, height_is_depth,
                    albedo);
    }
    material.hash = material_hash(material.rgba);
    return material;
}

}  // namespace parallax
