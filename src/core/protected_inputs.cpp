#include "core/protected_inputs.hpp"

#include <sys/stat.h>

#include "core/error.hpp"

namespace parallax {

void ProtectedInputs::add(const std::filesystem::path& path) {
    struct stat info {};
    if (!path.empty() && ::stat(path.c_str(), &info) == 0) {
        inputs_.push_back({path, info.st_dev, info.st_ino});
    }
}

void ProtectedInputs::add_all(const ProtectedInputs& other) {
    inputs_.insert(inputs_.end(), other.inputs_.begin(), other.inputs_.end());
}

void ProtectedInputs::check(const std::filesystem::path& output, const std::string& flag) const {
    struct stat info {};
    if (::stat(output.c_str(), &info) != 0) {
        return;  // nothing there yet, so nothing of ours can be replaced
    }
    for (const Input& input : inputs_) {
        if (input.device == info.st_dev && input.inode == info.st_ino) {
            throw Error(flag + ": '" + output.string() + "' is the input file '" +
                        input.path.string() + "'; parallax never overwrites its inputs");
        }
    }
}

}  // namespace parallax
