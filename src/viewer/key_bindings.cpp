#include "viewer/key_bindings.h"

#include <cctype>

namespace phongrast::viewer {
namespace {

constexpr KeyBinding kBindings[] = {
    {"Left", false, Action::OrbitLeft, "turn the model left"},
    {"Right", false, Action::OrbitRight, "turn the model right"},
    {"Up", false, Action::OrbitUp, "tilt the model's top away"},
    {"Down", false, Action::OrbitDown, "tilt the model's top towards you"},
    {"Left", true, Action::PanLeft, "move the view's content left"},
    {"Right", true, Action::PanRight, "move the view's content right"},
    {"Up", true, Action::PanUp, "move the view's content up"},
    {"Down", true, Action::PanDown, "move the view's content down"},
    {"=", false, Action::ZoomIn, "zoom in (the + key)"},
    {"+", false, Action::ZoomIn, "zoom in"},
    {"Keypad +", false, Action::ZoomIn, "zoom in"},
    {"-", false, Action::ZoomOut, "zoom out"},
    {"Keypad -", false, Action::ZoomOut, "zoom out"},
    {"R", false, Action::ResetView, "reset the view"},
    {"F", false, Action::ShadingFlat, "flat shading"},
    {"1", false, Action::ShadingFlat, "flat shading"},
    {"G", false, Action::ShadingGouraud, "Gouraud shading"},
    {"2", false, Action::ShadingGouraud, "Gouraud shading"},
    {"P", false, Action::ShadingPhong, "Phong shading"},
    {"3", false, Action::ShadingPhong, "Phong shading"},
    {"O", false, Action::ShadingOwn, "each mesh's own shading (the scene's)"},
    {"0", false, Action::ShadingOwn, "each mesh's own shading (the scene's)"},
    {"C", false, Action::CycleCull, "face culling: none, back, front"},
    {"I", false, Action::CycleIsa, "next instruction set this CPU has"},
    {"T", false, Action::CycleThreads, "next thread count (1 .. the CPUs available)"},
    {"X", false, Action::ToggleReference, "the scalar reference renderer on/off"},
    {"S", false, Action::Save, "save the frame as phongrast-view-NNNN.png"},
    {"H", false, Action::Help, "print the keys"},
    {"Escape", false, Action::Quit, "quit"},
    {"Q", false, Action::Quit, "quit"},
};

bool sameName(std::string_view a, std::string_view b)
{
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
            return false;
    return true;
}

} // namespace

std::span<const KeyBinding> keyBindings() { return kBindings; }

std::optional<Action> actionForKey(std::string_view key, bool shift)
{
    std::optional<Action> plain;
    for (const KeyBinding& b : kBindings) {
        if (!sameName(b.key, key)) continue;
        if (b.shift && shift) return b.action;
        if (!b.shift && !plain) plain = b.action;
    }
    return plain;
}

} // namespace phongrast::viewer
