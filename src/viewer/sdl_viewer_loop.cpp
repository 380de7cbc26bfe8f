// The viewer's event loop: SDL events (the user's, or those an event script
// pushes in their place) become calls on the ViewerSession, and a frame is
// drawn only once the queue is empty and something changed. Idle, the loop
// sleeps in SDL_WaitEvent and costs no CPU.
#include "viewer/frame_title.h"
#include "viewer/key_bindings.h"
#include "viewer/sdl_window.h"
#include "viewer/viewer.h"

#include "phongrast/error.h"
#include "phongrast/renderer.h"

#include <SDL.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace phongrast::viewer {
namespace {

using Clock = std::chrono::steady_clock;

// How long a scripted resize may take to arrive before the run fails.
constexpr auto kResizeTimeout = std::chrono::seconds(5);

double msSince(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

void printKeys()
{
    std::fputs("phongrast view: left drag orbits, right or middle drag (or Shift + left drag) pans, the wheel zooms\n",
               stderr);
    for (const KeyBinding& b : keyBindings())
        std::fprintf(stderr, "  %s%-9.*s %.*s\n", b.shift ? "Shift+" : "", int(b.key.size()), b.key.data(),
                     int(b.help.size()), b.help.data());
}

class ViewerLoop {
public:
    ViewerLoop(SdlWindow& window, ViewerSession& session, const std::optional<std::vector<ScriptStep>>& script)
        : window_(window), session_(session), script_(script), scriptEvent_(SDL_RegisterEvents(1))
    {
        if (scriptEvent_ == std::uint32_t(-1)) throw Error("SDL has no user event left for the event script");
    }

    int run()
    {
        while (!quit_) {
            SDL_Event e;
            const bool scriptReady = script_ && !waitingForSize_;
            int got = 0;
            if (dirty_ || scriptReady) got = SDL_PollEvent(&e);
            else if (waitingForSize_) got = SDL_WaitEventTimeout(&e, 50);
            else if (!SDL_WaitEvent(&e)) throw Error(std::string("waiting for input: SDL: ") + SDL_GetError());
            else got = 1;
            if (got) {
                handle(e);
                continue;
            }
            // The queue is empty: draw what the events changed, then feed the
            // script's next step.
            if (dirty_) {
                drawFrame();
                dirty_ = false;
            } else if (waitingForSize_) {
                checkResize();
            } else if (script_) {
                if (next_ < script_->size()) pushStep(next_++);
                else quit_ = true;
            }
        }
        return 0;
    }

private:
    void handle(const SDL_Event& e)
    {
        switch (e.type) {
        case SDL_QUIT: quit_ = true; break;
        case SDL_WINDOWEVENT:
            if (e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED) dirty_ = true;
            else if (e.window.event == SDL_WINDOWEVENT_EXPOSED && !dirty_) window_.present();
            break;
        case SDL_MOUSEMOTION: {
            const bool shift = (SDL_GetModState() & KMOD_SHIFT) != 0;
            const std::uint32_t buttons = e.motion.state;
            if ((buttons & (SDL_BUTTON_RMASK | SDL_BUTTON_MMASK)) || ((buttons & SDL_BUTTON_LMASK) && shift))
                pan(e.motion.xrel, e.motion.yrel);
            else if (buttons & SDL_BUTTON_LMASK) {
                session_.orbit().dragOrbit(e.motion.xrel, e.motion.yrel);
                dirty_ = true;
            }
            break;
        }
        case SDL_MOUSEWHEEL: {
            const double steps = e.wheel.direction == SDL_MOUSEWHEEL_FLIPPED ? -e.wheel.preciseY : e.wheel.preciseY;
            session_.orbit().zoom(steps);
            dirty_ = true;
            break;
        }
        case SDL_KEYDOWN: {
            const char* name = SDL_GetKeyName(e.key.keysym.sym);
            if (const auto action = actionForKey(name, (e.key.keysym.mod & KMOD_SHIFT) != 0)) act(*action);
            break;
        }
        default:
            if (e.type == scriptEvent_) runStep((*script_)[std::size_t(e.user.code)]);
        }
    }

    void pan(double dx, double dy)
    {
        session_.orbit().dragPan(dx, dy, session_.height());
        dirty_ = true;
    }

    void act(Action a)
    {
        ViewSettings& s = session_.settings();
        OrbitCamera& orbit = session_.orbit();
        switch (a) {
        case Action::OrbitLeft: orbit.dragOrbit(-kKeyOrbitPixels, 0.0); break;
        case Action::OrbitRight: orbit.dragOrbit(kKeyOrbitPixels, 0.0); break;
        case Action::OrbitUp: orbit.dragOrbit(0.0, -kKeyOrbitPixels); break;
        case Action::OrbitDown: orbit.dragOrbit(0.0, kKeyOrbitPixels); break;
        case Action::PanLeft: pan(-kKeyPanPixels, 0.0); break;
        case Action::PanRight: pan(kKeyPanPixels, 0.0); break;
        case Action::PanUp: pan(0.0, -kKeyPanPixels); break;
        case Action::PanDown: pan(0.0, kKeyPanPixels); break;
        case Action::ZoomIn: orbit.zoom(1.0); break;
        case Action::ZoomOut: orbit.zoom(-1.0); break;
        case Action::ResetView: orbit.reset(); break;
        case Action::ShadingFlat: s.shading = Shading::Flat; break;
        case Action::ShadingGouraud: s.shading = Shading::Gouraud; break;
        case Action::ShadingPhong: s.shading = Shading::Phong; break;
        case Action::ShadingOwn: s.shading.reset(); break;
        case Action::CycleCull: s.cull = nextCull(s.cull); break;
        case Action::CycleIsa: s.isa = nextIsa(s.isa, machineIsa()); break;
        case Action::CycleThreads: s.threads = nextThreadCount(s.threads, availableCpus()); break;
        case Action::ToggleReference: s.reference = !s.reference; break;
        case Action::Save: save(nextFreeFramePath()); return;
        case Action::Help: printKeys(); return;
        case Action::Quit: quit_ = true; return;
        }
        dirty_ = true;
    }

    void drawFrame()
    {
        auto [w, h] = window_.pixelSize();
        if (w < 1 || h < 1) return; // minimised
        // Larger than the renderer draws: the texture is stretched to fit.
        w = std::min(w, kMaxImageSide);
        h = std::min(h, kMaxImageSide);
        session_.resize(w, h);
        const auto start = Clock::now();
        const RenderTarget target = window_.lock(w, h);
        FrameStats stats;
        try {
            stats = session_.render(target);
        } catch (...) {
            window_.unlock();
            throw;
        }
        window_.unlock();
        const double renderMs = msSince(start);
        window_.present();
        FrameReport report;
        report.scene = session_.sceneName();
        report.width = w;
        report.height = h;
        report.settings = session_.settings();
        report.threads = session_.settings().reference ? 1 : stats.threads;
        report.isa = stats.isa;
        report.triangles = stats.trianglesIn;
        report.renderMs = renderMs;
        report.frameMs = msSince(start);
        window_.setTitle(frameTitle(report));
    }

    void save(const std::string& path)
    {
        try {
            const SavedFrame saved = session_.save(path);
            std::fprintf(stderr, "phongrast view: saved %s; the same image from the command line:\n  %s\n", path.c_str(),
                         saved.command.c_str());
            if (!saved.note.empty()) std::fprintf(stderr, "  (note: %s)\n", saved.note.c_str());
        } catch (const Error& e) {
            // A script's failure is the run's; a user at the window can try again.
            if (script_) throw;
            std::fprintf(stderr, "phongrast view: cannot save: %s\n", e.what());
        }
    }

    // A step as the events a user's input would make, so that it travels the
    // same way; saving and resizing, which no input event does, as ours.
    void pushStep(std::size_t index)
    {
        const ScriptStep& step = (*script_)[index];
        SDL_Event e{};
        const auto [w, h] = window_.size();
        switch (step.kind) {
        case ScriptStep::Kind::Orbit:
        case ScriptStep::Kind::Pan:
            e.type = SDL_MOUSEMOTION;
            e.motion.windowID = window_.id();
            e.motion.state = step.kind == ScriptStep::Kind::Orbit ? SDL_BUTTON_LMASK : SDL_BUTTON_RMASK;
            e.motion.x = w / 2;
            e.motion.y = h / 2;
            e.motion.xrel = step.x;
            e.motion.yrel = step.y;
            break;
        case ScriptStep::Kind::Zoom:
            e.type = SDL_MOUSEWHEEL;
            e.wheel.windowID = window_.id();
            e.wheel.y = step.y;
            e.wheel.preciseY = float(step.y);
            e.wheel.direction = SDL_MOUSEWHEEL_NORMAL;
            break;
        case ScriptStep::Kind::Key: {
            const SDL_Keycode key = SDL_GetKeyFromName(step.text.c_str());
            if (key == SDLK_UNKNOWN)
                throw Error("event script line " + std::to_string(step.line) + ": SDL knows no key '" + step.text + "'");
            e.type = SDL_KEYDOWN;
            e.key.windowID = window_.id();
            e.key.state = SDL_PRESSED;
            e.key.keysym.sym = key;
            e.key.keysym.scancode = SDL_GetScancodeFromKey(key);
            e.key.keysym.mod = step.shift ? KMOD_LSHIFT : KMOD_NONE;
            break;
        }
        case ScriptStep::Kind::Quit: e.type = SDL_QUIT; break;
        case ScriptStep::Kind::Resize:
        case ScriptStep::Kind::Save:
            e.type = scriptEvent_;
            e.user.code = int(index);
            break;
        }
        if (SDL_PushEvent(&e) != 1)
            throw Error("event script line " + std::to_string(step.line) + ": SDL did not take the event: " +
                        SDL_GetError());
    }

    void runStep(const ScriptStep& step)
    {
        if (step.kind == ScriptStep::Kind::Save) save(step.text);
        if (step.kind == ScriptStep::Kind::Resize) {
            window_.requestSize(step.x, step.y);
            waitingForSize_ = true;
            wantedSize_ = {step.x, step.y};
            resizeDeadline_ = Clock::now() + kResizeTimeout;
            resizeLine_ = step.line;
        }
    }

    void checkResize()
    {
        if (window_.size() == wantedSize_) {
            waitingForSize_ = false;
            dirty_ = true; // the size change may have come before its event
        } else if (Clock::now() > resizeDeadline_) {
            const auto [w, h] = window_.size();
            throw Error("event script line " + std::to_string(resizeLine_) + ": the window did not take the size " +
                        std::to_string(wantedSize_.first) + "x" + std::to_string(wantedSize_.second) +
                        " within 5 s (it is " + std::to_string(w) + "x" + std::to_string(h) +
                        "; the window manager may refuse it)");
        }
    }

    SdlWindow& window_;
    ViewerSession& session_;
    const std::optional<std::vector<ScriptStep>>& script_;
    std::uint32_t scriptEvent_;
    std::size_t next_ = 0;
    bool quit_ = false, dirty_ = true;
    bool waitingForSize_ = false;
    std::pair<int, int> wantedSize_{0, 0};
    Clock::time_point resizeDeadline_;
    int resizeLine_ = 0;
};

} // namespace

int runViewer(const ViewerSetup& setup, const std::optional<std::vector<ScriptStep>>& script)
{
    requireDisplay();
    SdlVideo video;
    // The scene before the window: a file that does not load opens none.
    ViewerSession session(setup);
    SdlWindow window("phongrast view: " + setup.scene, setup.width, setup.height);
    std::fprintf(stderr, "phongrast view: %s (%s; H prints the keys)\n", setup.scene.c_str(), window.describe().c_str());
    return ViewerLoop(window, session, script).run();
}

} // namespace phongrast::viewer
