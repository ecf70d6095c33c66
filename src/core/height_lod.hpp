// The closed set of height level-of-detail policies (docs/conventions.md, "Level of detail"):
// how each pixel chooses the one mip level of its technique's height fetches, apart from the
// level of shading. An enum plus one table giving every policy its CLI name, GLSL constant
// (shaders/common/types.glsl, HEIGHT_LOD_*) and documentation line, so the CLI, the scene file,
// the shaders and the reports cannot drift apart.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace parallax {

enum class HeightLod { level0, minor, step, major };

struct HeightLodInfo {
    HeightLod id;
    const char* name;         // CLI and scene-file name, e.g. "minor"
    int glsl_constant;        // TechniqueParams::height_lod_policy, e.g. HEIGHT_LOD_MINOR
    const char* description;  // one line
};

// The policy of scenes, of the CLI's --height-lod and of compare's presets: level 0, chosen by
// measurement against the exact, antialiased truth (docs/compare.md, "The height level of
// detail"): POM with 128 layers on `grates` at 15° and 30° has 10-31x lower mean uv error than
// at the footprint's level (`major`), a higher PSNR, the shimmer closest to the truth's, and
// fewer fetches (a blurred field lets the march run deeper).
inline constexpr HeightLod kDefaultHeightLod = HeightLod::level0;

std::span<const HeightLodInfo> all_height_lods();
const HeightLodInfo& height_lod_info(HeightLod policy);
// "level0, minor, step, major" for error and help messages.
std::string height_lod_names();
// Throws parallax::Error "WHERE: expected one of level0, minor, step, major, got 'NAME'" when
// `name` is none of them; `where` names the flag or the file's key.
HeightLod height_lod_from_name(std::string_view name, std::string_view where);

}  // namespace parallax
