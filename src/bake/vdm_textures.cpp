#include "bake/vdm_textures.hpp"

#include <string>

#include "core/error.hpp"

namespace parallax {
namespace {

// Component r of a factor goes to channel r % 4 of layer r / 4.
void put(Texture2DArray& t, int layer, int x, int y, int channel, float value) {
    t.texels[(std::size_t(layer) * t.height + y) * t.width + x][channel] = value;
}

void check_rank(int rank, const char* what) {
    if (rank <= 0 || rank % 4 != 0 || rank > 4 * shader::MAX_VDM_GROUPS) {
        throw Error(std::string("VDM table: ") + what + " rank " + std::to_string(rank) +
                    " is not a multiple of 4 in [4, " + std::to_string(4 * shader::MAX_VDM_GROUPS) +
                    "]");
    }
}

}  // namespace

shader::VdmTable VdmTextures::table() const {
    return {{&weights}, {&functions}, {&silhouette}, params};
}

// In the order of shaders/data/vdm_table.glsl's members.
std::vector<BakedSlot> VdmTextures::slots() const {
    return {{"weights", &weights}, {"functions", &functions}, {"silhouette", &silhouette}};
}

std::vector<BakedUniform> VdmTextures::uniforms() const {
    return {{"params.polar_count", params.polar_count},
            {"params.azimuth_count", params.azimuth_count},
            {"params.curvature_count", params.curvature_count},
            {"params.groups", params.groups},
            {"params.silhouette_groups", params.silhouette_groups},
            {"params.max_polar", params.max_polar},
            {"params.max_curvature", params.max_curvature},
            {"params.shadow_bias", params.shadow_bias}};
}

void VdmTextures::attach(shader::BakedData& data) const {
    data.vdm = table();
}

nlohmann::json VdmTextures::describe() const {
    return {{"size", layout.size},
            {"polar_count", layout.polar_count},
            {"azimuth_count", layout.azimuth_count},
            {"curvature_count", layout.curvature_count},
            {"max_polar_degrees", layout.max_polar * 180.0 / 3.14159265358979},
            {"max_curvature", layout.max_curvature},
            {"depth_scale", layout.depth_scale},
            {"rank", rank},
            {"silhouette_rank", silhouette_rank},
            {"material_hash", material_hash}};
}

VdmTextures make_vdm_textures(const VdmCompressed& table, std::uint64_t material_hash) {
    check_rank(table.rank, "depth");
    check_rank(table.silhouette_rank, "silhouette");
    const VdmLayout& l = table.layout;
    const int groups = table.rank / 4;
    const int silhouette_groups = table.silhouette_rank / 4;
    // The functions take one array layer per group and curvature sample; GL 4.5 guarantees
    // 2048 (GL_MAX_ARRAY_TEXTURE_LAYERS), which 48 groups reach at 43 curvature samples.
    constexpr int kGuaranteedLayers = 2048;
    if (groups * l.curvature_count > kGuaranteedLayers) {
        throw Error("VDM table: rank " + std::to_string(table.rank) + " at " +
                    std::to_string(l.curvature_count) + " curvature samples needs " +
                    std::to_string(groups * l.curvature_count) +
                    " texture layers, more than the 2048 GL guarantees (lower --rank or "
                    "--curvatures)");
    }
    VdmTextures out;
    out.layout = l;
    out.rank = table.rank;
    out.silhouette_rank = table.silhouette_rank;
    out.material_hash = material_hash;

    out.weights = make_texture_2d_array(l.size, l.size, groups + silhouette_groups, Wrap::repeat,
                                        Wrap::repeat);
    for (int texel = 0; texel < l.texel_count(); ++texel) {
        const int x = texel % l.size;
        const int y = texel / l.size;
        for (int r = 0; r < table.rank; ++r) {
            put(out.weights, r / 4, x, y, r % 4,
                table.weights[std::size_t(texel) * table.rank + r]);
        }
        for (int r = 0; r < table.silhouette_rank; ++r) {
            put(out.weights, groups + r / 4, x, y, r % 4,
                table.silhouette_weights[std::size_t(texel) * table.silhouette_rank + r]);
        }
    }

    // x = azimuth (periodic), y = polar angle (clamped: beyond max_polar the last sample holds).
    out.functions =
        make_texture_2d_array(l.azimuth_count, l.polar_count, groups * l.curvature_count,
                              Wrap::repeat, Wrap::clamp_to_edge);
    for (int r = 0; r < table.rank; ++r) {
        for (int i = 0; i < l.curvature_count; ++i) {
            for (int j = 0; j < l.azimuth_count; ++j) {
                for (int k = 0; k < l.polar_count; ++k) {
                    const float e =
                        table.functions[std::size_t(r) * l.column_count() + l.column(k, j, i)];
                    put(out.functions, (r / 4) * l.curvature_count + i, j, k, r % 4, e);
                }
            }
        }
    }

    // x = azimuth, y = curvature sample (clamped).
    out.silhouette = make_texture_2d_array(l.azimuth_count, l.curvature_count, silhouette_groups,
                                           Wrap::repeat, Wrap::clamp_to_edge);
    for (int r = 0; r < table.silhouette_rank; ++r) {
        for (int i = 0; i < l.curvature_count; ++i) {
            for (int j = 0; j < l.azimuth_count; ++j) {
                const float e =
                    table.silhouette_functions[std::size_t(r) * l.silhouette_column_count() +
                                               l.silhouette_column(j, i)];
                put(out.silhouette, r / 4, j, i, r % 4, e);
            }
        }
    }

    out.params.polar_count = l.polar_count;
    out.params.azimuth_count = l.azimuth_count;
    out.params.curvature_count = l.curvature_count;
    out.params.groups = groups;
    out.params.silhouette_groups = silhouette_groups;
    out.params.max_polar = l.max_polar;
    out.params.max_curvature = l.max_curvature;
    out.params.shadow_bias = kVdmShadowBias;
    return out;
}

}  // namespace parallax
