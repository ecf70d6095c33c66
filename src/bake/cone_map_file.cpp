// The byte layout is docs/techniques/cone.md's "File format" table.
#include "bake/cone_map_file.hpp"

#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "bake/bake_cache.hpp"
#include "bake/baked_file.hpp"
#include "core/error.hpp"

namespace parallax {
namespace {

// magic 8, version 4, width, height 8, material hash 8, payload checksum 8, header checksum 8.
constexpr BakedFileFormat kConeFormat = {"PLXCONE\n", "cone map file", kConeMapFormatVersion, 44,
                                         "parallax bake cone"};
constexpr BakedFileFormat kRelaxedFormat = {
    "PLXRCON\n", "relaxed cone map file", kConeMapFormatVersion, 44, "parallax bake relaxed-cone"};

const BakedFileFormat& format_of(DataKind kind) {
    if (kind == DataKind::cone) {
        return kConeFormat;
    }
    if (kind == DataKind::relaxed_cone) {
        return kRelaxedFormat;
    }
    throw Error("internal error: a cone map file is of kind cone or relaxed-cone");
}

}  // namespace

void write_cone_map_file(const std::filesystem::path& path, const ConeMap& map,
                         std::uint64_t material_hash, bool overwrite, DataKind kind) {
    const BakedFileFormat& format = format_of(kind);
    file_bytes::Writer payload;
    payload.bytes.reserve(kConeCellFileBytes * map.cells.size());
    for (const ConeCell& cell : map.cells) {
        payload.f32(cell.apex);
        for (int q = 0; q < 4; ++q) {
            payload.f32(cell.ratios[q]);
        }
    }
    write_baked_file(format, path, material_fields({map.width, map.height, material_hash}),
                     payload.bytes, overwrite);
}

ConeMapFile read_cone_map_file(const std::filesystem::path& path,
                               std::optional<std::uint64_t> expected_material_hash, DataKind kind) {
    const BakedFileFormat& format = format_of(kind);
    OpenedBakedFile opened = open_baked_file(format, path);
    const MaterialFields fields =
        read_material_fields(format, path, opened, kMaxPyramidSide, expected_material_hash);
    ConeMapFile file;
    ConeMap& map = file.map;
    map.width = fields.width;
    map.height = fields.height;
    file.material_hash = fields.material_hash;
    const std::size_t cells = std::size_t(map.width) * std::size_t(map.height);
    const std::vector<std::uint8_t> bytes =
        read_baked_payload(format, path, opened, kConeCellFileBytes * std::uint64_t(cells),
                           fmt::format("a {} x {} material's cones", map.width, map.height));
    file_bytes::Reader values(bytes.data(), bytes.size());
    map.cells.resize(cells);
    for (ConeCell& cell : map.cells) {
        cell.apex = values.f32();
        bool valid = std::isfinite(cell.apex);
        for (int q = 0; q < 4; ++q) {
            cell.ratios[q] = values.f32();
            valid = valid && std::isfinite(cell.ratios[q]) && cell.ratios[q] >= 0.0f;
        }
        if (!valid) {
            fail_baked_file(format, path,
                            "has a value that is not finite or a negative cone ratio (the file is "
                            "damaged)");
        }
    }
    return file;
}

std::filesystem::path cone_map_cache_path(std::uint64_t material_hash, int width, int height,
                                          DataKind kind) {
    static_cast<void>(format_of(kind));  // refuses a kind that is not a cone map's
    return material_only_cache_file(kind, kConeMapFormatVersion, material_hash, width, height);
}

}  // namespace parallax
