#include "core/height_lod.hpp"

#include "core/error.hpp"
#include "core/shared_types.hpp"

namespace parallax {
namespace {

constexpr HeightLodInfo kHeightLods[] = {
    {HeightLod::level0, "level0", shader::HEIGHT_LOD_LEVEL0,
     "always level 0: the full-resolution field the truth traces"},
    {HeightLod::minor, "minor", shader::HEIGHT_LOD_MINOR,
     "log2 of the minor semi-axis of the pixel's footprint ellipse, in texels"},
    {HeightLod::step, "step", shader::HEIGHT_LOD_STEP,
     "log2 of the search step in texels: no step longer than a texel of the level it reads"},
    {HeightLod::major, "major", shader::HEIGHT_LOD_MAJOR,
     "log2 of the footprint's longer axis (GL's isotropic level): shading's level"},
};

}  // namespace

std::span<const HeightLodInfo> all_height_lods() {
    return kHeightLods;
}

const HeightLodInfo& height_lod_info(HeightLod policy) {
    for (const HeightLodInfo& info : kHeightLods) {
        if (info.id == policy) {
            return info;
        }
    }
    throw Error("internal error: height LOD policy without a table entry");
}

std::string height_lod_names() {
    std::string names;
    for (const HeightLodInfo& info : kHeightLods) {
        names += (names.empty() ? "" : ", ") + std::string(info.name);
    }
    return names;
}

HeightLod height_lod_from_name(std::string_view name, std::string_view where) {
    for (const HeightLodInfo& info : kHeightLods) {
        if (name == info.name) {
            return info.id;
        }
    }
    throw Error(std::string(where) + ": expected one of " + height_lod_names() + ", got '" +
                std::string(name) + "'");
}

}  // namespace parallax
