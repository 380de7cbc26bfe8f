// What an image writer is handed: a width x height array of pixels of one
// channel type, with the strides between pixels and rows, and how the file
// should label it. The image files (image_io.cpp) build these from a
// RenderTarget's planes; each file format's writer only stores them.
//
// Plain data only: it also crosses into the OpenImageIO module
// (oiio_file_writer.h), which shares no other type with the library.
#pragma once

#include <cstddef>

namespace phongrast {

enum class PixelType { UInt8, UInt16, UInt32, Float };

struct ImagePixels {
    int width = 0, height = 0;
    int channels = 0;      // 1 (depth), 2 (ids) or 3 (colour)
    PixelType type = PixelType::UInt8;
    const void* data = nullptr;
    std::ptrdiff_t pixelBytes = 0; // from one pixel to the next (>= channels x the type's size)
    std::ptrdiff_t rowBytes = 0;   // from one row to the next
    bool srgb = false;             // 8-bit colour that is sRGB-encoded: the file says so
    bool ids = false;              // two channels named "triangle" and "object"
};

inline std::size_t bytesOf(PixelType type)
{
    switch (type) {
    case PixelType::UInt8: return 1;
    case PixelType::UInt16: return 2;
    case PixelType::UInt32:
    case PixelType::Float: break;
    }
    return 4;
}

} // namespace phongrast
