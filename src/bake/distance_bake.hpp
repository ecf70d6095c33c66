// The data kind `distance`: a 3D distance volume over (u, v, height) for sphere tracing
// (Donnelly, "Per-Pixel Displacement Mapping with Distance Functions", GPU Gems 2 ch. 8, 2005),
// baked exactly in linear time (docs/techniques/sphere-trace.md derives all of this).
//
// The solid under the height field is {(u, v, z): z <= h(u, v)}, h the bilinear interpolation
// of the level-0 heights that the techniques' fetches read. The volume holds, per voxel, the
// exact Euclidean distance to a hull of it: the union over the bilinear cells (between four
// texel centres) of the cell's square times [0, the cell's largest corner]. A bilinear patch
// never rises above its largest corner, so the hull contains the solid and a distance to the hull
// is a lower bound on the distance to the surface. Voxels sit at texel centres in (u, v), so the
// nearest point of each cell square is one of its corners; the distance to the hull is then the
// transform of a sampled function (distance_transform.hpp):
//   dist^2(p) = min over texel centres q of |p_uv - q|^2 + (max(0, p_z - H(q)) * depth_scale)^2,
// H(q) the largest height in the 3 x 3 texels around q (the four cells that meet at q), one 2D
// transform per slice, wrapping (tiling) on u and v. Distances are in uv units, with the height
// axis scaled by depth_scale, so voxels are anisotropic: 1 / width by 1 / height by
// depth_scale / (slices - 1).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/texture.hpp"

namespace parallax {

struct DistanceBakeOptions {
    // Voxel layers over the shell's depth, 2 to 256: slice k at height k / (slices - 1).
    int slices = 32;
    // Called after each slice from the bake's threads, one call at a time (under a lock); may be
    // empty.
    std::function<void(double fraction)> progress;
};

// The distances before quantization, for tests and the benchmark.
struct DistanceVolumeFloat {
    int width = 0;   // the material's texels per row
    int height = 0;  // its rows
    int slices = 0;
    float depth_scale = 0.0f;     // uv units of the shell's depth
    std::vector<float> distance;  // uv units, [(k * height + y) * width + x]
};

// The volume as stored (file, textures): distance = code / 255 * max_distance, each code rounded
// down, so a stored distance never exceeds the exact one.
struct DistanceVolume {
    int width = 0;
    int height = 0;
    int slices = 0;
    float depth_scale = 0.0f;
    float max_distance = 0.0f;        // uv units: the largest distance in the volume
    std::vector<std::uint8_t> codes;  // [(k * height + y) * width + x]
};

// The most voxels a volume may have: 2^28 (268 M), which the CPU renderer holds as 4.3 GB (16
// bytes per voxel; the GPU and the file hold one byte). A 4096² material with 16 slices.
inline constexpr std::uint64_t kMaxDistanceVoxels = std::uint64_t(1) << 28;

// H(q): each texel's largest height over its 3 x 3 neighbourhood, wrapped (row-major, level 0).
std::vector<float> hull_heights(const TextureLevel& heights);

// Throws parallax::Error when slices is outside [2, 256], the volume would have more than
// kMaxDistanceVoxels, or depth_scale is negative or not finite.
DistanceVolumeFloat bake_distance_volume_float(const Texture2D& material, float depth_scale,
                                               const DistanceBakeOptions& options);

// Rounds every distance down to its code: code = floor(d / max * 255), lowered further where
// float(code) / 255 * max (the shaders' decode) would still exceed d.
DistanceVolume quantize_distance_volume(const DistanceVolumeFloat& volume);

inline DistanceVolume bake_distance_volume(const Texture2D& material, float depth_scale,
                                           const DistanceBakeOptions& options) {
    return quantize_distance_volume(bake_distance_volume_float(material, depth_scale, options));
}

}  // namespace parallax
