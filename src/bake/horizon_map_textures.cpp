#include "bake/horizon_map_textures.hpp"

#include <glm/gtc/packing.hpp>

namespace parallax {

std::vector<BakedSlot> HorizonMapTextures::slots() const {
    return {{"angles", &angles}};
}

std::vector<BakedUniform> HorizonMapTextures::uniforms() const {
    return {{"params.azimuths", params.azimuths}};
}

void HorizonMapTextures::attach(shader::BakedData& data) const {
    data.horizon = {{&angles}, params};
}

nlohmann::json HorizonMapTextures::describe() const {
    return {{"width", angles.width},
            {"height", angles.height},
            {"azimuths", params.azimuths},
            {"material_hash", material_hash}};
}

HorizonMapTextures make_horizon_map_textures(const HorizonMap& map, std::uint64_t material_hash) {
    HorizonMapTextures out;
    out.material_hash = material_hash;
    out.params.azimuths = map.azimuths;
    out.angles =
        make_texture_2d_array(map.width, map.height, map.azimuths / 4, Wrap::repeat, Wrap::repeat);
    out.angles.storage = TexelStorage::rgba16f;
    const std::size_t texels = std::size_t(map.width) * std::size_t(map.height);
    for (std::size_t t = 0; t < texels; ++t) {
        for (int k = 0; k < map.azimuths; ++k) {
            // code / 255 as the half float GL_RGBA16F holds (within 2^-12 of it, a 16th of
            // the code's step), so both renderers blend the same values.
            const float value =
                float(map.codes[t * std::size_t(map.azimuths) + std::size_t(k)]) / 255.0f;
            out.angles.texels[std::size_t(k / 4) * texels + t][k % 4] =
                glm::unpackHalf1x16(glm::packHalf1x16(value));
        }
    }
    return out;
}

}  // namespace parallax
