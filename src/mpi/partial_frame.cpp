#include "mpi/partial_frame.h"

#include <cstring>

namespace phongrast::mpi {

void PartialFrame::resize(int w, int h, const PlaneRequest& wanted)
{
    width = w;
    height = h;
    colorWords = wanted.color ? bytesPerPixel(wanted.colorFormat) / 4 : 0;
    color.resize(colorWords * pixels());
    depth.resize(pixels());
    objectIds.resize(pixels());
    triangleIds.resize(pixels());
}

RenderTarget PartialFrame::target(PixelFormat colorFormat)
{
    const std::size_t w = std::size_t(width), n = pixels();
    RenderTarget t;
    t.colorFormat = colorFormat;
    if (colorWords) t.color = {color.data(), 4 * colorWords * w, 4 * colorWords * n};
    t.depth = {depth.data(), 4 * w, 4 * n};
    t.objectIds = {objectIds.data(), 4 * w, 4 * n};
    t.triangleIds = {triangleIds.data(), 4 * w, 4 * n};
    return t;
}

void PartialFrame::remapIds(std::span<const MeshPiece> pieces)
{
    const std::size_t n = pixels();
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t piece = objectIds[i];
        if (piece == 0) continue;
        const MeshPiece& p = pieces[piece - 1];
        objectIds[i] = std::uint32_t(p.mesh + 1);
        triangleIds[i] = std::uint32_t(triangleIds[i] + p.first);
    }
}

std::uint32_t backgroundWords(const glm::vec3& background, PixelFormat format, std::uint32_t out[3])
{
    const float c[3] = {background.x, background.y, background.z};
    if (format == PixelFormat::RgbFloat) {
        std::memcpy(out, c, sizeof c);
        return 3;
    }
    const bool srgb = format == PixelFormat::Rgba8Srgb || format == PixelFormat::Bgra8Srgb;
    const bool bgra = format == PixelFormat::Bgra8 || format == PixelFormat::Bgra8Srgb;
    std::uint8_t bytes[4] = {0, 0, 0, 255};
    for (int i = 0; i < 3; ++i) bytes[bgra ? 2 - i : i] = srgb ? toSrgbByte(c[i]) : toByte(c[i]);
    std::memcpy(out, bytes, 4);
    return 1;
}

} // namespace phongrast::mpi
