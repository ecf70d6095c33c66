// Closing the displaced shell where faces meet at a crease (docs/truth.md, "Creases").
//
// At a crease (the cube's edges, the cylinder's rims, a sphere pole's fan) the mesh has one
// vertex per face with that face's normal and uv, so each face's displaced edge lies below the
// shared coarse edge along its own normal, at its own height: the two displaced edges part and
// the shell is open between them. A wall closes it: the strip of triangles between the two
// displaced edges (zipped by their parameter along the edge, so the counts may differ), and,
// where three or more faces meet at a corner, a fan over their displaced corners. Walls reuse
// the faces' micro-vertices, so they meet the faces without cracks.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace parallax {

struct MicroMesh;

// The micro-vertices along each edge of one base triangle, in order: edge e runs from the
// base triangle's corner e to corner (e + 1) % 3, both ends included.
using BaseEdgeVertices = std::array<std::vector<std::uint32_t>, 3>;

// Appends the wall and corner triangles to m.indices and their owners to m.wall_owners, for
// every pair of base edges that share both end positions but not both base vertices, unless
// their displaced edges coincide (a uv seam of a tiling texture). `edges` has one entry per
// base triangle.
void add_crease_walls(MicroMesh& m, const std::vector<BaseEdgeVertices>& edges);

}  // namespace parallax
