#include "bake/distance_textures.hpp"

#include <cmath>

namespace parallax {

float distance_sample_margin(int width, int height, int slices, float depth_scale,
                             float max_distance) {
    const double sx = 1.0 / double(width);
    const double sy = 1.0 / double(height);
    const double sz = double(depth_scale) / double(slices - 1);
    const double half_diagonal = 0.5 * std::sqrt(sx * sx + sy * sy + sz * sz);
    const double filter_weights = (sx + sy + sz + 3.0 * double(max_distance) / 255.0) / 512.0;
    const double filter_result = double(max_distance) / 255.0;
    return float(half_diagonal + filter_weights + filter_result);
}

std::vector<BakedSlot> DistanceTextures::slots() const {
    return {{"distance", &volume}};
}

std::vector<BakedUniform> DistanceTextures::uniforms() const {
    return {{"params.slices", params.slices},
            {"params.depth_scale", params.depth_scale},
            {"params.max_distance", params.max_distance},
            {"params.sample_margin", params.sample_margin}};
}

void DistanceTextures::attach(shader::BakedData& data) const {
    data.distance = {{&volume}, params};
}

nlohmann::json DistanceTextures::describe() const {
    return {{"width", volume.width},
            {"height", volume.height},
            {"slices", slices},
            {"depth_scale", depth_scale},
            {"max_distance", params.max_distance},
            {"material_hash", material_hash}};
}

DistanceTextures make_distance_textures(const DistanceVolume& volume, std::uint64_t material_hash) {
    DistanceTextures out;
    out.slices = volume.slices;
    out.depth_scale = volume.depth_scale;
    out.material_hash = material_hash;
    out.volume = make_texture_3d(volume.width, volume.height, volume.slices, Wrap::repeat,
                                 Wrap::repeat, Wrap::clamp_to_edge);
    out.volume.storage = TexelStorage::r8_unorm;
    for (std::size_t i = 0; i < volume.codes.size(); ++i) {
        out.volume.texels[i] = glm::vec4(float(volume.codes[i]) / 255.0f, 0.0f, 0.0f, 1.0f);
    }
    out.params.slices = volume.slices;
    out.params.depth_scale = volume.depth_scale;
    out.params.max_distance = volume.max_distance;
    out.params.sample_margin = distance_sample_margin(volume.width, volume.height, volume.slices,
                                                      volume.depth_scale, volume.max_distance);
    return out;
}

}  // namespace parallax
