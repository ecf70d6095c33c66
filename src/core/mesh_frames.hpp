// The per-vertex data a built-in shape has analytically (core/mesh.hpp, Vertex), estimated for
// an imported mesh from its triangles (docs/meshes.md, "Your own meshes"): normals where the file
// has none, tangent frames where it has none, the texel scale, and the principal curvatures with
// their directions (what the curved shell and vdm read).
#pragma once

#include "core/mesh.hpp"

namespace parallax {

struct ImportedAttributes {
    bool normals = false;   // the file gave a normal per vertex
    bool tangents = false;  // the file gave a tangent and bitangent sign per vertex (glTF)
};

// Fills in what `given` says the file left out, then uv_scale, k1, k2 and principal_dir1 of
// every vertex. Positions, uvs and triangles must be set.
//
// - Normals: the angle-weighted sum of the face normals of every triangle at the vertex's
//   position (Thürmer & Wüthrich 1998), so a uv seam's copies get one normal.
// - Tangents: MikkTSpace's per-triangle tangent and bitangent from the uv gradient (Mikkelsen
//   2008), summed with the same angle weights per vertex, Gram-Schmidt against the normal; the
//   bitangent sign from the summed bitangent's side. As in MikkTSpace, a uv seam's copies are
//   separate vertices, each with its own side's faces. Unlike MikkTSpace, a vertex is never
//   split where the sums cancel (mirrored uv meeting at a vertex): such a vertex keeps a
//   tangent perpendicular to its normal.
// - uv_scale: sqrt(|dP/du| |dP/dv|) of the triangles at the vertex's position, area-weighted
//   (so a seam's copies agree: the shell's depth does not step there).
// - Curvature: the shape operator fitted by least squares to the normals' change along every
//   edge at the vertex's position (Rusinkiewicz 2004, per vertex): dn = S dp in the tangent
//   plane, edges of faces whose normal there differs by more than ~8° (a crease) left out; its
//   eigenvalues are k1, k2 (convex positive), its first eigenvector principal_dir1.
void complete_imported_frames(Mesh& mesh, ImportedAttributes given);

}  // namespace parallax
