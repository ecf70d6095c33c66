// The orbit camera every frame is seen through: an eye on a sphere around a target, in the
// right-handed, +y-up world of docs/meshes.md. Angles in degrees, lengths in object units.
#pragma once

#include <string_view>

#include "core/glm_config.hpp"

namespace parallax {

struct OrbitCamera {
    // Azimuth about +y: 0 puts the eye on the +z side of the target (looking towards -z);
    // increasing turns the eye counter-clockwise seen from above (90 = on the +x side).
    float yaw_deg = 30.0f;
    // Elevation of the eye above the target's xz-plane, in [-90, 90]; 90 looks straight down.
    float pitch_deg = 35.0f;
    float distance = 3.2f;  // eye to target, > 0
    float fov_y_deg = 40.0f;
    glm::vec3 target{0.0f};
    float near_plane = 0.01f;
    float far_plane = 100.0f;

    glm::vec3 eye() const;
    // World to eye space, looking down -z. Screen-up is the direction in which the eye would move
    // when pitch increases; it is never parallel to the view direction, so ±90 pitch is exact.
    glm::mat4 view() const;
    // OpenGL clip conventions: right-handed eye space, depth -near..-far maps to NDC z -1..1.
    glm::mat4 projection(float aspect) const;
};

// --camera "yaw,pitch,distance", e.g. "30,35,3.2"; the other fields keep their defaults.
// Throws Error naming --camera on anything but three finite numbers with |pitch| <= 90 and
// distance > 0.
OrbitCamera parse_orbit_camera(std::string_view text);

}  // namespace parallax
