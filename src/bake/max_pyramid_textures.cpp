#include "bake/max_pyramid_textures.hpp"

#include <bit>

namespace parallax {

std::vector<BakedSlot> MaxPyramidTextures::slots() const {
    return {{"pyramid", &pyramid}};
}

std::vector<BakedUniform> MaxPyramidTextures::uniforms() const {
    return {{"params.width", params.width},
            {"params.height", params.height},
            {"params.top_level", params.top_level}};
}

void MaxPyramidTextures::attach(shader::BakedData& data) const {
    data.maxmip = {{&pyramid}, params};
}

nlohmann::json MaxPyramidTextures::describe() const {
    return {{"width", params.width},
            {"height", params.height},
            {"levels", params.top_level + 1},
            {"material_hash", material_hash}};
}

MaxPyramidTextures make_max_pyramid_textures(const MaxPyramid& pyramid,
                                             std::uint64_t material_hash) {
    MaxPyramidTextures out;
    out.material_hash = material_hash;
    out.params.width = pyramid.width;
    out.params.height = pyramid.height;
    out.params.top_level = pyramid.top_level;
    const int p = int(std::bit_ceil(unsigned(pyramid.width)));
    const int q = int(std::bit_ceil(unsigned(pyramid.height)));
    out.pyramid.wrap = Wrap::repeat;
    out.pyramid.filter = Filter::nearest;
    out.pyramid.mip_filter = MipFilter::nearest;
    out.pyramid.levels.resize(std::size_t(pyramid.top_level) + 1);
    for (int k = 0; k <= pyramid.top_level; ++k) {
        TextureLevel& level = out.pyramid.levels[std::size_t(k)];
        level.width = std::max(1, p >> k);
        level.height = std::max(1, q >> k);
        level.texels.assign(std::size_t(level.width) * std::size_t(level.height), glm::vec4(0.0f));
        const int nx = pyramid.nodes_x(k);
        for (int y = 0; y < pyramid.nodes_y(k); ++y) {
            for (int x = 0; x < nx; ++x) {
                const std::size_t node = std::size_t(y) * std::size_t(nx) + std::size_t(x);
                level.texels[std::size_t(y) * std::size_t(level.width) + std::size_t(x)] =
                    k == 0 ? pyramid.corners[node]
                           : glm::vec4(pyramid.maxima[std::size_t(k - 1)][node], 0.0f, 0.0f, 1.0f);
            }
        }
    }
    return out;
}

}  // namespace parallax
