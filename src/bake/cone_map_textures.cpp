#include "bake/cone_map_textures.hpp"

#include "core/half_float.hpp"

namespace parallax {

std::vector<BakedSlot> ConeMapTextures::slots() const {
    return {{"cones", &cones}};
}

std::vector<BakedUniform> ConeMapTextures::uniforms() const {
    return {};
}

void ConeMapTextures::attach(shader::BakedData& data) const {
    (data_kind == DataKind::relaxed_cone ? data.relaxed_cone : data.cone) = {{&cones}};
}

nlohmann::json ConeMapTextures::describe() const {
    const TextureLevel& level = cones.levels.at(0);
    return {{"width", level.width}, {"height", level.height / 2}, {"material_hash", material_hash}};
}

ConeMapTextures make_cone_map_textures(const ConeMap& map, std::uint64_t material_hash,
                                       DataKind kind) {
    ConeMapTextures out;
    out.data_kind = kind;
    out.material_hash = material_hash;
    out.cones.wrap = Wrap::repeat;
    out.cones.filter = Filter::nearest;
    out.cones.mip_filter = MipFilter::none;
    TextureLevel& level = out.cones.levels.emplace_back();
    level.width = map.width;
    level.height = 2 * map.height;
    level.texels.reserve(2 * map.cells.size());
    // Half floats, rounded so that a cone only narrows: the apex up, the ratios down.
    out.cones.storage = TexelStorage::rgba16f;
    for (int qy = 0; qy < 2; ++qy) {
        for (const ConeCell& cell : map.cells) {
            level.texels.emplace_back(half_at_or_above(cell.apex),
                                      half_at_or_below(cell.ratios[ray_quadrant(false, qy == 1)]),
                                      half_at_or_below(cell.ratios[ray_quadrant(true, qy == 1)]),
                                      1.0f);
        }
    }
    return out;
}

}  // namespace parallax
