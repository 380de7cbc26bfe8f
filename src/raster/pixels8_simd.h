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

// toByte bit for bit: c clamped to [0, 1] with NaN to 0 (which toByte maps
// to 0 as well: max returns its second operand on NaN), then c 255 + 0.5 as
// a multiply and an add (never madd), truncated.
template<int W> inline vint<W> toBytes(vfloat<W> c)
{
    using F = vfloat<W>;
    const F v = min(max(c, F(0.0f)), F(1.0f));
    return toInt(v * F(255.0f) + F(0.5f));
}

// The pixels of colours r, g, b: channel c's byte shifted left by shift[c]
// bits, alpha 255 in the top byte.
template<int W> inline vint<W> packPixels8(vfloat<W> r, vfloat<W> g, vfloat<W> b, const int shift[3])
{
    using I = vint<W>;
    return (toBytes(r) << shift[0]) | (toBytes(g) << shift[1]) | (toBytes(b) << shift[2]) |
           I(std::int32_t(0xff000000u));
}

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE
