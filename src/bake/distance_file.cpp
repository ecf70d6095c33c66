// The byte layout is docs/techniques/sphere-trace.md's "File format" table.
#include "bake/distance_file.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "bake/bake_cache.hpp"
#include "bake/file_bytes.hpp"
#include "core/atomic_file.hpp"
#include "core/data_kinds.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"

namespace parallax {
namespace {

using file_bytes::Reader;
using file_bytes::Writer;

constexpr char kMagic[8] = {'P', 'L', 'X', 'D', 'I', 'S', 'T', '\n'};
// magic 8, version 4, width, height, slices 12, depth scale, max distance 8, material hash 8,
// payload checksum 8, header checksum 8.
constexpr std::size_t kHeaderBytes = 56;
constexpr int kMaxSide = 16384;

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
    throw Error("distance volume file '" + path.string() + "' " + what);
}

std::uint64_t voxel_count(int width, int height, int slices) {
    return std::uint64_t(width) * std::uint64_t(height) * std::uint64_t(slices);
}

}  // namespace

void write_distance_file(const std::filesystem::path& path, const DistanceVolume& volume,
                         std::uint64_t material_hash, bool overwrite) {
    std::error_code error;
    if (!overwrite && std::filesystem::exists(path, error)) {
        fail(path, "already exists; not overwriting it");
    }
    if (volume.codes.size() != voxel_count(volume.width, volume.height, volume.slices)) {
        throw Error("cannot write distance volume file '" + path.string() +
                    "': the volume's codes do not match its shape");
    }
    Writer header;
    for (char c : kMagic) {
        header.u8(std::uint8_t(c));
    }
    header.u32(kDistanceFormatVersion);
    header.i32(volume.width);
    header.i32(volume.height);
    header.i32(volume.slices);
    header.f32(volume.depth_scale);
    header.f32(volume.max_distance);
    header.u64(material_hash);
    header.u64(fnv1a64(volume.codes.data(), volume.codes.size()));
    header.u64(fnv1a64(header.bytes.data(), header.bytes.size()));

    write_file_atomically(path, [&](const std::filesystem::path& temporary) {
        std::ofstream out(temporary, std::ios::binary);
        out.write(reinterpret_cast<const char*>(header.bytes.data()),
                  std::streamsize(header.bytes.size()));
        out.write(reinterpret_cast<const char*>(volume.codes.data()),
                  std::streamsize(volume.codes.size()));
        out.close();
        if (!out) {
            throw Error("cannot write distance volume file '" + path.string() + "' (writing '" +
                        temporary.string() + "' failed)");
        }
    });
}

DistanceFile read_distance_file(const std::filesystem::path& path,
                                std::optional<std::uint64_t> expected_material_hash) {
    std::error_code error;
    const std::uint64_t file_bytes = std::filesystem::file_size(path, error);
    if (error) {
        throw Error("cannot read distance volume file '" + path.string() + "': " + error.message());
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw Error("cannot open distance volume file '" + path.string() + "'");
    }
    std::vector<std::uint8_t> head(kHeaderBytes);
    in.read(reinterpret_cast<char*>(head.data()), std::streamsize(head.size()));
    head.resize(std::size_t(in.gcount()));
    if (head.empty() ||
        std::memcmp(head.data(), kMagic, std::min<std::size_t>(head.size(), 8)) != 0) {
        fail(path, "is not a distance volume file (it does not start with \"PLXDIST\\n\")");
    }
    if (head.size() < 12) {
        fail(path, fmt::format("is truncated: expected at least {} bytes, found {}", kHeaderBytes,
                               file_bytes));
    }
    Reader reader(head.data() + 8, head.size() - 8);
    const std::uint32_t version = reader.u32();
    if (version != kDistanceFormatVersion) {
        fail(path, fmt::format("has format version {}, this build reads {} (bake it again with "
                               "`parallax bake distance`)",
                               version, kDistanceFormatVersion));
    }
    if (head.size() < kHeaderBytes) {
        fail(path, fmt::format("is truncated: expected at least {} bytes, found {}", kHeaderBytes,
                               file_bytes));
    }
    DistanceFile file;
    DistanceVolume& v = file.volume;
    v.width = reader.i32();
    v.height = reader.i32();
    v.slices = reader.i32();
    v.depth_scale = reader.f32();
    v.max_distance = reader.f32();
    file.material_hash = reader.u64();
    const std::uint64_t payload_checksum = reader.u64();
    const std::uint64_t header_checksum = reader.u64();
    if (header_checksum != fnv1a64(head.data(), kHeaderBytes - 8)) {
        fail(path, "is damaged: header checksum mismatch");
    }
    if (v.width < 1 || v.height < 1 || v.width > kMaxSide || v.height > kMaxSide || v.slices < 2 ||
        v.slices > 256 || !(v.depth_scale >= 0.0f) || !std::isfinite(v.depth_scale) ||
        !(v.max_distance > 0.0f) || !std::isfinite(v.max_distance)) {
        fail(path,
             fmt::format("has an invalid header: {} x {} x {} voxels, depth scale {:g}, "
                         "max distance {:g} (expected sides 1 to {}, 2 to 256 slices, "
                         "finite scales, a positive max distance)",
                         v.width, v.height, v.slices, v.depth_scale, v.max_distance, kMaxSide));
    }
    if (voxel_count(v.width, v.height, v.slices) > kMaxDistanceVoxels) {
        fail(path, fmt::format("has {} x {} x {} voxels, more than this build reads ({} M)",
                               v.width, v.height, v.slices, kMaxDistanceVoxels >> 20));
    }
    if (expected_material_hash && *expected_material_hash != file.material_hash) {
        fail(path, fmt::format("was baked from material {:016x}, the scene's material is {:016x}",
                               file.material_hash, *expected_material_hash));
    }
    const std::uint64_t expected = kHeaderBytes + voxel_count(v.width, v.height, v.slices);
    if (file_bytes != expected) {
        fail(path, fmt::format("{}: expected {} bytes for {} x {} x {} voxels, found {}",
                               file_bytes < expected ? "is truncated" : "has extra bytes", expected,
                               v.width, v.height, v.slices, file_bytes));
    }
    v.codes.resize(std::size_t(expected - kHeaderBytes));
    in.read(reinterpret_cast<char*>(v.codes.data()), std::streamsize(v.codes.size()));
    if (std::uint64_t(in.gcount()) != v.codes.size()) {
        fail(path, "could not be read to its end");
    }
    if (fnv1a64(v.codes.data(), v.codes.size()) != payload_checksum) {
        fail(path, "is damaged: payload checksum mismatch");
    }
    return file;
}

std::filesystem::path distance_cache_path(std::uint64_t material_hash, int width, int height,
                                          float depth_scale, int slices) {
    // Everything that changes the file's bytes, and the format version, so an upgraded build
    // bakes afresh.
    Writer key;
    key.u32(kDistanceFormatVersion);
    key.u64(material_hash);
    key.i32(width);
    key.i32(height);
    key.f32(depth_scale);
    key.i32(slices);
    return bake_cache_file(data_kind_info(DataKind::distance),
                           fnv1a64(key.bytes.data(), key.bytes.size()));
}

}  // namespace parallax
