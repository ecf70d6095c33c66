// FNV-1a 64 (Fowler, Noll, Vo), the project's one content hash: material hashes, the VDM cache
// key and the VDM file's checksums. Not cryptographic; chosen because it is a few lines, fast
// enough for the materials' megabytes, and defined on bytes, so a value written into a file
// name or a sidecar is the same on every host. Cache keys and fingerprints depend on these exact
// values: tests/unit/hash_test.cpp pins them.
#pragma once

#include <cstddef>
#include <cstdint>

namespace parallax {

inline constexpr std::uint64_t kFnv1a64OffsetBasis = 14695981039346656037ull;
inline constexpr std::uint64_t kFnv1a64Prime = 1099511628211ull;

// `size` bytes hashed onto `hash` (the offset basis: a fresh hash; a previous result: the
// hash of the concatenation).
inline std::uint64_t fnv1a64(const std::uint8_t* data, std::size_t size,
                             std::uint64_t hash = kFnv1a64OffsetBasis) {
    for (std::size_t i = 0; i < size; ++i) {
        hash = (hash ^ data[i]) * kFnv1a64Prime;
    }
    return hash;
}

// The 4 little-endian bytes of `word` hashed onto `hash`: explicit shifts, so the value does not
// depend on the host's byte order.
inline std::uint64_t fnv1a64_u32(std::uint32_t word, std::uint64_t hash) {
    const std::uint8_t bytes[4] = {std::uint8_t(word), std::uint8_t(word >> 8),
                                   std::uint8_t(word >> 16), std::uint8_t(word >> 24)};
    return fnv1a64(bytes, 4, hash);
}

}  // namespace parallax
