#include "core/frame_shading.hpp"

#include "core/uv_tiling.hpp"

namespace parallax {

shader::ShadingInputs frame_shading_inputs(const Scene& scene) {
    const SceneDescription& d = scene.description;
    shader::ShadingInputs s;
    s.ambient = glm::vec3(d.shading.ambient);
    s.specular = d.shading.specular;
    s.shininess = d.shading.shininess;
    s.depth_scale = d.depth_scale;
    s.bump = technique_info(d.technique).bump_normal;
    s.light_visibility = 1.0f;
    s.uv_aspect = uv_tiling_terms(scene.uv_transform).aspect;
    s.normal_mapped = !d.material.normal_map.empty();
    return s;
}

bool runs_shared_shadows(const Scene& scene) {
    return horizon_shadows(scene.description) ||
           (scene.description.shadows && technique_info(scene.description.technique).shadow);
}

}  // namespace parallax
