#include "gpu/gl_context.hpp"

#include <vector>

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include "core/error.hpp"

namespace parallax {

bool timer_measures_draws(std::string_view renderer) {
    for (const std::string_view software : {"llvmpipe", "softpipe", "swrast"}) {
        if (renderer.find(software) != std::string_view::npos) {
            return false;
        }
    }
    return true;
}

namespace {

// The first EGL device that initialises, as a display; none if EGL cannot enumerate devices.
EGLDisplay first_device_display() {
    if (!epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_device_enumeration") ||
        !epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_device")) {
        return EGL_NO_DISPLAY;
    }
    EGLint count = 0;
    std::vector<EGLDeviceEXT> devices(16);
    if (!eglQueryDevicesEXT(EGLint(devices.size()), devices.data(), &count)) {
        return EGL_NO_DISPLAY;
    }
    for (EGLint i = 0; i < count; ++i) {
        EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        EGLint major = 0;
        EGLint minor = 0;
        if (display != EGL_NO_DISPLAY && eglInitialize(display, &major, &minor)) {
            return display;
        }
    }
    return EGL_NO_DISPLAY;
}

}  // namespace

HeadlessGlContext::HeadlessGlContext() {
    EGLDisplay display = first_device_display();
    if (display == EGL_NO_DISPLAY) {
        throw Error(
            "no EGL device for headless OpenGL (install Mesa's libegl-mesa0 and "
            "libgl1-mesa-dri, or a GPU driver with EGL)");
    }
    display_ = display;
    if (!eglBindAPI(EGL_OPENGL_API)) {
        throw Error("the EGL device does not offer desktop OpenGL");
    }
    // No surface: rendering goes to framebuffer objects (EGL_KHR_surfaceless_context).
    const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    eglChooseConfig(display, config_attributes, &config, 1, &configs);
    const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                         4,
                                         EGL_CONTEXT_MINOR_VERSION,
                                         5,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                         EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                         EGL_NONE};
    EGLContext context = eglCreateContext(display, configs > 0 ? config : EGL_NO_CONFIG_KHR,
                                          EGL_NO_CONTEXT, context_attributes);
    if (context == EGL_NO_CONTEXT) {
        eglTerminate(display);
        throw Error("the EGL device gives no OpenGL 4.5 core context");
    }
    context_ = context;
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        eglDestroyContext(display, context);
        eglTerminate(display);
        throw Error("cannot make the headless OpenGL context current (EGL error " +
                    std::to_string(eglGetError()) + ")");
    }
    renderer_ = std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + ", " +
                reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

HeadlessGlContext::~HeadlessGlContext() {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
}

}  // namespace parallax
