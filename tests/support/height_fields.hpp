// Height fields and views for the techniques' tests that trace rays through baked data
// (sphere_trace_test.cpp, maxmip_test.cpp).
#pragma once

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "core/glsl_compat.hpp"
#include "core/image.hpp"
#include "core/texture.hpp"

namespace parallax::testing {

inline constexpr double kPi = 3.14159265358979323846;

// A size x size material whose texel (x, y) (row y at v = (y + 0.5) / size) has the given height.
inline Texture2D height_texture(int size, const std::function<float(int, int)>& height,
                                Wrap wrap = Wrap::repeat) {
    ImageF image(size, size, 4, 0.5f);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            image.at(x, size - 1 - y, 3) = height(x, y);
        }
    }
    return make_texture(image, wrap);
}

// One-texel posts at full height on 6 % of the texels, the rest a low floor (heights below 0.1):
// each bilinear post is a tent one texel either side of its centre.
inline Texture2D one_texel_posts(int size, std::mt19937& rng) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<float> heights(std::size_t(size) * std::size_t(size));
    for (float& h : heights) {
        h = unit(rng) < 0.06f ? 1.0f : 0.1f * unit(rng);
    }
    return height_texture(size, [&](int x, int y) { return heights[std::size_t(y * size + x)]; });
}

// The unit view vector (towards the eye) at this elevation above the surface and azimuth from +u.
inline glm::vec3 view_from_angles(double elevation_deg, double azimuth_deg) {
    const double e = elevation_deg * kPi / 180, a = azimuth_deg * kPi / 180;
    return glm::vec3(float(std::cos(e) * std::cos(a)), float(std::cos(e) * std::sin(a)),
                     float(std::sin(e)));
}

}  // namespace parallax::testing
