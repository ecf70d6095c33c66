// Writing an output file so that it either appears complete or not at all: the content goes to a
// hidden temporary file in the target's folder, which is then renamed over the target (a rename
// within one file system is atomic on POSIX). An interrupted or failed write never leaves a
// partial output file behind, and never destroys an existing one.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace parallax {

// A fresh temporary name beside `target`: ".name.<random>.tmp.ext", hidden (leading dot),
// unlikely to collide with a concurrent writer (64 random bits), on the same file system as
// `target` (so a rename onto it is atomic) and still ending in the target's extension.
std::filesystem::path temporary_path_for(const std::filesystem::path& target);

// Checks that the target's folder exists (throws parallax::Error naming both otherwise), calls
// `write` with a temporary path in that folder, then renames the temporary over `target`.
// The temporary's name ends in the target's extension, so writers that choose a format by
// extension still work. If `write` or the rename throws, the temporary is removed and the
// exception is passed on.
void write_file_atomically(
    const std::filesystem::path& target,
    const std::function<void(const std::filesystem::path& temporary)>& write);

// write_file_atomically of `text`, checking that every byte reached the file (a full disk
// fails here, rather than leaving an empty or cut file that looks written).
void write_text_atomically(const std::filesystem::path& target, const std::string& text);

}  // namespace parallax
