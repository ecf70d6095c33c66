// The check every file reader's damage test makes: reading throws parallax::Error whose message
// names the file and says what is wrong.
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace parallax::testing {

// read() must throw parallax::Error naming `path` (quoted) and containing `part`.
template <class Read>
void expect_file_error(Read read, const std::filesystem::path& path, const std::string& part) {
    try {
        read();
        ADD_FAILURE() << "no error reading " << path << " (expected '" << part << "')";
    } catch (const Error& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("'" + path.string() + "'"), std::string::npos) << message;
        EXPECT_NE(message.find(part), std::string::npos) << message;
    }
}

}  // namespace parallax::testing
