// A material's optional tangent-space normal map (docs/materials.md, "Normal maps"): shading
// takes its normal from it instead of from the heights' gradient, in every technique that shades
// with the detailed normal and in truth alike, so a frame still differs from truth's only where
// the seen uv does. The techniques' searches keep reading the heights.
#pragma once

#include <cstdint>
#include <filesystem>

#include "core/texture.hpp"

namespace parallax {

struct NormalMap {
    Texture2D texture;       // unit normals in RGB, A = 1
    std::uint64_t hash = 0;  // material_hash of its level 0: identifies the content for the GPU
};

// RGB = (n + 1) / 2 of a unit normal in the tangent frame (x along +u, y along +v, z out of the
// surface), read as data (no sRGB decoding): 8/16-bit PNG or EXR (R, G, B). y_down: the green
// channel points along -v (DirectX's convention, Unreal's); otherwise along +v (OpenGL's,
// Blender's, Unity's). Each normal is renormalised; one of length outside [0.5, 2] before that
// (not a normal map's texel: e.g. black) or with z below -0.01 (into the surface, beyond an
// 8-bit code's rounding of 0) is an error naming the file and the pixel. The texture repeats and
// is trilinear with mips, as the material's.
NormalMap load_normal_map(const std::filesystem::path& path, bool y_down);

// The normals of the height field in A of `rgba` (D at the texel centres, the shell
// depth_scale uv units deep) as a normal map's RGB = (n + 1) / 2, green along +v: the central
// differences over one texel either side, wrapped, as shading's height gradient takes them at
// level 0 (shaders/common/height.glsl). `material export` writes them.
ImageF height_normals_rgb(const ImageF& rgba, float depth_scale);

// The map of the flat surface, (0, 0, 1) in one texel: what a scene without a normal map binds,
// so that the samplers are always valid (ShadingInputs::normal_mapped says whether it is read).
NormalMap flat_normal_map();

}  // namespace parallax
