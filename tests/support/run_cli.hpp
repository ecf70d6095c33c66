// Runs the built `parallax` CLI (PARALLAX_CLI, set by tests/CMakeLists.txt) with arguments,
// capturing its exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>
#include <cstdlib>
#include <fstream>
#include <string>

#include "support/temp_dir.hpp"
#include "support/text_file.hpp"

namespace parallax::testing {

struct CliResult {
    int exit_code = -1;
    std::string out;
    std::string err;
};

// `arguments` is pasted into a shell command line: quote anything with spaces.
inline CliResult run_cli(const std::string& arguments) {
    TempDir capture;
    const std::string command = std::string(PARALLAX_CLI) + " " + arguments + " >" +
                                (capture / "out").string() + " 2>" + (capture / "err").string() +
                                " </dev/null";
    const int status = std::system(command.c_str());
    CliResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_text(capture / "out");
    r.err = read_text(capture / "err");
    return r;
}

}  // namespace parallax::testing
