// Fuzzes the readers of the baked-data files that share baked_file.cpp's frame: the distance
// volume file, the max pyramid file and both cone map files (their headers' fields, sizes and
// payload decoding). The first 8 bytes pick the reader by magic. As for the VDM target, both
// checksums are rewritten to match the bytes before the input is written (offsets: the last 16
// bytes of each header, docs/techniques/sphere-trace.md, maxmip.md and cone.md, "File format"),
// since almost every mutation would otherwise stop at a checksum; the mismatch paths are covered
// by tests/bake/.
#include <cstring>
#include <vector>

#include "bake/cone_map_file.hpp"
#include "bake/distance_file.hpp"
#include "bake/max_pyramid_file.hpp"
#include "core/hash.hpp"
#include "fuzz_input.hpp"

namespace {

constexpr std::size_t kDistanceHeaderBytes = 56;
constexpr std::size_t kPyramidHeaderBytes = 44;
constexpr std::size_t kConeHeaderBytes = 44;

void put_u64(std::vector<std::uint8_t>& bytes, std::size_t offset, std::uint64_t value) {
    for (int i = 0; i < 8; ++i) {
        bytes[offset + std::size_t(i)] = std::uint8_t(value >> (8 * i));
    }
}

// The payload checksum sits 16 bytes before the header's end, the header's own in its last 8.
void fix_checksums(std::vector<std::uint8_t>& bytes, std::size_t header_bytes) {
    if (bytes.size() < header_bytes) {
        return;
    }
    put_u64(bytes, header_bytes - 16,
            parallax::fnv1a64(bytes.data() + header_bytes, bytes.size() - header_bytes));
    put_u64(bytes, header_bytes - 8, parallax::fnv1a64(bytes.data(), header_bytes - 8));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static parallax::fuzz::InputFile file("baked.bin");
    std::vector<std::uint8_t> bytes(data, data + size);
    const bool pyramid = size >= 8 && std::memcmp(data, "PLXMMIP\n", 8) == 0;
    const bool cone = size >= 8 && std::memcmp(data, "PLXCONE\n", 8) == 0;
    const bool relaxed_cone = size >= 8 && std::memcmp(data, "PLXRCON\n", 8) == 0;
    fix_checksums(bytes, pyramid                ? kPyramidHeaderBytes
                         : cone || relaxed_cone ? kConeHeaderBytes
                                                : kDistanceHeaderBytes);
    const std::filesystem::path& path = file.write(bytes.data(), bytes.size());
    parallax::fuzz::ignoring_errors([&] {
        if (pyramid) {
            parallax::read_max_pyramid_file(path);
        } else if (cone) {
            parallax::read_cone_map_file(path);
        } else if (relaxed_cone) {
            parallax::read_cone_map_file(path, std::nullopt, parallax::DataKind::relaxed_cone);
        } else {
            parallax::read_distance_file(path);
        }
    });
    return 0;
}
