// The view the shadow render tests measure against truth (soft_shadow_render_test,
// horizon_shadow_render_test): a 64² built-in material at depth 0.1, 240x135 from 40° above the
// plane, shadows on, the light 23° above the plane (low enough that every surface has shadows
// and penumbrae to compare).
#pragma once

#include <string>

#include "core/scene.hpp"

namespace parallax::testing {

inline SceneDescription shadow_view(const std::string& material, const std::string& mesh) {
    SceneDescription d;
    d.material.builtin = material;
    d.material.builtin_size = 64;
    d.mesh = mesh;
    d.width = 240;
    d.height = 135;
    d.camera.pitch_deg = 40.0f;
    d.depth_scale = 0.1f;
    d.shadows = true;
    d.light.vector = glm::normalize(glm::vec3(-1.0f, 0.45f, 0.3f));
    return d;
}

}  // namespace parallax::testing
