// What each key does in the viewer: one table, read by the window's key
// handler (through SDL's key names) and by the event script's `key` steps,
// so that a scripted key press goes the way a real one does.
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace phongrast::viewer {

enum class Action {
    OrbitLeft, OrbitRight, OrbitUp, OrbitDown, // as a drag that way by kKeyOrbitPixels
    PanLeft, PanRight, PanUp, PanDown,         // as a right-button drag that way by kKeyPanPixels
    ZoomIn, ZoomOut,                           // one wheel step
    ResetView,
    ShadingFlat, ShadingGouraud, ShadingPhong, ShadingOwn, // Own: each mesh's own shading
    CycleCull,       // none -> back -> front -> none
    CycleIsa,        // scalar -> ... -> the machine's best -> scalar
    CycleThreads,    // 1 -> 2 -> ... -> the CPUs available -> 1
    ToggleReference, // the scalar reference renderer instead of the fast one
    Save,            // the frame to the next free phongrast-view-NNNN.png
    Help,            // the bindings on stderr
    Quit,
};

inline constexpr double kKeyOrbitPixels = 25.0; // 10 degrees
inline constexpr double kKeyPanPixels = 20.0;

struct KeyBinding {
    std::string_view key; // as SDL_GetKeyName names it: "F", "Left", "Keypad +"
    bool shift;           // only with Shift held (a binding without it matches either way)
    Action action;
    std::string_view help;
};

std::span<const KeyBinding> keyBindings();

// The action of a key (named as above, letters in either case), or none.
// A binding that needs Shift wins over one that does not.
std::optional<Action> actionForKey(std::string_view key, bool shift);

} // namespace phongrast::viewer
