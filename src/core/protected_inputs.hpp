// The files a command reads, remembered by filesystem identity (device and inode), so that no
// output can replace one of them whichever way it is spelled: another relative path, a symbolic
// link, a hard link, or a path named inside a scene file rather than on the command line.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace parallax {

class ProtectedInputs {
  public:
    // Remembers `path` if it exists now (a missing input cannot be overwritten; reading it
    // fails on its own). Empty paths are ignored, so callers can pass optional flags as they are.
    void add(const std::filesystem::path& path);
    // Remembers every input `other` remembers (a command that reads several scenes).
    void add_all(const ProtectedInputs& other);

    // Throws parallax::Error naming `flag`, `output` and the input when `output` exists and is
    // one of the inputs.
    void check(const std::filesystem::path& output, const std::string& flag) const;

  private:
    struct Input {
        std::filesystem::path path;
        unsigned long long device;
        unsigned long long inode;
    };
    std::vector<Input> inputs_;
};

}  // namespace parallax
