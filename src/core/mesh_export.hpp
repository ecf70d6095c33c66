// A mesh as a Wavefront OBJ file (`parallax mesh export`), so a user has sample mesh files to
// start from, other tools can read the built-in shapes, and the README's examples run as
// written. core/mesh_import.hpp reads it back with the same positions, normals and uvs.
#pragma once

#include <string>

#include "core/mesh.hpp"

namespace parallax {

// "v", "vt" and "vn" per vertex (9 significant digits: every float reads back exactly), then
// one "f v/vt/vn" triangle per mesh triangle, counter-clockwise from outside. The tangent
// frames and curvatures are not in OBJ: an importer estimates them (core/mesh_frames.hpp).
std::string mesh_to_obj(const Mesh& mesh);

}  // namespace parallax
