// One mesh cut into several by a part number per triangle (an OBJ's groups
// and materials: a Mesh has one Material, so a file with several becomes
// several meshes).
#pragma once

#include "phongrast/scene.h"

#include <cstdint>
#include <vector>

namespace phongrast {

// partCount meshes; part p holds whole's triangles of part p in their order,
// and only the vertices they use (with their normals), numbered in the order
// of first use. A part without triangles comes out empty. Settings (model,
// material, shading, crease, name) are whole's.
std::vector<Mesh> splitByPart(const Mesh& whole, const std::vector<std::uint32_t>& partOfTriangle, std::size_t partCount);

} // namespace phongrast
