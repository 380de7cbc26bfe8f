// Colours as 8-bit pixels, lane by lane: the SIMD form of toByte
// (phongrast/target.h) and of the pixel that frame/render_target.cpp's
// copyToTarget packs from it, for the tile write-out (packColor8) and for the
// forward pass into 8-bit pixels (TileBuffers::pixels8).
#pragma once

#ifndef PHONGRAST_ISA_NAMESPACE
#error "include an ISA header (simd/vfloat*_*.h) before raster/pixels8_simd.h"
#endif

#include "simd/vmath.h"

#include <cstdint>

namespace phongrast::PHONGRAST_ISA_NAMESPACE {

// toByte bit for bit, for packBytes to saturate: c clamped to at most 1,
// then c 255 + 0.5 as a multiply and an add (never madd), truncated. The
// clamp at 0 is the pack's: truncation gives at most 0 below it, and NaN
// stays NaN through min with c second (x86 returns the second operand on
// NaN), which converts to 0x80000000, saturated to 0 as toByte maps NaN. At
// W = 1 the conversion is C++'s, defined in range only: clamped both ways.
template<int W> inline vint<W> toBytes(vfloat<W> c)
{
    using F = vfloat<W>;
    const F v = W == 1 ? min(max(c, F(0.0f)), F(1.0f)) : min(F(1.0f), c);
    return toInt(v * F(255.0f) + F(0.5f));
}

// The pixels of colours r, g, b with alpha 255 in the top byte: bytes R, G,
// B, A from the lowest, or B, G, R, A when bgra (the two 8-bit layouts,
// frame/render_target.h's pixelLayout8).
template<int W> inline vint<W> packPixels8(vfloat<W> r, vfloat<W> g, vfloat<W> b, bool bgra)
{
    using I = vint<W>;
    const I red = toBytes(r), green = toBytes(g), blue = toBytes(b), alpha(255);
    if constexpr (W == 1) {
        // In range already (toBytes clamps both ways at W = 1): shifts, not
        // packBytes's clamps again, which made the scalar packer 30% slower.
        const I first = bgra ? blue : red, third = bgra ? red : blue;
        return first | green << 8 | third << 16 | alpha << 24;
    } else {
        return bgra ? packBytes(blue, green, red, alpha) : packBytes(red, green, blue, alpha);
    }
}

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE
