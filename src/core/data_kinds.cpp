#include "core/data_kinds.hpp"

#include "core/error.hpp"

namespace parallax {
namespace {

constexpr DataKindInfo kDataKinds[] = {
    // id, name, BakedData member, description, file extension, sidecar key, first texture unit
    {DataKind::vdm, "vdm", "vdm",
     "view-dependent displacement table d(u,v,theta,phi,c), factorized (Wang et al. 2003)", ".vdm",
     "vdm_table", 1},
    {DataKind::distance, "distance", "distance",
     "distance volume over (u, v, height), exact to a hull of the bilinear field (Donnelly 2005)",
     ".pxdist", "distance_volume", 4},
    {DataKind::maxmip, "maxmip", "maxmip",
     "max pyramid of the bilinear height field: each cell's corners, then maxima (Tevs 2008)",
     ".pxmaxmip", "max_pyramid", 5},
    {DataKind::cone, "cone", "cone",
     "cone map of the bilinear height field: per cell its largest corner and widest empty cone "
     "(Dummer 2006, robust as in Bán et al. 2024)",
     ".pxcone", "cone_map", 6},
    {DataKind::relaxed_cone, "relaxed-cone", "relaxed_cone",
     "relaxed cone map of the bilinear height field: per cell its largest corner and widest cone "
     "no ray leaves the field in (Policarpo & Oliveira 2007, exact for the bilinear field)",
     ".pxrcone", "relaxed_cone_map", 7},
    {DataKind::horizon, "horizon", "horizon",
     "horizon map: the height field's horizon elevation per texel in K azimuths, for "
     "--shadows horizon with any technique (Max 1988; Sloan & Cohen 2000)",
     ".pxhorizon", "horizon_map", 8},
};
static_assert(std::size(kDataKinds) == kDataKindCount, "one row per DataKind");

}  // namespace

std::span<const DataKindInfo> all_data_kinds() {
    return kDataKinds;
}

const DataKindInfo& data_kind_info(DataKind k) {
    const DataKindInfo& info = kDataKinds[int(k)];
    if (info.id != k) {
        throw Error("internal error: the data-kind table is not in DataKind order");
    }
    return info;
}

std::string data_kind_names() {
    std::string names;
    for (const DataKindInfo& info : kDataKinds) {
        names += (names.empty() ? "" : ", ") + std::string(info.name);
    }
    return names;
}

std::string table_flag(const DataKindInfo& kind) {
    return std::string("--") + kind.name + "-table";
}

DataKind data_kind_from_name(std::string_view name) {
    for (const DataKindInfo& info : kDataKinds) {
        if (name == info.name) {
            return info.id;
        }
    }
    throw Error("unknown data kind '" + std::string(name) +
                "' (expected one of: " + data_kind_names() + ")");
}

}  // namespace parallax
