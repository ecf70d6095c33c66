// The viewer's mouse and keys. Input Dear ImGui wants (over the panel, or typing into a field)
// never also moves the camera or triggers a key.
#pragma once

#include "core/camera.hpp"
#include "view_window.hpp"

namespace parallax::cli {

// Left drag turns the orbit camera (yaw, pitch), the wheel moves it nearer or farther; read
// from ImGui's mouse state of this frame.
void orbit_with_mouse(OrbitCamera& camera);

// F12 or P went down this frame.
bool screenshot_key_pressed(const ViewWindow& window);
// T went down this frame: ray trace the truth of this view (view_truth.hpp).
bool truth_key_pressed(const ViewWindow& window);
// Escape went down this frame.
bool close_key_pressed(const ViewWindow& window);

}  // namespace parallax::cli
