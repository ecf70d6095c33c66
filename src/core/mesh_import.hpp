// Your own meshes (issue 14, item 1; docs/meshes.md, "Your own meshes"): Wavefront OBJ through
// tinyobjloader, glTF 2.0 (.gltf, .glb) through tinygltf, both Debian packages. Positions, uvs
// (required: a displacement needs them), normals and, from glTF, tangents are read; what the
// file leaves out and the texel scale and curvature are estimated (core/mesh_frames.hpp). A mesh
// file is a shape in a mesh name, so it can be placed and joined: "plane+rock.obj@0:0.2:0".
#pragma once

#include <filesystem>
#include <string_view>

#include "core/mesh.hpp"

namespace parallax {

// The file is a mesh by its extension: .obj, .gltf or .glb, any case.
bool is_mesh_file(std::string_view name);

// Every triangle of the file (OBJ: all its objects and groups, polygons triangulated as fans;
// glTF: every triangle primitive of every node of the default scene, or of every mesh when it
// has no scene, in world space through the nodes' transforms), vertices merged where they share
// position, uv and normal. Throws parallax::Error naming the file: unreadable or malformed, no
// triangles, no texture coordinates, a non-finite number, a glTF primitive that is not
// triangles or whose attributes are not floats.
Mesh import_mesh(const std::filesystem::path& path);

}  // namespace parallax
