// The kinds of baked data techniques read (DESIGN.md, "Baked data: one table of data kinds"):
// one row each, naming its member of the shared BakedData struct (shaders/data/baked_data.glsl),
// its texture units, its file and its place in the frame's sidecar. Renderers bind a kind's
// textures from its row, so they never branch on a technique or a kind; the bakers, their files
// and the cache are src/bake/'s (bakers.cpp, one row per kind there too).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace parallax {

enum class DataKind {
    vdm,       // view-dependent displacement table d(u, v, θ, φ, c): src/bake/vdm_*.cpp
    distance,  // distance volume over (u, v, height) for sphere tracing: src/bake/distance_*.cpp
    maxmip,    // max pyramid of the bilinear height field: src/bake/max_pyramid*.cpp
    cone,  // per bilinear cell, its largest corner and widest empty cone: src/bake/cone_map*.cpp
    relaxed_cone,  // the same with relaxed cones: src/bake/relaxed_cone_map.cpp, cone_map_*.cpp
    horizon,       // horizon elevation per texel in K azimuths, for --shadows horizon with any
                   // technique (not a technique's own): src/bake/horizon_map*.cpp
};
inline constexpr int kDataKindCount = 6;

// The kinds a technique reads, one bit per DataKind.
using DataKinds = std::uint32_t;
constexpr DataKinds data_kind_bit(DataKind k) {
    return DataKinds(1) << int(k);
}

struct DataKindInfo {
    DataKind id;
    const char* name;            // CLI name: `parallax bake <name>`, `--<name>-table`, e.g. "vdm"
    const char* glsl_member;     // its member of BakedData, e.g. "vdm" (u_baked.vdm on the GPU)
    const char* description;     // one line, for help texts
    const char* file_extension;  // of its table files, e.g. ".vdm"
    const char* sidecar_key;     // the frame sidecar's technique.<key> that identifies the table
    // Its textures take units [first, first + slot count); the material has unit 0, its normal
    // map 9, and 13 to 15 are the GPU renderer's parking units (park_baked_samplers).
    int first_texture_unit;
};

std::span<const DataKindInfo> all_data_kinds();
const DataKindInfo& data_kind_info(DataKind k);
// Throws parallax::Error listing the valid names when `name` is none of them.
DataKind data_kind_from_name(std::string_view name);
// "vdm, ..." for error and help messages.
std::string data_kind_names();
// "--vdm-table": the flag that names a table file of the kind (render, view, compare).
std::string table_flag(const DataKindInfo& kind);

}  // namespace parallax
