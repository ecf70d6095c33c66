#include "core/uv_tiling.hpp"

#include <cmath>

namespace parallax {

UvTilingTerms uv_tiling_terms(const glm::mat3& uv_transform) {
    const float u = glm::length(glm::vec2(uv_transform[0]));
    const float v = glm::length(glm::vec2(uv_transform[1]));
    UvTilingTerms t;
    t.mean = std::sqrt(std::fabs(glm::determinant(glm::mat2(uv_transform))));
    if (u != v) {  // equal axes keep the exact (1, 1) and 1 / mean
        t.aspect = glm::vec2(std::sqrt(v / u), std::sqrt(u / v));
    }
    t.shape_scale = glm::vec3(t.aspect.x * t.aspect.x, 1.0f, t.aspect.y * t.aspect.y) / t.mean;
    return t;
}

}  // namespace parallax
