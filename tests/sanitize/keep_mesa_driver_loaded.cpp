// Sanitizer build only (cmake/Sanitizers.cmake compiles this into every program). Mesa unloads
// its driver (swrast_dri.so: llvmpipe for EGL and GLX) when the last display is terminated, and
// with it the globals that still point at 112 bytes of its allocations; LeakSanitizer, scanning
// at exit, then reports them as leaked from an "<unknown module>", a frame no suppression can
// name. Loading the driver once more with RTLD_NODELETE keeps it mapped until exit, so its
// memory stays reachable and nothing of Mesa's is reported, while every leak of ours still is.
#include <dlfcn.h>

namespace {

[[maybe_unused]] const bool pinned =
    dlopen(PARALLAX_MESA_DRIVER, RTLD_LAZY | RTLD_NODELETE) != nullptr;

}  // namespace
