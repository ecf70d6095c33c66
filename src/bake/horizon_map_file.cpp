// The byte layout is docs/techniques/horizon.md's "File format" table.
#include "bake/horizon_map_file.hpp"

#include <fmt/format.h>

#include "bake/bake_cache.hpp"
#include "bake/baked_file.hpp"
#include "core/hash.hpp"
#include "core/shared_types.hpp"

namespace parallax {
namespace {

// magic 8, version 4, width, height 8, material hash 8, azimuths 4, payload checksum 8, header
// checksum 8.
constexpr BakedFileFormat kFormat = {"PLXHRZN\n", "horizon map file", kHorizonMapFormatVersion, 48,
                                     "parallax bake horizon"};

}  // namespace

void write_horizon_map_file(const std::filesystem::path& path, const HorizonMap& map,
                            std::uint64_t material_hash, bool overwrite) {
    file_bytes::Writer fields = material_fields({map.width, map.height, material_hash});
    fields.u32(std::uint32_t(map.azimuths));
    write_baked_file(kFormat, path, fields, map.codes, overwrite);
}

HorizonMapFile read_horizon_map_file(const std::filesystem::path& path,
                                     std::optional<std::uint64_t> expected_material_hash) {
    OpenedBakedFile opened = open_baked_file(kFormat, path);
    const MaterialFields fields =
        read_material_fields(kFormat, path, opened, kHorizonMapSide, expected_material_hash);
    file_bytes::Reader reader = opened.fields();
    reader.i32();  // width, height and hash: read above
    reader.i32();
    reader.u64();
    const std::uint32_t azimuths = reader.u32();
    if (azimuths < 4 || azimuths % 4 != 0 || azimuths > shader::MAX_HORIZON_AZIMUTHS) {
        fail_baked_file(kFormat, path,
                        fmt::format("has an invalid header: {} azimuths (expected a multiple of 4 "
                                    "in [4, {}])",
                                    azimuths, shader::MAX_HORIZON_AZIMUTHS));
    }
    HorizonMapFile file;
    HorizonMap& map = file.map;
    map.width = fields.width;
    map.height = fields.height;
    map.azimuths = int(azimuths);
    file.material_hash = fields.material_hash;
    const std::uint64_t bytes = std::uint64_t(map.width) * std::uint64_t(map.height) * azimuths;
    map.codes = read_baked_payload(
        kFormat, path, opened, bytes,
        fmt::format("a {} x {} material's {} azimuths", map.width, map.height, azimuths));
    return file;
}

std::filesystem::path horizon_map_cache_path(std::uint64_t material_hash, int width, int height,
                                             int azimuths) {
    file_bytes::Writer key;
    key.u32(kHorizonMapFormatVersion);
    key.u64(material_hash);
    key.i32(width);
    key.i32(height);
    key.i32(azimuths);
    return bake_cache_file(data_kind_info(DataKind::horizon),
                           fnv1a64(key.bytes.data(), key.bytes.size()));
}

}  // namespace parallax
