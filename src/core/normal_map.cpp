#include "core/normal_map.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>
#include <glm/glm.hpp>

#include "core/error.hpp"
#include "core/image_io.hpp"
#include "core/material.hpp"

namespace parallax {

NormalMap load_normal_map(const std::filesystem::path& path, bool y_down) {
    const ImageF image = load_image(path);
    if (image.channels < 3) {
        throw Error(
            fmt::format("normal map '{}' has {} channel{} (expected RGB: (n + 1) / 2 of "
                        "a tangent-space normal)",
                        path.string(), image.channels, image.channels == 1 ? "" : "s"));
    }
    ImageF normals(image.width, image.height, 4);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            glm::vec3 n(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2));
            n = n * 2.0f - 1.0f;
            if (y_down) {
                n.y = -n.y;
            }
            const float length = glm::length(n);
            // NaN fails both tests too.
            if (!(length >= 0.5f && length <= 2.0f) || !(n.z >= -0.01f)) {
                throw Error(fmt::format(
                    "normal map '{}' has ({:.3g}, {:.3g}, {:.3g}) at pixel ({}, {}), not a "
                    "tangent-space normal (expected RGB = (n + 1) / 2 of a unit n with z >= 0)",
                    path.string(), image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2), x, y));
            }
            n.z = std::max(n.z, 0.0f);
            n = glm::normalize(n);
            for (int c = 0; c < 3; ++c) {
                normals.at(x, y, c) = n[c];
            }
            normals.at(x, y, 3) = 1.0f;
        }
    }
    return {make_texture(normals), material_hash(normals)};
}

ImageF height_normals_rgb(const ImageF& rgba, float depth_scale) {
    const int w = rgba.width, h = rgba.height;
    const auto d = [&](int x, int y) { return rgba.at((x + w) % w, (y + h) % h, 3); };
    ImageF rgb(w, h, 3);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            // Per uv unit; image rows run down the picture and v up, so dD/dv takes the row
            // above minus the row below.
            const float du = (d(x + 1, y) - d(x - 1, y)) * float(w) / 2.0f;
            const float dv = (d(x, y - 1) - d(x, y + 1)) * float(h) / 2.0f;
            const glm::vec3 n =
                glm::normalize(glm::vec3(-du * depth_scale, -dv * depth_scale, 1.0f));
            for (int c = 0; c < 3; ++c) {
                rgb.at(x, y, c) = (n[c] + 1.0f) / 2.0f;
            }
        }
    }
    return rgb;
}

NormalMap flat_normal_map() {
    ImageF flat(1, 1, 4);
    flat.samples = {0.0f, 0.0f, 1.0f, 1.0f};
    return {make_texture(flat), material_hash(flat)};
}

}  // namespace parallax
