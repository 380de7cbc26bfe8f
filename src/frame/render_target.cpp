// Render targets (phongrast/target.h): their checks, the views of a
// Framebuffer, and the scalar conversion of a Framebuffer into any target.
#include "frame/render_target.h"

#include "frame/srgb_table.h"
#include "phongrast/error.h"
#include "phongrast/render.h"

#include <cstring>
#include <string>

namespace phongrast {

std::size_t bytesPerPixel(PixelFormat format) { return format == PixelFormat::RgbFloat ? 12 : 4; }

const char* pixelFormatName(PixelFormat format)
{
    switch (format) {
    case PixelFormat::Rgba8: return "rgba8";
    case PixelFormat::Bgra8: return "bgra8";
    case PixelFormat::Rgba8Srgb: return "rgba8-srgb";
    case PixelFormat::Bgra8Srgb: return "bgra8-srgb";
    case PixelFormat::RgbFloat: return "rgb-float";
    }
    return "?";
}

namespace {

bool knownFormat(PixelFormat f)
{
    return f == PixelFormat::Rgba8 || f == PixelFormat::Bgra8 || f == PixelFormat::Rgba8Srgb ||
           f == PixelFormat::Bgra8Srgb || f == PixelFormat::RgbFloat;
}

struct Extent {
    const char* name;
    std::uintptr_t begin, end; // the bytes a frame writes: [begin, end)
};

// The bytes of a width x height frame in view, after checking that the view
// holds them; throws naming the plane otherwise.
Extent checkPlane(const char* name, const PlaneView& view, std::size_t pixelBytes, int width, int height)
{
    const auto fail = [&](const std::string& what) {
        throw Error(std::string("render target: ") + name + " plane: " + what);
    };
    const std::uintptr_t address = reinterpret_cast<std::uintptr_t>(view.data);
    if (address % 4 != 0) fail("its address is not a multiple of 4 bytes");
    if (view.rowBytes % 4 != 0) fail("rowBytes " + std::to_string(view.rowBytes) + " is not a multiple of 4");
    const std::size_t row = std::size_t(width) * pixelBytes;
    if (view.rowBytes < row)
        fail("rowBytes " + std::to_string(view.rowBytes) + " is less than a row of " + std::to_string(width) +
             " pixels (" + std::to_string(row) + " bytes)");
    std::size_t needed;
    if (__builtin_mul_overflow(std::size_t(height - 1), view.rowBytes, &needed) ||
        __builtin_add_overflow(needed, row, &needed) || address + needed < address)
        fail("rowBytes " + std::to_string(view.rowBytes) + " puts the last row past the end of memory");
    if (view.sizeBytes < needed)
        fail("sizeBytes " + std::to_string(view.sizeBytes) + " is less than the " + std::to_string(needed) +
             " bytes a " + std::to_string(width) + "x" + std::to_string(height) + " frame needs");
    return {name, address, address + needed};
}

template <class T> T* rowOf(const PlaneView& view, int y)
{
    return reinterpret_cast<T*>(static_cast<unsigned char*>(view.data) + std::size_t(y) * view.rowBytes);
}

} // namespace

void validateTarget(const RenderTarget& target, int width, int height)
{
    if (width < 1 || height < 1) throw Error("render target: frame size " + std::to_string(width) + "x" +
                                             std::to_string(height) + " is empty");
    if (!knownFormat(target.colorFormat))
        throw Error("render target: colour format " + std::to_string(int(target.colorFormat)) + " is not a PixelFormat");
    Extent planes[4];
    int count = 0;
    if (target.color.data)
        planes[count++] = checkPlane("color", target.color, bytesPerPixel(target.colorFormat), width, height);
    if (target.depth.data) planes[count++] = checkPlane("depth", target.depth, sizeof(float), width, height);
    if (target.triangleIds.data)
        planes[count++] = checkPlane("triangleIds", target.triangleIds, sizeof(std::uint32_t), width, height);
    if (target.objectIds.data)
        planes[count++] = checkPlane("objectIds", target.objectIds, sizeof(std::uint32_t), width, height);
    // Rows of two planes may interleave without sharing a byte (a depth row
    // in the padding of a colour row); such layouts are refused all the same,
    // as a plane's padding is the caller's and may be read as one block.
    for (int a = 0; a < count; ++a)
        for (int b = a + 1; b < count; ++b)
            if (planes[a].begin < planes[b].end && planes[b].begin < planes[a].end)
                throw Error(std::string("render target: the ") + planes[a].name + " and " + planes[b].name +
                            " planes overlap");
}

RenderTarget targetOf(Framebuffer& fb)
{
    const std::size_t w = std::size_t(fb.width), pixels = w * std::size_t(fb.height);
    RenderTarget t;
    t.colorFormat = PixelFormat::RgbFloat;
    t.color = {fb.color.data(), 3 * w * sizeof(float), fb.color.size() * sizeof(float)};
    t.depth = {fb.depth.data(), w * sizeof(float), fb.depth.size() * sizeof(float)};
    t.triangleIds = {fb.triangleId.data(), w * sizeof(std::uint32_t), fb.triangleId.size() * sizeof(std::uint32_t)};
    t.objectIds = {fb.objectId.data(), w * sizeof(std::uint32_t), fb.objectId.size() * sizeof(std::uint32_t)};
    if (fb.color.size() < 3 * pixels || fb.depth.size() < pixels || fb.triangleId.size() < pixels ||
        fb.objectId.size() < pixels)
        throw Error("targetOf: the framebuffer's planes are smaller than " + std::to_string(fb.width) + "x" +
                    std::to_string(fb.height) + " (resize it first)");
    return t;
}

void copyToTarget(const Framebuffer& fb, const RenderTarget& target)
{
    validateTarget(target, fb.width, fb.height);
    const SrgbTable& srgb = srgbTable();
    for (int y = 0; y < fb.height; ++y) {
        const float* color = fb.color.data() + 3 * fb.index(0, y);
        if (target.color.data) {
            if (target.colorFormat == PixelFormat::RgbFloat) {
                std::memcpy(rowOf<float>(target.color, y), color, 3 * std::size_t(fb.width) * sizeof(float));
            } else {
                const PixelLayout8 layout = pixelLayout8(target.colorFormat);
                std::uint8_t* out = rowOf<std::uint8_t>(target.color, y);
                for (int x = 0; x < fb.width; ++x, out += 4, color += 3) {
                    for (int c = 0; c < 3; ++c)
                        out[layout.offset[c]] = layout.srgb ? srgbByte(srgb, color[c]) : toByte(color[c]);
                    out[3] = 255;
                }
            }
        }
        const std::size_t row = fb.index(0, y), w = std::size_t(fb.width);
        if (target.depth.data) std::memcpy(rowOf<float>(target.depth, y), fb.depth.data() + row, w * sizeof(float));
        if (target.triangleIds.data)
            std::memcpy(rowOf<std::uint32_t>(target.triangleIds, y), fb.triangleId.data() + row, w * sizeof(std::uint32_t));
        if (target.objectIds.data)
            std::memcpy(rowOf<std::uint32_t>(target.objectIds, y), fb.objectId.data() + row, w * sizeof(std::uint32_t));
    }
}

} // namespace phongrast
