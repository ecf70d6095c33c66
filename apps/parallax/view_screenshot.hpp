// Screenshots of the viewer: the window's back buffer as the user sees it (image and panel,
// already display-encoded by view_display.frag), saved as an 8-bit sRGB PNG.
#pragma once

#include <filesystem>

#include "core/glm_config.hpp"

namespace parallax::cli {

// Reads the back buffer of the current window (call after the frame is drawn, before it is
// presented) and writes it to `path` (save_png: the file appears only when complete).
void save_screenshot(const std::filesystem::path& path, glm::ivec2 size);

// "parallax-view-YYYYMMDD-HHMMSS-mmm.png" (local time), in the working directory.
std::filesystem::path timestamped_screenshot_path();

}  // namespace parallax::cli
