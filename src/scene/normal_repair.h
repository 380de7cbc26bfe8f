// Repair of a file's unusable normals (zero length, not finite): each corner
// of a vertex whose normal is unusable gets the averaged normal that corner
// would have had if the mesh had no normals at all (vertex_normals.h, with the
// mesh's crease angle), so a bad normal looks like the neighbouring good
// ones instead of refusing the whole file. Loaders store such a normal as
// (0, 0, 0), warn with its line, and call this once the mesh is made.
#pragma once

#include "phongrast/scene.h"

#include <cstddef>
#include <string>

namespace phongrast {

// Whether a loader's stored normal is the (0, 0, 0) that marks a bad one.
inline bool isMarkedBadNormal(const glm::vec3& n) { return n.x == 0.0f && n.y == 0.0f && n.z == 0.0f; }

// Replaces every marked normal. A vertex whose corners get different
// averaged normals (it lies on a crease) is split, one vertex per normal, so
// positions may grow (by at most three per triangle); a marked vertex no
// triangle uses gets +Z (it is never drawn), as does a corner of faces
// without area. Triangle order and count are kept. Returns the count of
// vertices repaired. Throws Error "where: ..." when averaging does
// (vertex_normals.h).
std::size_t repairMarkedNormals(Mesh& mesh, const std::string& where);

} // namespace phongrast
