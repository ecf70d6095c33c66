// What the renderers and truth derive from the scene's uv transform (--uv-tiling U,V: u
// repeated U times, v V times; docs/conventions.md, "Tiling"). A technique traces in uv space,
// where one unit of u, of v and of depth (times depth_scale) is the same world length: the
// geometric mean of a u unit's and a v unit's world length, `uv_scale`. With U != V a u unit
// and a v unit differ in world length, so tangent-frame directions are rescaled into that space
// (common/view.glsl, uv_space_direction) and its normals back (true_normal).
#pragma once

#include <glm/glm.hpp>

namespace parallax {

struct UvTilingTerms {
    // The mean tiling sqrt(U V): a uv unit after the transform spans this much less world (the
    // geometric mean of both axes) than before it.
    float mean = 1.0f;
    // The world length of a u unit and of a v unit over their geometric mean: (sqrt(V / U),
    // sqrt(U / V)); (1, 1) when both axes repeat alike. shader::ShadingInputs::uv_aspect.
    glm::vec2 aspect{1.0f};
    // Multiplies tangent_shape_operator's (xx, xy, yy) (per uv unit of the mesh's own uv) into
    // uv space: (aspect.x^2, 1, aspect.y^2) / mean (mesh.hpp's "a uv transform that tiles the
    // texture n times divides it by n", per axis).
    glm::vec3 shape_scale{1.0f};
};

// From the transform's columns: U = |column 0|, V = |column 1| (build_scene makes it diagonal).
UvTilingTerms uv_tiling_terms(const glm::mat3& uv_transform);

}  // namespace parallax
