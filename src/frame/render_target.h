// What the tiles' write-out and copyToTarget share about the 8-bit formats.
#pragma once

#include "phongrast/target.h"

namespace phongrast {

inline bool isEightBit(PixelFormat f) { return f != PixelFormat::RgbFloat; }

// Where an 8-bit format puts R, G and B among a pixel's four bytes (alpha is
// always byte 3): offset[c] is channel c's byte, {2, 1, 0} when bgra, else
// {0, 1, 2}; and whether it encodes them as sRGB.
struct PixelLayout8 {
    int offset[3];
    bool bgra;
    bool srgb;
};

inline PixelLayout8 pixelLayout8(PixelFormat f)
{
    const bool bgra = f == PixelFormat::Bgra8 || f == PixelFormat::Bgra8Srgb;
    const bool srgb = f == PixelFormat::Rgba8Srgb || f == PixelFormat::Bgra8Srgb;
    return bgra ? PixelLayout8{{2, 1, 0}, true, srgb} : PixelLayout8{{0, 1, 2}, false, srgb};
}

} // namespace phongrast
