#include "core/baked_textures.hpp"

namespace parallax {

shader::BakedData baked_samplers(const BakedDataSet& baked) {
    shader::BakedData data{};
    for (const std::shared_ptr<const BakedTextures>& kind : baked) {
        if (kind) {
            kind->attach(data);
        }
    }
    return data;
}

}  // namespace parallax
