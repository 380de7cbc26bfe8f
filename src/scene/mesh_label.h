// How errors name a mesh: "mesh 3", or "mesh 3 'name'" when it has a name.
// Inline, for every library that reports a mesh (renderer and picker).
#pragma once

#include "phongrast/scene.h"

#include <cstddef>
#include <string>

namespace phongrast {

inline std::string meshLabel(const Mesh& mesh, std::size_t index)
{
    std::string label = "mesh " + std::to_string(index);
    if (!mesh.name.empty()) label += " '" + mesh.name + "'";
    return label;
}

} // namespace phongrast
