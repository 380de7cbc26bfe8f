#include "cli/render_outputs.h"

#include "cli/commands.h"

#include "phongrast/image_io.h"

#include <filesystem>
#include <utility>
#include <vector>

namespace phongrast::cli {
namespace {

// Through symbolic links and "dir/../", as far as the path exists.
bool sameFile(const std::string& a, const std::string& b)
{
    const auto normal = [](const std::string& p) {
        std::error_code ec;
        const std::filesystem::path absolute = std::filesystem::absolute(p, ec).lexically_normal();
        const std::filesystem::path canonical = std::filesystem::weakly_canonical(absolute, ec);
        return ec ? absolute : canonical;
    };
    return normal(a) == normal(b);
}

} // namespace

void RenderOutputs::checkNames(int images, const std::string& why) const
{
    std::vector<std::pair<const char*, const FramePattern*>> named = {{"-o", &color}};
    if (wantsDepth()) named.push_back({"--depth", &depth});
    if (wantsIds()) named.push_back({"--ids", &ids});
    if (images > 1)
        for (const auto& [option, pattern] : named)
            if (!pattern->numbered())
                throw UsageError(std::string(option) + " '" + pattern->text() + "' has no frame number, and " + why +
                                 " writes " + std::to_string(images) + " images: give it one, such as " + option +
                                 " frames/%04d.png");
    const auto clash = [&](std::size_t a, std::size_t b, int frame) {
        return UsageError(std::string(named[a].first) + " '" + named[a].second->text() + "' and " + named[b].first +
                          " '" + named[b].second->text() + "' name the same file" +
                          (images > 1 ? " in frame " + std::to_string(frame) : std::string()));
    };
    for (std::size_t a = 0; a < named.size(); ++a)
        for (std::size_t b = a + 1; b < named.size(); ++b)
            if (sameFile(named[a].second->name(0), named[b].second->name(0))) throw clash(a, b, 0);
    // Numbers of different widths meet later ("a%d.exr" and "a%02d.exr" at
    // frame 10): the names of every frame, compared as absolute paths (frame
    // 0 above went through the file system too).
    if (images <= 1 || named.size() < 2) return;
    const std::filesystem::path cwd = std::filesystem::current_path();
    for (int frame = 1; frame < images; ++frame)
        for (std::size_t a = 0; a < named.size(); ++a)
            for (std::size_t b = a + 1; b < named.size(); ++b)
                if ((cwd / named[a].second->name(frame)).lexically_normal() ==
                    (cwd / named[b].second->name(frame)).lexically_normal())
                    throw clash(a, b, frame);
}

void RenderOutputs::checkWritable() const
{
    checkImageOutput(color.name(0), ImageKind::Color);
    if (wantsDepth()) checkImageOutput(depth.name(0), ImageKind::Depth);
    if (wantsIds()) checkImageOutput(ids.name(0), ImageKind::Ids);
}

std::size_t RenderOutputs::bytesPerPixel() const
{
    std::size_t bytes = colorFormatFor(color.name(0)) == PixelFormat::RgbFloat ? 12 : 4;
    if (wantsDepth()) bytes += 4;
    if (wantsIds()) bytes += 8;
    return bytes;
}

OutputPlanes::OutputPlanes(const RenderOutputs& outputs, int width, int height)
{
    const std::size_t w = std::size_t(width), n = w * std::size_t(height);
    target.colorFormat = colorFormatFor(outputs.color.name(0));
    if (target.colorFormat == PixelFormat::RgbFloat) {
        colorFloat.resize(3 * n);
        target.color = {colorFloat.data(), 3 * w * sizeof(float), 3 * n * sizeof(float)};
    } else {
        color8.resize(n);
        target.color = {color8.data(), w * 4, n * 4};
    }
    if (outputs.wantsDepth()) {
        depth.resize(n);
        target.depth = {depth.data(), w * sizeof(float), n * sizeof(float)};
    }
    if (outputs.wantsIds()) {
        triangleIds.resize(n);
        objectIds.resize(n);
        target.triangleIds = {triangleIds.data(), w * 4, n * 4};
        target.objectIds = {objectIds.data(), w * 4, n * 4};
    }
}

void writeImages(const OutputPlanes& planes, const RenderOutputs& outputs, int frame, int width, int height)
{
    writeColorImage(planes.target, width, height, outputs.color.name(frame));
    if (outputs.wantsDepth()) writeDepthImage(planes.target, width, height, outputs.depth.name(frame));
    if (outputs.wantsIds()) writeIdImage(planes.target, width, height, outputs.ids.name(frame));
}

} // namespace phongrast::cli
