// The tile kernels' bounds, checked in builds with the hot paths' checks on
// (debug/dcheck.h) and compiled to nothing otherwise: each call sits under
// `if constexpr (dcheck::kOn)`, so a release build instantiates none.
// Whole-vector loads and stores are unchecked by AddressSanitizer and a slot
// naming the wrong record stays inside some buffer, so these are what sees
// such a fault.
#pragma once

#ifndef PHONGRAST_ISA_NAMESPACE
#error "include an ISA header (simd/vfloat*_*.h) before raster/tile_checks_simd.h"
#endif

#include "debug/dcheck.h"
#include "pipeline/frame_data.h"
#include "raster/kernel_table.h"

namespace phongrast::PHONGRAST_ISA_NAMESPACE {

// A tile's planes as the kernels walk them: rows of whole vectors of W
// pixels, so the stride must be a multiple of W and hold the tile's width.
template<int W> [[gnu::always_inline]] inline void dcheckTileLayout(const TileBuffers& tile)
{
    PHONGRAST_DCHECK_EQ(tile.stride % W, 0);
    PHONGRAST_DCHECK(tile.width >= 1 && tile.width <= tile.stride);
    PHONGRAST_DCHECK_GE(tile.height, 1);
}

// A vector of W pixels at tile-local (x, y) (coverage_simd.h's layout): it
// starts at a multiple of W and stays inside its row's storage, on a row of
// the tile.
template<int W> [[gnu::always_inline]] inline void dcheckVector(const TileBuffers& tile, int x, int y)
{
    PHONGRAST_DCHECK_EQ(x % W, 0);
    PHONGRAST_DCHECK_GE(x, 0);
    PHONGRAST_DCHECK_LE(x + W, tile.stride);
    PHONGRAST_DCHECK_GE(y, 0);
    PHONGRAST_DCHECK_LT(y, tile.height);
}

// Deferred lighting reads a pixel's triangle through its slot: the pixels
// of `lanes` (bit k: image pixel (x + k, y)) that the slot gives to t lie in
// t's box, or the slot names the wrong record.
[[gnu::always_inline]] inline void dcheckInBox(const RasterTriangle& t, unsigned lanes, int x, int y)
{
    if (lanes == 0) return;
    PHONGRAST_DCHECK_GE(x + __builtin_ctz(lanes), t.minX);
    PHONGRAST_DCHECK_LE(x + 31 - __builtin_clz(lanes), t.maxX);
    PHONGRAST_DCHECK_GE(y, t.minY);
    PHONGRAST_DCHECK_LE(y, t.maxY);
}

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE
