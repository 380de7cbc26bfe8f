// What validate_scene.cpp shares with the frame set-up and the picker beyond
// the public validateScene (phongrast/render.h).
#pragma once

#include "phongrast/render.h"

#include <cstddef>
#include <optional>
#include <string>

namespace phongrast {

// How errors name a mesh: "mesh 3", or "mesh 3 'name'" when it has a name.
std::string meshLabel(const Mesh& mesh, std::size_t index);

// validateScene, also giving the bounding sphere it fitted the quick-look
// camera to (set for a scene without a camera), so that a frame need not
// compute it a second time.
void validateScene(const Scene& scene, const RenderOptions& options, std::optional<glm::vec4>& fittedSphere);

} // namespace phongrast
