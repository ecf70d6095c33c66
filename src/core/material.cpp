#include "core/material.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <string>

#include <fmt/format.h>

#include "core/color.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/image_io.hpp"
#include "core/image_resample.hpp"

namespace parallax {
namespace {

std::string quoted(const std::filesystem::path& path) {
    return fmt::format("'{}'", path.string());
}

std::string size_text(const ImageF& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

// The albedo of `source` (grey replicated, or its first three channels) as linear RGB, decoding
// sRGB when the file is a PNG.
ImageF linear_albedo(const ImageF& source, bool srgb, const std::filesystem::path& path) {
    ImageF rgb(source.width, source.height, 3);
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
                rgb.at(x, y, c) = srgb ? srgb_to_linear(value) : value;
            }
        }
    }
    return rgb;
}

// The height image (one channel) that `reading` names in `path`, or channel `fallback` of
// `loaded` (the file as load_image read it) when it names none.
ImageF height_channel(const std::filesystem::path& path, const ImageF& loaded, int fallback,
                      const HeightReading& reading) {
    if (!reading.channel.empty()) {
        return load_image_channel(path, reading.channel);
    }
    ImageF grey(loaded.width, loaded.height, 1);
    for (int y = 0; y < loaded.height; ++y) {
        for (int x = 0; x < loaded.width; ++x) {
            grey.at(x, y) = loaded.at(x, y, fallback);
        }
    }
    return grey;
}

struct Extreme {
    float value;
    int x, y;
};

std::string at_pixel(const Extreme& e) {
    return fmt::format("the value {} at pixel ({}, {})", e.value, e.x, e.y);
}

// Writes D = reading's remap of the heights `v` into A of `rgba`, after checking that every D
// lies in [0, 1] (the error names the value and a midlevel and scale that would fit).
void fill_height(ImageF& rgba, const ImageF& v, const HeightReading& reading,
                 const std::filesystem::path& path) {
    Extreme low{v.at(0, 0), 0, 0};
    Extreme high = low;
    for (int y = 0; y < v.height; ++y) {
        for (int x = 0; x < v.width; ++x) {
            const float value = v.at(x, y);
            if (!std::isfinite(value)) {
                throw Error("height file " + quoted(path) + " has a non-finite value at pixel (" +
                            std::to_string(x) + ", " + std::to_string(y) +
                            ") (expected heights in [0, 1])");
            }
            low = value < low.value ? Extreme{value, x, y} : low;
            high = value > high.value ? Extreme{value, x, y} : high;
        }
    }
    const float scale = reading.scale;
    const float offset = 1.0f - scale * reading.midlevel;
    const auto d = [&](float value) { return scale * value + offset; };
    const bool identity = reading.midlevel == 1.0f && scale == 1.0f;
    // A millionth of the shell's depth of float rounding (the fit the error names puts the
    // extremes at 1 and 0 only to rounding); D is clamped into [0, 1] below.
    constexpr float kRounding = 1e-6f;
    const Extreme* outside = d(high.value) > 1.0f + kRounding ? &high
                             : d(low.value) < -kRounding      ? &low
                                                              : nullptr;
    if (outside != nullptr) {
        const std::string depth = reading.is_depth ? " (of 1 - the depth)" : "";
        if (identity) {
            throw Error("height file " + quoted(path) + " has " + at_pixel(*outside) + depth +
                        " (expected heights in [0, 1]; --height-midlevel and --height-scale "
                        "remap other ranges)");
        }
        std::string fit;
        if (high.value > low.value) {
            fit = fmt::format(", which fit with --height-midlevel {} --height-scale {}", high.value,
                              1.0f / (high.value - low.value));
        }
        throw Error(fmt::format(
            "height file {} has {}{}, which --height-midlevel {} --height-scale {} puts at D = {} "
            "(expected D in [0, 1]: the shell lies below the coarse surface; the values span "
            "[{}, {}]{})",
            quoted(path), at_pixel(*outside), depth, reading.midlevel, scale, d(outside->value),
            low.value, high.value, fit));
    }
    for (int y = 0; y < v.height; ++y) {
        for (int x = 0; x < v.width; ++x) {
            rgba.at(x, y, 3) = std::clamp(d(v.at(x, y)), 0.0f, 1.0f);
        }
    }
}

// The larger of the two sizes on each axis; throws when that many texels would not fit.
void common_size(const ImageF& albedo, const ImageF& height,
                 const std::filesystem::path& albedo_path, const std::filesystem::path& height_path,
                 int& width, int& height_out) {
    width = std::max(albedo.width, height.width);
    height_out = std::max(albedo.height, height.height);
    // The image loaders' own limit (core/image_io.cpp): 2^28 texels.
    if (std::int64_t(width) * height_out > (std::int64_t(1) << 28)) {
        throw Error("albedo file " + quoted(albedo_path) + " (" + size_text(albedo) +
                    ") and height file " + quoted(height_path) + " (" + size_text(height) +
                    ") would be resampled to " + std::to_string(width) + "x" +
                    std::to_string(height_out) +
                    " (expected at most 2^28 texels: give files of matching sizes)");
    }
}

ImageF at_size(const ImageF& image, int width, int height) {
    return image.width == width && image.height == height
               ? image
               : resample_bilinear_repeat(image, width, height);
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
                       const HeightReading& reading) {
    const bool albedo_is_srgb = image_file_format(albedo) == ImageFormat::png;
    const ImageF albedo_image = load_image(albedo);

    const std::filesystem::path& height_path = height_map ? *height_map : albedo;
    ImageF heights;
    if (height_map) {
        heights = height_channel(*height_map, load_image(*height_map), 0, reading);
    } else {
        // Grey+alpha or RGBA: the alpha channel is the last one.
        if (reading.channel.empty() && albedo_image.channels != 2 && albedo_image.channels != 4) {
            throw Error("material file " + quoted(albedo) +
                        " has no alpha channel to hold the height; pass --height-map FILE (or "
                        "--height-channel NAME)");
        }
        heights = height_channel(albedo, albedo_image, albedo_image.channels - 1, reading);
    }
    if (reading.is_depth) {
        for (float& value : heights.samples) {
            value = 1.0f - value;
        }
    }
    int width = 0;
    int height = 0;
    common_size(albedo_image, heights, albedo, height_path, width, height);

    Material material;
    material.name = albedo.stem().string();
    material.rgba = ImageF(width, height, 4);
    const ImageF rgb = at_size(linear_albedo(albedo_image, albedo_is_srgb, albedo), width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            for (int c = 0; c < 3; ++c) {
                material.rgba.at(x, y, c) = rgb.at(x, y, c);
            }
        }
    }
    fill_height(material.rgba, at_size(heights, width, height), reading, height_path);
    material.hash = material_hash(material.rgba);
    return material;
}

}  // namespace parallax
