// Loading for the commands that draw a scene: the loaders' warnings
// (LoadWarning) go to stderr, each kind once with its count, so that what a
// file lost or had repaired is never silent; --strict has made them errors
// before they get here.
#pragma once

#include "phongrast/load_scene.h"

#include <ostream>
#include <string>
#include <vector>

namespace phongrast::cli {

// loadScene, then the warnings on stderr.
Scene loadSceneReported(const std::string& scene, int width, int height, const LoadOptions& options);

// One line per feature: the first place it happened (load_scene.h's
// describe), with the count summed over every file of the scene, "in N
// files" when more than one: "phongrast: warning: a.obj:12: map_Kd texture:
// ... (13 times)".
void reportWarnings(const std::vector<LoadWarning>& warnings, std::ostream& out);

} // namespace phongrast::cli
