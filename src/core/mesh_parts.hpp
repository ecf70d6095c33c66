// Coarse meshes of several built-in shapes, for scenes where displaced surfaces meet: a sphere
// sunk into a plane, two crossing cubes (issue 13, item 4; docs/meshes.md, "Several shapes").
// A mesh name is one or more placed shapes joined by '+'; a shape is a built-in's name or a mesh
// file (.obj, .gltf, .glb: core/mesh_import.hpp). A placed shape is SHAPE, SHAPE@X:Y:Z
// (moved by X, Y, Z world units) or SHAPE@X:Y:Z:S (scaled by S about its own origin, then
// moved): "plane+sphere@0:0:0:0.5" is a sphere of radius 0.5 sunk halfway into the plane.
// Colons, not commas, so that a list of meshes (compare --meshes a,b) stays comma-separated.
// Scale is uniform, so every shape keeps its exact frames: curvature / S, uv_scale * S.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/glm_config.hpp"

namespace parallax {

struct MeshPart {
    std::string shape;       // one of mesh_names(), or a mesh file's path
    glm::vec3 offset{0.0f};  // world units, applied after the scale
    float scale = 1.0f;      // uniform, about the shape's origin
};

// Bounds that keep a composite mesh's size and its numbers sane: eight shapes at 64 segments
// are ~70k triangles; offsets and scales keep every vertex within ~10^4 world units.
inline constexpr int kMaxMeshParts = 8;
inline constexpr float kMinPartScale = 0.01f;
inline constexpr float kMaxPartScale = 100.0f;
inline constexpr float kMaxPartOffset = 100.0f;

// The placed shapes of `name`, in order. Throws parallax::Error
// "mesh '<name>': <what is wrong> (<the grammar>)" on an empty part, an unknown shape, a mesh
// file that is not there, a
// placement that is not 3 or 4 colon-separated finite numbers, a scale outside
// [kMinPartScale, kMaxPartScale], an offset beyond kMaxPartOffset, or more than kMaxMeshParts.
std::vector<MeshPart> parse_mesh_parts(std::string_view name);

// "SHAPE[@X:Y:Z[:S]], joined by '+'" with the shape names: the grammar, for help texts.
std::string mesh_name_grammar();

}  // namespace parallax
