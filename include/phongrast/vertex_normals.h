// Vertex normals for meshes that have none (PHONG_SPEC.md section 3, Gouraud).
//
// Each corner of a face gets the average of the unit normals of the faces
// around its vertex, weighted by each face's angle at that vertex (Thuermer &
// Wuethrich 1998: unlike area or plain averaging, the result does not change
// when a face is split). Only faces whose normal is within creaseDegrees of the
// corner's own face take part, so an edge sharper than that keeps a separate
// normal on each side: 0 degrees gives face normals, 180 smooths everything.
// Vertices at the same position are treated as one (files often repeat them),
// and corners that end up with equal normals share one output vertex.
#pragma once

#include "phongrast/export.h"
#include "phongrast/scene.h"

namespace phongrast {

// Replaces mesh.positions, normals and triangles (and colours, when it has
// them) with a mesh that has one normal per vertex; triangle order and count
// are kept. Vertices of different colours stay apart even where they weld.
PHONGRAST_API void computeVertexNormals(Mesh& mesh, float creaseDegrees);

} // namespace phongrast
