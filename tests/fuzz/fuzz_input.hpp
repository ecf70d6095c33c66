// What every fuzz target shares: the loaders under test read files, so each input is written to
// one temporary file of this process (replaced for every input, removed at exit), and the
// expected outcome of bad input, a parallax::Error, is not a finding. Anything else is: a crash,
// a sanitizer report, a hang, or any other exception (it escapes to std::terminate, which
// libFuzzer reports as a crash and saves the input).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"

namespace parallax::fuzz {

class InputFile {
  public:
    explicit InputFile(const std::string& name)
        : path_(std::filesystem::temp_directory_path() /
                ("parallax-fuzz-" + std::to_string(::getpid()) + "-" + name)) {}
    ~InputFile() {
        std::error_code ignored;
        std::filesystem::remove(path_, ignored);
    }
    InputFile(const InputFile&) = delete;
    InputFile& operator=(const InputFile&) = delete;

    const std::filesystem::path& write(const std::uint8_t* data, std::size_t size) {
        std::ofstream out(path_, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
        return path_;
    }

  private:
    std::filesystem::path path_;
};

// Runs `load`; a parallax::Error is the loader refusing bad input, as it should.
template <class Load>
void ignoring_errors(Load load) {
    try {
        load();
    } catch (const Error&) {
    }
}

}  // namespace parallax::fuzz
