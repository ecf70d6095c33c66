#include "bake/vdm_compress_quantize.hpp"

#include <algorithm>
#include <limits>

namespace parallax::vdm_quantize {

VdmFactorCoding quantize(std::vector<float>& values, int components, bool component_major,
                         VdmQuantization quantization) {
    VdmFactorCoding coding;
    if (quantization == VdmQuantization::float16) {
        for (float& value : values) {
            value = decode_half(encode_half(value));
        }
        return coding;
    }
    std::vector<float> low(std::size_t(components), std::numeric_limits<float>::max());
    std::vector<float> high(std::size_t(components), std::numeric_limits<float>::lowest());
    for (std::size_t i = 0; i < values.size(); ++i) {
        const int r = component_of(i, values.size(), components, component_major);
        low[std::size_t(r)] = std::min(low[std::size_t(r)], values[i]);
        high[std::size_t(r)] = std::max(high[std::size_t(r)], values[i]);
    }
    coding.offset = low;
    coding.scale.resize(std::size_t(components));
    for (std::size_t r = 0; r < coding.scale.size(); ++r) {
        coding.scale[r] = values.empty() ? 0.0f : high[r] - low[r];
        if (values.empty()) {
            coding.offset[r] = 0.0f;
        }
    }
    for (std::size_t i = 0; i < values.size(); ++i) {
        const auto r = std::size_t(component_of(i, values.size(), components, component_major));
        values[i] = decode_unorm8(encode_unorm8(values[i], coding.scale[r], coding.offset[r]),
                                  coding.scale[r], coding.offset[r]);
    }
    return coding;
}

}  // namespace parallax::vdm_quantize
