// A mesh as drawn when it has no normals of its own: the same triangles and
// settings, with averaged vertex normals (phongrast/vertex_normals.h). Shared
// by the per-frame cache of plain Scenes and by PreparedScene.
#pragma once

#include "phongrast/scene.h"

#include <optional>
#include <string>
#include <vector>

namespace phongrast {

// Nothing where source has normals of its own or no triangles to average
// over; else source's triangles and settings, with normals averaged over
// these positions at this crease angle. Throws Error prefixed with where
// when averaging fails.
std::optional<Mesh> averagedNormals(const Mesh& source, std::vector<glm::vec3> positions, float creaseDegrees,
                                    const std::string& where);

// Copies source's name, model, material, shading and crease angle onto
// averaged (whose geometry stays).
void copySettings(const Mesh& source, Mesh& averaged);

} // namespace phongrast
