#include "core/atomic_file.hpp"

#include <random>
#include <system_error>

#include <fmt/format.h>

#include "core/error.hpp"

namespace parallax {
namespace {

// ".name.<random>.tmp.ext": hidden (leading dot), unlikely to collide with a concurrent writer
// (64 random bits), and still ending in the target's extension.
std::filesystem::path temporary_path_for(const std::filesystem::path& target) {
    std::random_device device;
    std::uniform_int_distribution<unsigned long long> bits;
    const unsigned long long random = (bits(device) << 32) ^ bits(device);
    return target.parent_path() / fmt::format(".{}.{:016x}.tmp{}", target.stem().string(), random,
                                              target.extension().string());
}

}  // namespace

void write_file_atomically(
    const std::filesystem::path& target,
    const std::function<void(const std::filesystem::path& temporary)>& write) {
    const std::filesystem::path folder =
        target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path();
    std::error_code error;
    if (!std::filesystem::is_directory(folder, error)) {
        throw Error("output folder '" + folder.string() + "' does not exist (for output file '" +
                    target.string() + "')");
    }
    const std::filesystem::path temporary = temporary_path_for(target);
    try {
        write(temporary);
        std::filesystem::rename(temporary, target, error);
        if (error) {
            throw Error("cannot write output file '" + target.string() + "': " + error.message());
        }
    } catch (...) {
        std::filesystem::remove(temporary, error);
        throw;
    }
}

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
    std::error_code error;
    const bool same = std::filesystem::equivalent(a, b, error);
    return !error && same;
}

}  // namespace parallax
