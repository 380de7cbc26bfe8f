// What the viewer shows, without the window: the scene (loaded once and kept
// as a PreparedScene), the orbit camera, the switches, and the Renderer that
// draws frames into whatever target the window hands it. The window loop
// (sdl_viewer_loop.cpp) turns events into these calls; a test can make them
// directly.
//
// Rules:
// - A camera move or a switch changes no geometry: the PreparedScene is built
//   when the viewer starts and is drawn from then on (its camera set, O(1)).
//   The one exception is a scene whose geometry depends on the image's aspect
//   (quads:K, BENCH_SCENES.md), which is loaded again when the frame's size
//   changes, so that each frame is the one `phongrast render` makes at that
//   size. Such a scene is a procedural "quads:K" or a .json file whose text
//   names a "quads:" source.
// - The camera starts as the scene's own, or the quick-look camera, and
//   turns about its target (the quick-look camera: the centre of the scene's
//   bounding sphere). A camera given as matrices cannot be turned: the first
//   move replaces it with the quick-look camera.
// - save() renders the frame again into RGBA8 memory of its own, with the
//   same camera and options, and writes it as `phongrast render` writes its
//   -o file: the same bytes as shown (the window's BGRA8 texture holds the
//   same values in another order), and those of the command line it returns.
#pragma once

#include "viewer/orbit_camera.h"
#include "viewer/view_settings.h"

#include "phongrast/load_scene.h"
#include "phongrast/prepared_scene.h"
#include "phongrast/renderer.h"

#include <optional>
#include <string>
#include <vector>

namespace phongrast::viewer {

struct ViewerSetup {
    std::string scene;                      // as `phongrast render` takes it
    LoadOptions load;
    std::vector<std::string> loadArguments; // the options that made `load`, for the printed command
    int width = 1280, height = 720;         // the first frame (the window's size)
    ViewSettings settings;                  // isa and threads already resolved
};

struct SavedFrame {
    std::string command; // the equivalent `phongrast render ...` command line
    std::string note;    // why that command would not give the same image, or empty
};

class ViewerSession {
public:
    explicit ViewerSession(const ViewerSetup& setup); // loads the scene; Error as render would give
    ViewerSession(const ViewerSession&) = delete;
    ViewerSession& operator=(const ViewerSession&) = delete;

    // The frame's size from now on (a size-dependent scene is loaded again).
    void resize(int width, int height);
    int width() const { return width_; }
    int height() const { return height_; }

    OrbitCamera& orbit() { return orbit_; }
    ViewSettings& settings() { return settings_; }
    const ViewSettings& settings() const { return settings_; }

    // The camera the next frame is drawn with: the scene's own until the
    // orbit camera moves.
    std::optional<Camera> camera() const;

    // One frame into target (width() x height(), any colour format).
    FrameStats render(const RenderTarget& target);
    // The frame as a PNG (or any format the extension names) at path.
    SavedFrame save(const std::string& path);

    const std::string& sceneName() const { return setup_.scene; }
    std::uint64_t loads() const { return loads_; } // how often the scene was loaded

private:
    void load();

    ViewerSetup setup_;
    int width_, height_;
    int loadedWidth_ = 0, loadedHeight_ = 0;
    bool sizeDependent_ = false;
    std::optional<Camera> sceneCamera_;
    bool matricesCamera_ = false;
    PreparedScene scene_;
    OrbitCamera orbit_;
    ViewSettings settings_;
    Renderer renderer_;
    std::uint64_t loads_ = 0;
};

// Whether the scene named as `phongrast render` takes it has geometry that
// depends on the image's aspect (see above).
bool sceneDependsOnSize(const std::string& scene);

// "phongrast-view-0001.png" in dir, or the first of its successors that does
// not exist yet.
std::string nextFreeFramePath(const std::string& dir = ".");

} // namespace phongrast::viewer
