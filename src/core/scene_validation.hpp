// The one validation of a scene, whichever way it arrives (CLI flags, a scene JSON file, a
// frame's sidecar, code): the ranges below, finite values, a nonzero light direction and an
// image that fits in memory. docs/reliability.md ("Validation: one check for every scene")
// lists the same ranges. Whether `shadows` has an effect depends on what a command renders
// (truth renders any technique's scene with shadow rays), so the CLI checks it
// (apps/parallax/scene_flags.cpp), not this.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>

namespace parallax {

struct SceneDescription;

// Where a scene's values came from, so that an error names what the user wrote: the scene-file
// key and the file for a value read from one, the flag otherwise (a flag overrides the file).
struct SceneOrigin {
    std::string file;                 // "scene file 's.json'"; empty: no file
    std::set<std::string> file_keys;  // keys read from it and not overridden: "camera.distance"

    // "scene file 's.json': key 'camera.distance'" when `key` came from the file, else `flag`.
    std::string name(const std::string& flag, const std::string& key) const;
};

// Camera distance (eye to target, world units): the meshes are about one unit across and the
// far plane is at 100 (OrbitCamera), so beyond 90 the mesh leaves the frustum; below 0.1 the
// eye is inside the shell of every mesh.
inline constexpr float kMinCameraDistance = 0.1f;
inline constexpr float kMaxCameraDistance = 90.0f;
// Vertical field of view, degrees: 1/tan(fov/2) stays well inside float range.
inline constexpr float kMinFov = 1.0f;
inline constexpr float kMaxFov = 179.0f;
// --uv-tiling: below 1e-3 the per-pixel uv scale (1 / tiling) loses its precision.
inline constexpr float kMinUvTiling = 0.001f;
inline constexpr float kMaxUvTiling = 1000.0f;
// Camera target and light vector coordinates: a light position or direction (normalized; only
// its length must not be 0) squared stays finite in float.
inline constexpr float kMaxCoordinate = 1.0e4f;
// --height-midlevel and --height-scale (core/material.hpp, HeightReading): any remap that keeps
// float precision; load_material then checks that the file's values land in [0, 1].
inline constexpr float kMaxHeightMidlevel = 1.0e4f;
inline constexpr float kMinHeightScale = 1.0e-4f;
inline constexpr float kMaxHeightScale = 1.0e4f;
// Light colour per channel and intensity, so that the radiance (intensity · colour / d²,
// d >= MIN_LIGHT_DISTANCE) stays finite.
inline constexpr float kMaxLightColor = 1000.0f;
inline constexpr float kMaxLightIntensity = 1.0e6f;
// A directional light's angular radius, degrees: a disk up to 60° across (the sun is 0.53°).
inline constexpr float kMaxLightAngularRadius = 30.0f;

// Peak memory of one CPU frame per pixel, render and the PNG + EXR + sidecar writes included:
// measured 84 bytes (peak RSS of `render` at 1024² and 2048², pom and truth, the difference
// over the added pixels) before Frame::part, which adds 4 in the frame and 4 in its EXR write;
// rounded up.
inline constexpr std::uint64_t kFrameBytesPerPixel = 96;

std::uint64_t frame_memory_bytes(int width, int height);
// Memory a frame may take: half of the machine's (physical memory, or the cgroup's
// memory.max where that is lower), leaving the rest to the material, its mip chain, truth's
// micro-mesh and other programs. PARALLAX_MEMORY_BUDGET_MB (MiB) replaces it: for containers
// whose limit the kernel does not report, and for tests.
std::uint64_t frame_memory_budget();
// Throws parallax::Error naming `flag`, the size and the estimate when the frame needs more
// than `budget` bytes.
void check_frame_memory(int width, int height, std::uint64_t budget, const std::string& flag);

// Throws parallax::Error with one line: the flag or scene-file key (`origin`), the bad value
// and the accepted range.
void validate(const SceneDescription& scene, const SceneOrigin& origin = {});

}  // namespace parallax
