// Fuzzes the VDM table file reader (src/bake/vdm_file): header, layout and rank checks, the
// payload's size and decoding. Almost every mutation would fail one of the file's two checksums
// and stop there, so before writing the input this target rewrites both checksums to match its
// bytes (the offsets are docs/techniques/vdm_compression.md's "File format"); the mismatch
// paths themselves are covered by tests/bake/vdm_file_test.cpp.
#include <vector>

#include "bake/file_bytes.hpp"
#include "bake/vdm_file.hpp"
#include "core/hash.hpp"
#include "fuzz_input.hpp"

namespace {

constexpr std::size_t kRankOffset = 40;
constexpr std::size_t kQuantizationOffset = 48;
constexpr std::size_t kPayloadChecksumOffset = 72;
constexpr std::size_t kFixedHeaderBytes = 80;

std::uint32_t u32_at(const std::vector<std::uint8_t>& bytes, std::size_t offset) {
    parallax::file_bytes::Reader reader(bytes.data() + offset, 4);
    return reader.u32();
}

void put_u64(std::vector<std::uint8_t>& bytes, std::size_t offset, std::uint64_t value) {
    for (int i = 0; i < 8; ++i) {
        bytes[offset + std::size_t(i)] = std::uint8_t(value >> (8 * i));
    }
}

// Makes both checksums right for the bytes as they are, where the header is complete.
void fix_checksums(std::vector<std::uint8_t>& bytes) {
    if (bytes.size() < kFixedHeaderBytes + 8) {
        return;
    }
    const std::uint64_t ranks =
        std::uint64_t(u32_at(bytes, kRankOffset)) + u32_at(bytes, kRankOffset + 4);
    const bool unorm8 = u32_at(bytes, kQuantizationOffset) == 1;
    const std::uint64_t header_bytes = kFixedHeaderBytes + (unorm8 ? 16 * ranks : 0) + 8;
    if (bytes.size() < header_bytes) {
        return;
    }
    const auto payload = std::size_t(header_bytes);
    put_u64(bytes, kPayloadChecksumOffset,
            parallax::fnv1a64(bytes.data() + payload, bytes.size() - payload));
    put_u64(bytes, payload - 8, parallax::fnv1a64(bytes.data(), payload - 8));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static parallax::fuzz::InputFile file("table.vdm");
    std::vector<std::uint8_t> bytes(data, data + size);
    fix_checksums(bytes);
    const std::filesystem::path& path = file.write(bytes.data(), bytes.size());
    parallax::fuzz::ignoring_errors([&] { parallax::read_vdm_file(path); });
    return 0;
}
