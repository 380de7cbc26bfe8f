#include "viewer/viewer_session.h"

#include "viewer/render_command.h"

#include "cli/load_report.h"

#include "phongrast/camera_fit.h"
#include "phongrast/error.h"
#include "phongrast/image_io.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace phongrast::viewer {
namespace {

bool endsWithJson(const std::string& s)
{
    if (s.size() < 5) return false;
    std::string tail = s.substr(s.size() - 5);
    std::transform(tail.begin(), tail.end(), tail.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return tail == ".json";
}

} // namespace

bool sceneDependsOnSize(const std::string& scene)
{
    if (scene.rfind("quads:", 0) == 0) return true;
    if (!endsWithJson(scene)) return false;
    // A scene file names its sources as JSON strings; a "quads:" in its text
    // anywhere else only costs a needless reload.
    std::ifstream in(scene, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return text.find("\"quads:") != std::string::npos;
}

std::string nextFreeFramePath(const std::string& dir)
{
    char name[64];
    for (int i = 1;; ++i) {
        std::snprintf(name, sizeof name, "phongrast-view-%04d.png", i);
        const std::filesystem::path p = std::filesystem::path(dir) / name;
        std::error_code ec;
        if (!std::filesystem::exists(p, ec)) return dir == "." ? std::string(name) : p.string();
    }
}

ViewerSession::ViewerSession(const ViewerSetup& setup)
    : setup_(setup), width_(setup.width), height_(setup.height), settings_(setup.settings),
      renderer_(renderOptions(setup.settings, setup.width, setup.height))
{
    sizeDependent_ = sceneDependsOnSize(setup.scene);
    load();
}

void ViewerSession::load()
{
    Scene scene = cli::loadSceneReported(setup_.scene, width_, height_, setup_.load);
    loadedWidth_ = width_;
    loadedHeight_ = height_;
    ++loads_;
    sceneCamera_ = scene.camera;
    matricesCamera_ = sceneCamera_ && sceneCamera_->matrices;
    scene_ = PreparedScene(std::move(scene));
    // The orbit needs a look-at camera and a pivot: the scene's own camera
    // and its target, or the quick-look camera and the sphere's centre.
    const glm::vec4 sphere = scene_.boundingSphere();
    Camera home = sceneCamera_ && !matricesCamera_ ? *sceneCamera_ : quickLookCamera(sphere);
    const glm::vec3 pivot = sceneCamera_ && !matricesCamera_ ? home.target : glm::vec3(sphere);
    if (loads_ == 1) orbit_ = OrbitCamera(home, pivot, sphere);
    else orbit_.rehome(home, pivot, sphere);
}

void ViewerSession::resize(int width, int height)
{
    width_ = width;
    height_ = height;
    if (sizeDependent_ && (width != loadedWidth_ || height != loadedHeight_)) load();
}

std::optional<Camera> ViewerSession::camera() const
{
    if (!orbit_.moved()) return sceneCamera_;
    return orbit_.camera();
}

FrameStats ViewerSession::render(const RenderTarget& target)
{
    scene_.setCamera(camera());
    const RenderOptions options = renderOptions(settings_, width_, height_);
    FrameStats stats;
    if (settings_.reference) {
        renderReference(scene_, options, target, &stats);
    } else {
        renderer_.setOptions(options);
        renderer_.render(scene_, target, &stats);
    }
    return stats;
}

SavedFrame ViewerSession::save(const std::string& path)
{
    // Refused before the frame is drawn, as `render` refuses it.
    checkImageOutput(path, ImageKind::Color);
    ImagePlane<std::uint32_t> pixels(std::size_t(width_) * std::size_t(height_));
    const RenderTarget target = colorTarget(pixels.data(), width_, height_, PixelFormat::Rgba8);
    render(target);
    writeColorImage(target, width_, height_, path);

    RenderCommand command;
    command.scene = setup_.scene;
    command.loadArguments = setup_.loadArguments;
    // The camera the view started with (the scene's, or the quick-look one)
    // needs no options, and a camera given as matrices has none to give;
    // once moved, the camera is spelled out.
    const std::optional<Camera> camera = this->camera();
    if (orbit_.moved()) command.camera = camera;
    command.settings = settings_;
    command.width = width_;
    command.height = height_;
    command.output = path;
    SavedFrame saved{renderCommandLine(command), ""};
    if (matricesCamera_ && orbit_.moved())
        saved.note = "the scene's camera is given as matrices, and `phongrast render` takes no camera options for "
                     "such a scene: this view (the quick-look camera, moved) cannot be given on its command line";
    else if (camera && camera->projection == Projection::Orthographic && camera->orthoHeight != orbit_.home().orthoHeight)
        saved.note = "`phongrast render` has no option for an orthographic camera's height, which zooming changed (" +
                     floatText(camera->orthoHeight) + " here, " + floatText(orbit_.home().orthoHeight) +
                     " in the scene): its image is this one at the scene's zoom";
    return saved;
}

} // namespace phongrast::viewer
