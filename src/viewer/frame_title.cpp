#include "viewer/frame_title.h"

#include <cstdio>
#include <filesystem>

namespace phongrast::viewer {

std::string frameTitle(const FrameReport& r)
{
    // A path's directories say nothing the file name does not.
    const std::string name = std::filesystem::path(r.scene).filename().string();
    std::string title = "phongrast view: " + (name.empty() ? r.scene : name);
    char buf[160];
    std::snprintf(buf, sizeof buf, "  %dx%d  %s", r.width, r.height, shadingName(r.settings.shading));
    title += buf;
    if (r.settings.cull != Cull::None) title += std::string("  cull ") + cullName(r.settings.cull);
    const double fps = r.frameMs > 0.0 ? 1000.0 / r.frameMs : 0.0;
    std::snprintf(buf, sizeof buf, "  %.1f ms (%.0f fps)  %s%s  %d thread%s  %llu triangles", r.renderMs, fps,
                  r.settings.reference ? "reference " : "", r.isa.c_str(), r.threads, r.threads == 1 ? "" : "s",
                  static_cast<unsigned long long>(r.triangles));
    title += buf;
    return title;
}

} // namespace phongrast::viewer
