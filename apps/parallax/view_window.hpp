// The viewer's window: GLFW with an OpenGL 4.5 core context (GLX on X11, so it also runs under
// Xvfb with Mesa llvmpipe) and Dear ImGui drawn over it through its GLFW and OpenGL 3 backends.
// One window per process; the context stays current on the calling thread for its lifetime.
#pragma once

#include <string>
#include <vector>

#include "core/glm_config.hpp"

struct GLFWwindow;

namespace parallax::cli {

class ViewWindow {
  public:
    // Throws parallax::Error in one line when there is no display (suggesting xvfb-run) or the
    // display offers no OpenGL 4.5 core context.
    ViewWindow(int width, int height, const std::string& title);
    ~ViewWindow();
    ViewWindow(const ViewWindow&) = delete;
    ViewWindow& operator=(const ViewWindow&) = delete;

    bool should_close() const;
    void request_close();
    // Polls input and starts an ImGui frame: the panel is built between this and render_ui().
    void begin_frame();
    // Draws the frame's ImGui widgets into the window's back buffer.
    void render_ui();
    // Shows the back buffer.
    void present();
    // In pixels (the image's size), which may differ from the window's size on high-DPI screens.
    glm::ivec2 framebuffer_size() const;
    // Whether the key (a GLFW key code) went down during this frame's begin_frame(), unless
    // ImGui wanted the keyboard (typing into a field). Recorded as events arrive, so a tap
    // shorter than a frame still counts.
    bool key_pressed(int glfw_key) const;

  private:
    static void record_key(GLFWwindow* window, int key, int scancode, int action, int mods);

    GLFWwindow* window_ = nullptr;
    std::vector<int> pressed_keys_;
};

}  // namespace parallax::cli
