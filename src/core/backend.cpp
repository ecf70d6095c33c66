#include "core/backend.hpp"

#include <string>

#include "core/error.hpp"

namespace parallax {

const char* backend_name(Backend backend) {
    return backend == Backend::gpu ? "gpu" : "cpu";
}

Backend parse_backend(std::string_view text) {
    if (text == "cpu") {
        return Backend::cpu;
    }
    if (text == "gpu") {
        return Backend::gpu;
    }
    throw Error("--backend: expected cpu or gpu, got '" + std::string(text) + "'");
}

}  // namespace parallax
