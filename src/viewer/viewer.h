// `phongrast view SCENE [options]`: the interactive viewer (README, Viewer).
// Built with SDL2 when CMake finds it (command_view.cpp and the sdl_*.cpp
// files); without SDL2, no_viewer.cpp says that this build has none.
#pragma once

#include "viewer/event_script.h"
#include "viewer/viewer_session.h"

#include <optional>
#include <string>
#include <vector>

namespace phongrast::viewer {

// The process exit code; errors are thrown (Error, cli::UsageError).
int runView(const std::vector<std::string>& args);

// The window loop over a session made from setup; with a script, its steps
// instead of a user's input, ending after the last one.
int runViewer(const ViewerSetup& setup, const std::optional<std::vector<ScriptStep>>& script);

} // namespace phongrast::viewer
