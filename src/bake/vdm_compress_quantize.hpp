// The quantizers of the VDM factors (vdm_compress.hpp): one owner for the encode and decode of a
// value, so compress_vdm's decoded floats, the file's codes and read_vdm_file's decode agree bit
// for bit.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/gtc/packing.hpp>

#include "bake/vdm_compress.hpp"

namespace parallax::vdm_quantize {

inline std::uint16_t encode_half(float value) {
    return glm::packHalf1x16(value);
}
inline float decode_half(std::uint16_t code) {
    return glm::unpackHalf1x16(code);
}

// What a GL unorm8 texel reads (code / 255), then the component's multiply-add.
inline float decode_unorm8(std::uint8_t code, float scale, float offset) {
    return offset + scale * (float(code) / 255.0f);
}
inline std::uint8_t encode_unorm8(float value, float scale, float offset) {
    if (!(scale > 0.0f)) {
        return 0;
    }
    const float code = std::round((value - offset) / scale * 255.0f);
    return std::uint8_t(code < 0.0f ? 0.0f : (code > 255.0f ? 255.0f : code));
}

inline int bytes_per_value(VdmQuantization quantization) {
    return quantization == VdmQuantization::float16 ? 2 : 1;
}

// Which component value i of a factor with `components` components belongs to: weights are
// stored [texel * rank + r] (component-minor), functions [r * columns + column] (component-major).
inline int component_of(std::size_t i, std::size_t size, int components, bool component_major) {
    return component_major ? int(i / (size / std::size_t(components)))
                           : int(i % std::size_t(components));
}

// Replaces every value by the decode of its code and returns the coding (empty for float16).
// unorm8 maps each component's [min, max] onto the 256 codes: the error is at most half a step,
// (max - min) / 510, per value.
VdmFactorCoding quantize(std::vector<float>& values, int components, bool component_major,
                         VdmQuantization quantization);

}  // namespace parallax::vdm_quantize
