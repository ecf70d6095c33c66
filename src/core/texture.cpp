#include "core/texture.hpp"

#include <cstddef>
#include <string>

#include "core/error.hpp"

namespace parallax {
namespace {

// GL's expansion of fewer channels into RGBA (GL 4.5 table 15.1): missing G, B are 0, A is 1;
// a one-channel image is luminance-like only in our convention, so R is its value.
glm::vec4 texel_from_image(const ImageF& image, int x, int y) {
    glm::vec4 t(0.0f, 0.0f, 0.0f, 1.0f);
    for (int c = 0; c < image.channels && c < 4; ++c) {
        t[c] = image.at(x, y, c);
    }
    return t;
}

TextureLevel half_level(const TextureLevel& src) {
    TextureLevel dst;
    dst.width = src.width > 1 ? src.width / 2 : 1;
    dst.height = src.height > 1 ? src.height / 2 : 1;
    dst.texels.resize(std::size_t(dst.width) * dst.height);
    for (int y = 0; y < dst.height; ++y) {
        for (int x = 0; x < dst.width; ++x) {
            const int x0 = src.width > 1 ? 2 * x : 0;
            const int y0 = src.height > 1 ? 2 * y : 0;
            const int x1 = src.width > 1 ? x0 + 1 : 0;
            const int y1 = src.height > 1 ? y0 + 1 : 0;
            const auto at = [&](int sx, int sy) {
                return src.texels[std::size_t(sy) * src.width + sx];
            };
            dst.texels[std::size_t(y) * dst.width + x] =
                0.25f * (at(x0, y0) + at(x1, y0) + at(x0, y1) + at(x1, y1));
        }
    }
    return dst;
}

}  // namespace

Texture2D make_texture(const ImageF& image, Wrap wrap, Filter filter, MipFilter mip_filter) {
    if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4) {
        throw Error("cannot make a texture from an image of " + std::to_string(image.width) + "x" +
                    std::to_string(image.height) + " pixels and " + std::to_string(image.channels) +
                    " channels (expected a non-empty image with 1 to 4 channels)");
    }
    Texture2D texture;
    texture.wrap = wrap;
    texture.filter = filter;
    texture.mip_filter = mip_filter;
    TextureLevel base;
    base.width = image.width;
    base.height = image.height;
    base.texels.resize(std::size_t(image.width) * image.height);
    for (int y = 0; y < image.height; ++y) {
        const int row = image.height - 1 - y;  // picture top row -> last texture row (v near 1)
        for (int x = 0; x < image.width; ++x) {
            base.texels[std::size_t(y) * image.width + x] = texel_from_image(image, x, row);
        }
    }
    texture.levels.push_back(std::move(base));
    while (texture.levels.back().width > 1 || texture.levels.back().height > 1) {
        texture.levels.push_back(half_level(texture.levels.back()));
    }
    return texture;
}

Texture2DArray make_texture_2d_array(int width, int height, int layers, Wrap wrap_s, Wrap wrap_t) {
    if (width <= 0 || height <= 0 || layers <= 0) {
        throw Error("cannot make a 2D array texture of " + std::to_string(width) + "x" +
                    std::to_string(height) + "x" + std::to_string(layers) +
                    " texels (expected at least 1 on every axis)");
    }
    Texture2DArray t;
    t.width = width;
    t.height = height;
    t.layers = layers;
    t.wrap_s = wrap_s;
    t.wrap_t = wrap_t;
    t.texels.assign(std::size_t(width) * std::size_t(height) * std::size_t(layers),
                    glm::vec4(0.0f));
    return t;
}

Texture3D make_texture_3d(int width, int height, int depth, Wrap wrap_s, Wrap wrap_t, Wrap wrap_r,
                          Filter filter) {
    if (width <= 0 || height <= 0 || depth <= 0) {
        throw Error("cannot make a 3D texture of " + std::to_string(width) + "x" +
                    std::to_string(height) + "x" + std::to_string(depth) +
                    " texels (expected at least 1 on every axis)");
    }
    Texture3D t;
    t.width = width;
    t.height = height;
    t.depth = depth;
    t.wrap_s = wrap_s;
    t.wrap_t = wrap_t;
    t.wrap_r = wrap_r;
    t.filter = filter;
    t.texels.assign(std::size_t(width) * std::size_t(height) * std::size_t(depth), glm::vec4(0.0f));
    return t;
}

}  // namespace parallax
