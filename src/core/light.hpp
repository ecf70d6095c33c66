// The one light of a scene: directional (the sun) or a point light, in linear RGB.
#pragma once

#include <optional>
#include <string_view>

#include "core/glm_config.hpp"
#include "core/shared_types.hpp"

namespace parallax {

struct Light {
    enum class Kind { directional, point };
    Kind kind = Kind::directional;
    // directional: unit direction from the surface TOWARDS the light; point: its position.
    // The default comes from the upper front-left, so the default camera (front-right) sees
    // the lit side with shadows falling to the right.
    glm::vec3 vector = glm::normalize(glm::vec3(-0.5f, 1.0f, 0.6f));
    glm::vec3 color{1.0f};  // linear RGB
    // directional: radiance scale; point: radiant intensity, so radiance falls off as 1/d².
    float intensity = 1.0f;
    // directional: the angular radius of the light's disk (the sun's is 0.27°), degrees; 0 is a
    // point direction, whose shadows are hard. Truth samples the disk with its shadow rays
    // (docs/truth.md, "Area light"); steep, pom, relief and secant shade soft shadows from the
    // field's horizon (common/soft_shadow.glsl), the other techniques test the disk's centre.
    float angular_radius_deg = 0.0f;
};

// Both from shaders/common/lighting.glsl (the GPU runs the same): a point light closer than
// MIN_LIGHT_DISTANCE (limits.glsl) is treated as that far, so a surface point at the light's
// position still gets finite radiance and a direction (+y there) instead of inf or NaN.
// The light as the shared code takes it (a GPU uniform block holds the same).
shader::LightParams light_params(const Light& light);

glm::vec3 direction_to_light(const Light& light, glm::vec3 point);  // unit
glm::vec3 radiance_at(const Light& light, glm::vec3 point);         // linear RGB arriving there

// `v` scaled to unit length, or nullopt for the zero vector or a non-finite one. Divides by the
// largest component first, so a tiny nonzero vector, whose length() underflows to 0, works too.
std::optional<glm::vec3> unit_direction(glm::vec3 v);

// --light "dir:x,y,z" (direction towards the light, normalized here; the zero vector is an
// error) or "point:x,y,z" (position), each optionally followed by ",intensity" (>= 0).
// Throws Error naming --light on anything else.
Light parse_light(std::string_view text);

}  // namespace parallax
