#include "core/camera.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.hpp"
#include "core/parse.hpp"

namespace parallax {
namespace {

constexpr std::string_view kCameraForm = "yaw,pitch,distance";

// Unit vector from the target towards the eye: the rotation of +z by pitch about -x
// (raising it towards +y), then by yaw about +y.
glm::vec3 eye_direction(float yaw_deg, float pitch_deg) {
    const float yaw = glm::radians(yaw_deg);
    const float pitch = glm::radians(pitch_deg);
    return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw)};
}

// d(eye_direction)/d(pitch): unit and orthogonal to the eye direction at every pitch. Below
// |pitch| = 90 it gives the same view as lookAt with +y up; at ±90 it is the limit of that view,
// so the image turns continuously through the pole instead of degenerating.
glm::vec3 up_direction(float yaw_deg, float pitch_deg) {
    const float yaw = glm::radians(yaw_deg);
    const float pitch = glm::radians(pitch_deg);
    return {-std::sin(pitch) * std::sin(yaw), std::cos(pitch), -std::sin(pitch) * std::cos(yaw)};
}

[[noreturn]] void fail(std::string_view text, const char* what) {
    throw Error(std::string("--camera: ") + what + " in '" + std::string(kCameraForm) + "', got '" +
                std::string(text) + "'");
}

}  // namespace

glm::vec3 OrbitCamera::eye() const {
    return target + distance * eye_direction(yaw_deg, pitch_deg);
}

glm::mat4 OrbitCamera::view() const {
    return glm::lookAtRH(eye(), target, up_direction(yaw_deg, pitch_deg));
}

glm::mat4 OrbitCamera::projection(float aspect) const {
    return glm::perspectiveRH_NO(glm::radians(fov_y_deg), aspect, near_plane, far_plane);
}

OrbitCamera parse_orbit_camera(std::string_view text) {
    const std::vector<float> values = parse_floats(text, "--camera", 3, kCameraForm);
    if (std::fabs(values[1]) > 90.0f) {
        fail(text, "expected pitch in [-90, 90] degrees");
    }
    if (!(values[2] > 0.0f)) {
        fail(text, "expected distance > 0");
    }
    OrbitCamera camera;
    camera.yaw_deg = values[0];
    camera.pitch_deg = values[1];
    camera.distance = values[2];
    return camera;
}

}  // namespace parallax
