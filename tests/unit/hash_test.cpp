#include "core/hash.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string_view>

#include "core/image.hpp"
#include "core/material.hpp"

namespace parallax {
namespace {

std::uint64_t hash_text(std::string_view text) {
    return fnv1a64(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

// The published FNV-1a 64 test vectors (Fowler, Noll, Vo: "FNV hash" test suite), exact.
TEST(Hash, MatchesTheReferenceVectors) {
    EXPECT_EQ(hash_text(""), 0xcbf29ce484222325ull);
    EXPECT_EQ(hash_text("a"), 0xaf63dc4c8601ec8cull);
    EXPECT_EQ(hash_text("foobar"), 0x85944171f73967e8ull);
}

TEST(Hash, ContinuesOverAConcatenation) {
    const auto* foo = reinterpret_cast<const std::uint8_t*>("foo");
    const auto* bar = reinterpret_cast<const std::uint8_t*>("bar");
    EXPECT_EQ(fnv1a64(bar, 3, fnv1a64(foo, 3)), hash_text("foobar"));
    EXPECT_EQ(fnv1a64_u32(0x64636261u, kFnv1a64OffsetBasis), hash_text("abcd"));  // little-endian
}

// Cache keys and sidecars hold material hashes, so their value is pinned, not only their
// equality: a 2 x 1 RGBA image with samples 0, 0.25, ..., 1.75 (the value computed
// independently, in Python, from the bytes 02000000 01000000 and the samples' IEEE bits).
TEST(Hash, MaterialHashIsPinned) {
    ImageF rgba(2, 1, 4);
    for (std::size_t i = 0; i < rgba.samples.size(); ++i) {
        rgba.samples[i] = 0.25f * float(i);
    }
    EXPECT_EQ(material_hash(rgba), 0x4a22e3959c2baaf4ull);
}

}  // namespace
}  // namespace parallax
