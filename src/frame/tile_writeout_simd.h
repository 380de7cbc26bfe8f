// The SIMD form of the tiles' write-out (KernelTable::packColorFloat,
// packColor8, packIds): a tile row of each plane in the render target's
// format, next to its scalar definition in frame/render_target.cpp
// (copyToTarget, toByte).
#pragma once

#ifndef PHONGRAST_ISA_NAMESPACE
#error "include an ISA header (simd/vfloat*_*.h) before frame/tile_writeout_simd.h"
#endif

#include "raster/kernel_table.h"
#include "raster/pixels8_simd.h"
#include "raster/tile_checks_simd.h"
#include "simd/vmath.h"

#include <cstddef>
#include <cstdint>

namespace phongrast::PHONGRAST_ISA_NAMESPACE {

// The tile write-out's row packers (KernelTable::packColorFloat, packColor8,
// packIds). The planes' stride is a multiple of 16, so whole vectors stay
// inside a row (the colour planes' unwritten floats past the tile width are
// selected away or land past the row's end in the output row, which holds the
// width rounded up to 16).
template<int W>
void packColorFloat(const TileBuffers& tile, int y, const float background[3], float* color)
{
    if constexpr (dcheck::kOn) dcheckTileLayout<W>(tile);
    PHONGRAST_DCHECK(y >= 0 && y < tile.height);
    using F = vfloat<W>;
    using I = vint<W>;
    const F backgroundR(background[0]), backgroundG(background[1]), backgroundB(background[2]);
    const std::size_t row = std::size_t(y) * std::size_t(tile.stride);
    for (int x = 0; x < tile.width; x += W) {
        const std::size_t o = row + std::size_t(x);
        const vbool<W> empty = I::load(tile.slot + o) == I(0);
        storeTriples(color + 3 * x, select(empty, backgroundR, F::load(tile.red + o)),
                     select(empty, backgroundG, F::load(tile.green + o)), select(empty, backgroundB, F::load(tile.blue + o)));
    }
}

template<int W>
void packColor8(const TileBuffers& tile, int y, std::uint32_t background, bool bgra, std::uint32_t* pixels)
{
    if constexpr (dcheck::kOn) dcheckTileLayout<W>(tile);
    PHONGRAST_DCHECK(y >= 0 && y < tile.height);
    using F = vfloat<W>;
    using I = vint<W>;
    const I backgroundPixel{std::int32_t(background)};
    const std::size_t row = std::size_t(y) * std::size_t(tile.stride);
    // Locals, not tile's members: the stores may alias those and would reload them.
    const std::uint32_t* const slots = tile.slot;
    const int width = tile.width;
    if (tile.pixels8) {
        // The forward pass packed them, in this layout (drawTile asks it to).
        PHONGRAST_DCHECK(tile.bgra8 == bgra);
        const std::uint32_t* const packed = tile.pixels8;
        for (int x = 0; x < width; x += W) {
            const std::size_t o = row + std::size_t(x);
            const vbool<W> empty = I::load(slots + o) == I(0);
            select(empty, backgroundPixel, I::load(packed + o)).store(pixels + x);
        }
        return;
    }
    // The planes in byte order, once per row rather than a choice per vector.
    const float* const byte0 = bgra ? tile.blue : tile.red;
    const float* const byte1 = tile.green;
    const float* const byte2 = bgra ? tile.red : tile.blue;
    for (int x = 0; x < width; x += W) {
        const std::size_t o = row + std::size_t(x);
        const vbool<W> empty = I::load(slots + o) == I(0);
        const I pixel = packPixels8(F::load(byte0 + o), F::load(byte1 + o), F::load(byte2 + o), false);
        select(empty, backgroundPixel, pixel).store(pixels + x);
    }
}

template<int W>
void packIds(const TileBuffers& tile, int y, const std::uint32_t* idOfSlot, std::uint32_t* ids)
{
    if constexpr (dcheck::kOn) dcheckTileLayout<W>(tile);
    PHONGRAST_DCHECK(y >= 0 && y < tile.height);
    using I = vint<W>;
    const std::size_t row = std::size_t(y) * std::size_t(tile.stride);
    for (int x = 0; x < tile.width; x += W) {
        const I slots = I::load(tile.slot + (row + std::size_t(x)));
        // Mostly one triangle's pixels: a broadcast then, gathers (slow on
        // some CPUs, microcoded) only for mixed vectors.
        alignas(64) std::uint32_t first[W];
        slots.store(first);
        if (all(slots == I(std::int32_t(first[0])))) I(std::int32_t(idOfSlot[first[0]])).store(ids + x);
        else gather(idOfSlot, slots).store(ids + x);
    }
}

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE
