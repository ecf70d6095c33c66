#include "core/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <random>
#include <system_error>

#include <fmt/format.h>

#include "core/error.hpp"

namespace parallax {

std::filesystem::path temporary_path_for(const std::filesystem::path& target) {
    std::random_device device;
    std::uniform_int_distribution<unsigned long long> bits;
    const unsigned long long random = (bits(device) << 32) ^ bits(device);
    return target.parent_path() / fmt::format(".{}.{:016x}.tmp{}", target.stem().string(), random,
                                              target.extension().string());
}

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

void write_text_atomically(const std::filesystem::path& target, const std::string& text) {
    write_file_atomically(target, [&](const std::filesystem::path& temporary) {
        std::ofstream out(temporary, std::ios::binary);
        out << text;
        out.close();  // flushes: a full disk shows here
        if (!out) {
            throw Error("cannot write output file '" + target.string() +
                        "': " + std::strerror(errno));
        }
    });
}

}  // namespace parallax
