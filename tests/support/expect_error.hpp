// The check every file reader's damage test makes: reading throws parallax::Error whose message
// names the file and says what is wrong; and the faults of the baked files' shared frame.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "support/text_file.hpp"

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

// The faults of the frame every baked file shares (src/bake/baked_file.hpp), made from copies
// of the well-formed file `good` written into `dir`: another kind's magic (`not_this_kind`, e.g.
// "is not a cone map file"), a cut end, extra bytes, a flipped payload byte at `payload_byte`,
// and a read expecting the material hash `other_hash`. `read(path, hash)` reads a file of the
// kind, hash nullopt for any material.
template <class Read>
void expect_baked_frame_faults(const std::filesystem::path& dir, const std::filesystem::path& good,
                               const std::string& not_this_kind, std::size_t payload_byte,
                               std::uint64_t other_hash, Read read) {
    const auto expect = [&](const std::filesystem::path& path, const std::string& part,
                            std::optional<std::uint64_t> hash = std::nullopt) {
        expect_file_error([&] { read(path, hash); }, path, part);
    };
    const std::string bytes = read_text(good);
    const auto variant = [&](const std::string& name, const std::string& b) {
        write_text(dir / name, b);
        return dir / name;
    };
    std::string magic = bytes;
    magic[4] = 'X';
    expect(variant("magic", magic), not_this_kind);
    expect(variant("cut", bytes.substr(0, bytes.size() - 4)), "is truncated");
    expect(variant("long", bytes + "x"), "has extra bytes");
    std::string payload = bytes;
    payload[payload_byte] ^= 1;
    expect(variant("payload", payload), "payload checksum");
    expect(good, "was baked from material", other_hash);
}

}  // namespace parallax::testing
