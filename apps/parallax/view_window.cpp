#include "view_window.hpp"

#include <algorithm>
#include <cstdlib>

#define GLFW_INCLUDE_NONE  // GL comes from libepoxy elsewhere; GLFW must not include GL/gl.h
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "core/error.hpp"

namespace parallax::cli {
namespace {

// GLFW reports why it failed through a callback, not a return value.
std::string glfw_error;

void remember_glfw_error(int, const char* description) {
    glfw_error = description;
}

std::string display_name() {
    const char* display = std::getenv("DISPLAY");
    return display ? display : "";
}

}  // namespace

ViewWindow::ViewWindow(int width, int height, const std::string& title) {
    glfwSetErrorCallback(remember_glfw_error);
    if (!glfwInit()) {
        throw Error("view: no display to open a window on (GLFW: " + glfw_error +
                    "); run it in a desktop session, or headless under Xvfb: xvfb-run -a "
                    "parallax view ...");
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
        glfwTerminate();
        throw Error("view: the display '" + display_name() +
                    "' gives no OpenGL 4.5 core window (GLFW: " + glfw_error +
                    "); Mesa's llvmpipe provides one, e.g. under xvfb-run -a parallax view ...");
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(1);  // the display's refresh rate is enough; no need to spin the GPU
    // Before ImGui's backend installs its callbacks, which then call this one too.
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, record_key);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // write no imgui.ini into the working directory
    ImGui::StyleColorsDark();
    const bool glfw_backend = ImGui_ImplGlfw_InitForOpenGL(window_, true);
    if (!glfw_backend || !ImGui_ImplOpenGL3_Init("#version 450 core")) {
        if (glfw_backend) {
            ImGui_ImplGlfw_Shutdown();
        }
        ImGui::DestroyContext();
        glfwDestroyWindow(window_);
        glfwTerminate();
        throw Error("view: Dear ImGui cannot draw with this OpenGL context (libGL.so.1 missing?)");
    }
}

ViewWindow::~ViewWindow() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window_);
    glfwTerminate();
}

bool ViewWindow::should_close() const {
    return glfwWindowShouldClose(window_);
}

void ViewWindow::request_close() {
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
}

void ViewWindow::begin_frame() {
    pressed_keys_.clear();
    glfwPollEvents();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
}

void ViewWindow::render_ui() {
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void ViewWindow::present() {
    glfwSwapBuffers(window_);
}

glm::ivec2 ViewWindow::framebuffer_size() const {
    glm::ivec2 size(0);
    glfwGetFramebufferSize(window_, &size.x, &size.y);
    return size;
}

bool ViewWindow::key_pressed(int glfw_key) const {
    return std::find(pressed_keys_.begin(), pressed_keys_.end(), glfw_key) != pressed_keys_.end();
}

void ViewWindow::record_key(GLFWwindow* window, int key, int, int action, int) {
    if (action == GLFW_PRESS && !ImGui::GetIO().WantCaptureKeyboard) {
        static_cast<ViewWindow*>(glfwGetWindowUserPointer(window))->pressed_keys_.push_back(key);
    }
}

}  // namespace parallax::cli
