#include "view_controls.hpp"

#include <algorithm>
#include <cmath>

#define GLFW_INCLUDE_NONE  // GL comes from libepoxy; GLFW must not include GL/gl.h
#include <GLFW/glfw3.h>
#include <imgui.h>

namespace parallax::cli {
namespace {

constexpr float kDegreesPerPixel = 0.3f;
constexpr float kZoomPerWheelStep = 0.9f;  // distance factor per wheel notch towards the target
// The nearest the eye comes stays well beyond the near plane and the meshes' unit-sphere
// extent; the farthest keeps a mesh a few pixels wide at most window sizes.
constexpr float kMinDistance = 0.3f;
constexpr float kMaxDistance = 50.0f;

}  // namespace

void orbit_with_mouse(OrbitCamera& camera) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureMouse) {
        return;
    }
    // Not on the frame the button goes down: that frame's delta is the move before the press.
    if (io.MouseDown[ImGuiMouseButton_Left] && io.MouseDownDuration[ImGuiMouseButton_Left] > 0.0f) {
        // Dragging right turns the eye to the left around the target: the scene follows the hand.
        camera.yaw_deg =
            std::remainder(camera.yaw_deg - io.MouseDelta.x * kDegreesPerPixel, 360.0f);
        camera.pitch_deg =
            std::clamp(camera.pitch_deg + io.MouseDelta.y * kDegreesPerPixel, -90.0f, 90.0f);
    }
    if (io.MouseWheel != 0.0f) {
        camera.distance = std::clamp(camera.distance * std::pow(kZoomPerWheelStep, io.MouseWheel),
                                     kMinDistance, kMaxDistance);
    }
}

bool screenshot_key_pressed(const ViewWindow& window) {
    return window.key_pressed(GLFW_KEY_F12) || window.key_pressed(GLFW_KEY_P);
}

bool truth_key_pressed(const ViewWindow& window) {
    return window.key_pressed(GLFW_KEY_T);
}

bool close_key_pressed(const ViewWindow& window) {
    return window.key_pressed(GLFW_KEY_ESCAPE);
}

}  // namespace parallax::cli
