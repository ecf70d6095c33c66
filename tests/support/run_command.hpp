// Runs a shell command for a test, capturing its exit status and its stdout and stderr together
// (glslangValidator on the shared GLSL and on exported shaders).
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace parallax::testing {

struct ProcessResult {
    int exit_code = -1;
    std::string output;
};

inline ProcessResult run_command(const std::string& command) {
    ProcessResult r;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (pipe == nullptr) {
        r.output = "popen failed for: " + command;
        return r;
    }
    char buffer[4096];
    while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) {
        r.output += buffer;
    }
    const int status = pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

}  // namespace parallax::testing
