// phongrast — pixels in the caller's memory.
//
// A RenderTarget names up to four planes of memory the caller owns: colour in
// one of several formats, window depth, triangle ids and object ids. A frame
// writes exactly the planes whose data is set, every pixel of each, and
// nothing else: a plane nobody asked for costs nothing, and a renderer given
// only an RGBA8 plane never holds a float image of the frame.
//
// Every plane is width x height pixels of the frame (RenderOptions), rows top
// first, pixel (x, y) at data + y rowBytes + x bytesPerPixel. rowBytes may
// exceed a row (padding, or a window into a larger image). data and rowBytes
// must be multiples of 4, sizeBytes must hold the last row, and planes must
// not overlap: anything else is an Error before a byte is written.
#pragma once

#include "phongrast/export.h"

#include <cstddef>
#include <cstdint>

namespace phongrast {

struct Framebuffer;

enum class PixelFormat : std::uint8_t {
    // Four bytes a pixel, R G B A, each colour channel round(clamp(c, 0, 1) 255)
    // (PHONG_SPEC.md's 8-bit conversion, the bytes of the image files), A = 255.
    Rgba8,
    Bgra8,     // the same bytes in the order B G R A (many window systems' native order)
    // As Rgba8 and Bgra8 with each channel sRGB-encoded first (IEC 61966-2-1):
    // round(255 srgb(clamp(c, 0, 1))), what a display pipeline that expects
    // sRGB (an SDL texture, an _SRGB texture format) shows as intended.
    Rgba8Srgb,
    Bgra8Srgb,
    RgbFloat,  // three floats a pixel, linear and unclamped (Framebuffer::color's layout)
};

// Bytes of one pixel: 4 for the 8-bit formats, 12 for RgbFloat.
PHONGRAST_API std::size_t bytesPerPixel(PixelFormat format);
// "rgba8", "bgra8", "rgba8-srgb", "bgra8-srgb", "rgb-float".
PHONGRAST_API const char* pixelFormatName(PixelFormat format);

// One plane of caller memory. data == nullptr: the plane is not wanted.
struct PlaneView {
    void* data = nullptr;
    std::size_t rowBytes = 0;  // from the start of one row to the next
    std::size_t sizeBytes = 0; // what may be written from data on: at least (height - 1) rowBytes + width pixels
};

struct RenderTarget {
    PlaneView color;
    PixelFormat colorFormat = PixelFormat::Rgba8;
    PlaneView depth;       // float: window depth in [0, 1], 1 = far plane and background
    PlaneView triangleIds; // uint32: triangle index within its mesh + 1, 0 = background
    PlaneView objectIds;   // uint32: mesh index + 1, 0 = background

    bool empty() const { return !color.data && !depth.data && !triangleIds.data && !objectIds.data; }
};

// A target of one tightly packed colour plane (rowBytes = width pixels).
inline RenderTarget colorTarget(void* pixels, int width, int height, PixelFormat format = PixelFormat::Rgba8)
{
    RenderTarget t;
    t.colorFormat = format;
    t.color.data = pixels;
    t.color.rowBytes = std::size_t(width > 0 ? width : 0) * bytesPerPixel(format);
    t.color.sizeBytes = t.color.rowBytes * std::size_t(height > 0 ? height : 0);
    return t;
}

// Throws Error naming the plane and what is wrong when target cannot take a
// width x height frame (a plane too small, misaligned or overlapping another).
PHONGRAST_API void validateTarget(const RenderTarget& target, int width, int height);

// Views of all four planes of fb (RgbFloat colour), sized width x height.
PHONGRAST_API RenderTarget targetOf(Framebuffer& fb);

// Writes fb's planes into the target's planes, converting colour to its
// format: the same bytes a Renderer writes into the target directly, so the
// reference renderer's image can be compared with the fast path's in any
// format. The target must take an fb.width x fb.height frame.
PHONGRAST_API void copyToTarget(const Framebuffer& fb, const RenderTarget& target);

// The 8-bit value of one linear channel: uint8(clamp(c, 0, 1) 255 + 0.5), NaN -> 0.
inline std::uint8_t toByte(float c)
{
    const float v = c < 0.0f ? 0.0f : (c > 1.0f ? 1.0f : c);
    return static_cast<std::uint8_t>(v == v ? v * 255.0f + 0.5f : 0.0f);
}

// The sRGB-encoded 8-bit value of one linear channel: exactly
// round-half-up(255 srgb(clamp(c, 0, 1))) with srgb(c) = 12.92 c for
// c <= 0.0031308, else 1.055 c^(1/2.4) - 0.055, evaluated in double precision
// (through a table of the 255 floats at which the byte steps up); NaN -> 0.
PHONGRAST_API std::uint8_t toSrgbByte(float c);

} // namespace phongrast
