// sRGB <-> linear conversion of one colour component in [0, 1], by the piecewise transfer
// function of IEC 61966-2-1 (a linear toe below the break point, a 2.4 power above it). Albedo
// PNGs are sRGB-encoded; shading works on linear values.
#pragma once

#include <cmath>

namespace parallax {

// Encoded sRGB value -> linear light.
inline float srgb_to_linear(float encoded) {
    if (encoded <= 0.04045f) {
        return encoded / 12.92f;
    }
    return std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

// Linear light -> encoded sRGB value.
inline float linear_to_srgb(float linear) {
    if (linear <= 0.0031308f) {
        return linear * 12.92f;
    }
    return 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

}  // namespace parallax
