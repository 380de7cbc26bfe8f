// The `phongrast render` command line that writes the viewer's frame: the
// scene as the viewer was given it, its loading options, the camera as
// --eye/--target/--up/--fov/--near/--far (the camera options of the command
// line), and the size, shading, culling and renderer the viewer drew with.
//
// Numbers are written with the fewest digits that read back (strtod, then
// float, as the command line parses them) as the same float, so the command
// rebuilds the camera bit for bit, hence the same image. Words a POSIX shell
// would split or expand are single-quoted.
#pragma once

#include "viewer/view_settings.h"

#include "phongrast/scene.h"

#include <optional>
#include <string>
#include <vector>

namespace phongrast::viewer {

struct RenderCommand {
    std::string scene;                      // as given to `phongrast view`
    std::vector<std::string> loadArguments; // --max-triangles N, ... as given
    std::optional<Camera> camera;           // none: the scene's (or quick-look) camera, no options
    ViewSettings settings;
    int width = 0, height = 0;
    std::string output; // -o
};

std::string renderCommandLine(const RenderCommand& command);

// The shortest decimal text that reads back as v (std::to_chars's), checked
// through strtod as the command line parses it.
std::string floatText(float v);
std::string shellQuote(const std::string& word);

} // namespace phongrast::viewer
