// Writing an output file so that it either appears complete or not at all: the content goes to a
// hidden temporary file in the target's folder, which is then renamed over the target (a rename
// within one file system is atomic on POSIX). An interrupted or failed write never leaves a
// partial output file behind, and never destroys an existing one.
#pragma once

#include <filesystem>
#include <functional>

namespace parallax {

// Checks that the target's folder exists (throws parallax::Error naming both otherwise), calls
// `write` with a temporary path in that folder, then renames the temporary over `target`.
// The temporary's name ends in the target's extension, so writers that choose a format by
// extension still work. If `write` or the rename throws, the temporary is removed and the
// exception is passed on.
void write_file_atomically(
    const std::filesystem::path& target,
    const std::function<void(const std::filesystem::path& temporary)>& write);

// True when both paths exist and name the same file (after links), e.g. an output that would
// overwrite an input. Never throws: an unreadable or missing path is "not the same".
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace parallax
