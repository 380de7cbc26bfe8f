// The viewer's event script (`phongrast view SCENE --script FILE`): input to
// replay instead of a user's, so that a run without anyone at the window
// (under Xvfb, in a test) orbits, switches modes, saves frames and ends.
//
// One step a line; '#' starts a comment (anywhere, so a path cannot hold
// one); blank lines are skipped; words are separated by spaces or tabs:
//
//   orbit DX DY     a left-button drag by DX, DY pixels (y down)
//   pan DX DY       a right-button drag by DX, DY pixels
//   zoom N          N wheel steps (positive: closer)
//   key NAME        a key press, NAME as SDL names keys ("p", "Left", "=",
//                   "Keypad +"), "shift+NAME" with Shift held; it must be
//                   one the viewer binds (key_bindings.h)
//   resize W H      the window to W x H pixels (the next step waits for it)
//   save PATH       the frame to PATH, as the S key saves it (the rest of
//                   the line, so PATH may hold spaces)
//   quit            end here (the viewer also ends after the last step)
//
// DX, DY are whole numbers in [-100000, 100000], N in [-1000, 1000], W and H
// in [1, 16384]. Anything else is an Error "FILE:LINE: what", reported before
// the window opens. A script holds at most kMaxScriptSteps steps and
// kMaxScriptBytes bytes.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace phongrast::viewer {

inline constexpr std::size_t kMaxScriptSteps = 100000;
inline constexpr std::size_t kMaxScriptBytes = 4u << 20;

struct ScriptStep {
    enum class Kind { Orbit, Pan, Zoom, Key, Resize, Save, Quit };
    Kind kind = Kind::Quit;
    int x = 0, y = 0;  // orbit, pan: DX, DY; zoom: N in y; resize: W, H
    std::string text;  // key: its name (without "shift+"); save: the path
    bool shift = false; // key only
    int line = 0;      // in the script, from 1
};

// name begins each error message (the file's path).
std::vector<ScriptStep> parseEventScript(std::string_view text, const std::string& name);
std::vector<ScriptStep> readEventScript(const std::string& path);

} // namespace phongrast::viewer
