// Fixed-point screen coordinates and the bounds that keep them from overflowing.
//
// Format: a pixel coordinate is stored as int32 in 1/256 pixel units ("24.8":
// kSubpixelBits = 8 fractional bits). Pixel (x, y) has its centre at
// (x + 1/2, y + 1/2), i.e. at subpixel (256 x + 128, 256 y + 128); y grows
// downwards from the top row.
//
// Bounds: clipping keeps every vertex inside the guard band |x|, |y| <=
// kGuardBandPixels (about 2^15 pixels), so a snapped coordinate fits in 24 bits
// (|v| < 2^23), an edge coefficient (a difference of two coordinates) in 25 bits
// (|A| < 2^24) and an edge function value A dx + B dy in 50 bits (< 2^49 + 2^49):
// edge functions are evaluated in int64 and cannot overflow. Images are at most
// kMaxImageSide = 16384 pixels a side, so the whole viewport lies in the band.
#pragma once

#include <cmath>
#include <cstdint>

namespace phongrast {

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int32_t kSubpixelScale = 1 << kSubpixelBits; // 256
inline constexpr std::int32_t kHalfPixel = kSubpixelScale / 2;    // 128
// Clipping bound in pixels, a little inside 2^15 so that rounding after the
// perspective division cannot push a snapped vertex past 2^23 subpixels.
inline constexpr float kGuardBandPixels = 32000.0f;
inline constexpr std::int32_t kMaxFixed = (1 << 23) - 1;

// Round to the nearest subpixel (ties to even: the default rounding mode,
// which std::lrint uses without a library call), clamped to the band.
inline std::int32_t snapToFixed(float pixels)
{
    float s = pixels * float(kSubpixelScale);
    if (!(s >= -float(kMaxFixed))) s = -float(kMaxFixed); // also catches NaN
    if (s > float(kMaxFixed)) s = float(kMaxFixed);
    return std::int32_t(std::lrint(s));
}

// floor(v / 256) for any sign: an arithmetic shift (C++20 defines >> on
// negative values as one).
inline std::int32_t floorToPixel(std::int32_t subpixels) { return subpixels >> kSubpixelBits; }

} // namespace phongrast
