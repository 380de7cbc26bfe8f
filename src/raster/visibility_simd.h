// The visibility pass (KernelTable::rasterizeVisibility): coverage and the
// depth test, writing depth and slot, for deferred lighting to colour after.
#pragma once

#ifndef PHONGRAST_ISA_NAMESPACE
#error "include an ISA header (simd/vfloat*_*.h) before raster/visibility_simd.h"
#endif

#include "raster/coverage_simd.h"
#include "raster/depth_simd.h"
#include "raster/draw_bin_simd.h"
#include "raster/kernel_table.h"

#include <cstddef>
#include <cstdint>

namespace phongrast::PHONGRAST_ISA_NAMESPACE {

template<int W, SlotOrder O>
[[gnu::always_inline]] inline void windowVisibilityOf(const RasterTriangle& t, std::uint32_t slot,
                                                      TileBuffers& tile, const TileSpan& s, TileCounters& counters)
{
    static_assert(W >= kWindowSide && W % kWindowSide == 0, "whole rows of the window per vector");
    using F = vfloat<W>;
    using I = vint<W>;
    using B = vbool<W>;
    constexpr int kRows = W / kWindowSide; // window rows per vector
    const int wx = imin(s.x0, tile.width - kWindowSide), wy = imin(s.y0, tile.height - kWindowSide);
    // The window's four rows of four lie inside the tile (fitsWindow).
    PHONGRAST_DCHECK(wx >= 0 && wx + kWindowSide <= tile.stride);
    PHONGRAST_DCHECK(wy >= 0 && wy + kWindowSide <= tile.height);
    const std::int64_t originX = std::int64_t(tile.x0) + wx - t.minX, originY = std::int64_t(tile.y0) + wy - t.minY;
    const I i = I::iota() & I(kWindowSide - 1), j0 = srl(I::iota(), 2); // the lane's window column, row
    I laneS[3], threshold[3], vectorStep[3]; // vectorStep: the next kRows rows
    for (int e = 0; e < 3; ++e) {
        threshold[e] = I(laneThreshold(t, e, originX, originY));
        laneS[e] = I(stepX(t, e)) * i + I(stepY(t, e)) * j0;
        vectorStep[e] = I(stepY(t, e) * kRows);
    }
    const B inColumns = (i > I(s.x0 - wx - 1)) & (i < I(s.x1 - wx + 1));
    const F a(t.depth.a), b(t.depth.b), c(t.depth.c);
    const F row = c + a * toFloat(I(std::int32_t(originX)) + i);
    const std::size_t stride = std::size_t(tile.stride);
    const I slotLanes{std::int32_t(slot)};
    std::uint64_t covered = 0;
    for (int v = 0; v < kWindowSide / kRows; ++v) {
        const I j = j0 + I(v * kRows);
        B cov = inColumns & (j > I(s.y0 - wy - 1)) & (j < I(s.y1 - wy + 1));
        for (int e = 0; e < 3; ++e) {
            cov &= laneS[e] > threshold[e];
            laneS[e] = laneS[e] + vectorStep[e];
        }
        covered += unsigned(popcount(cov));
        const F z = clampDepth(row + b * toFloat(I(std::int32_t(originY)) + j));
        const std::size_t o = std::size_t(wy + v * kRows) * stride + std::size_t(wx);
        const F old = loadRows4(tile.depth + o, stride);
        const I oldSlot = loadRows4(tile.slot + o, stride);
        const B pass = cov & winsDepth<O, W>(z, old, slotLanes, oldSlot);
        storeRows4(tile.depth + o, stride, select(pass, z, old));
        storeRows4(tile.slot + o, stride, select(pass, slotLanes, oldSlot));
    }
    counters.pixelsCovered += covered;
}

template<int W, SlotOrder O>
[[gnu::always_inline]] inline void visibilityOf(const RasterTriangle& t, std::uint32_t slot, TileBuffers& tile,
                                                TileCounters& counters)
{
    using F = vfloat<W>;
    using I = vint<W>;
    TileSpan s;
    if (!clipToTile(t, tile, s)) return;
    const I slotLanes{std::int32_t(slot)};
    const DepthLanes<W> depth(t, tile);
    float* const depthPlane = tile.depth;
    std::uint32_t* const slotPlane = tile.slot;
    const std::size_t stride = std::size_t(tile.stride);
    if (hiddenByTileDepth<O>(t, tile, s, counters)) return;
    if constexpr (W >= kWindowSide) {
        if (fitsWindow(s, tile)) {
            windowVisibilityOf<W, O>(t, slot, tile, s, counters);
            afterTriangle<W>(t, tile, s);
            return;
        }
    }
    DepthColumn<W> column;
    // Branch-free: the tile's lines are in L1, rewriting them unchanged is
    // cheaper than mispredicting whether a tiny triangle won any pixel.
    walkCoverage<W, true>(t, tile, s, counters, [&](int x, int y, vbool<W> cov) {
        const std::size_t o = std::size_t(y) * stride + std::size_t(x);
        column.moveTo(depth, x);
        const F z = depth.atRow(column.row, depth.dy(y));
        const F old = F::load(depthPlane + o);
        const I oldSlot = I::load(slotPlane + o);
        const vbool<W> pass = cov & winsDepth<O, W>(z, old, slotLanes, oldSlot);
        select(pass, z, old).store(depthPlane + o);
        select(pass, slotLanes, oldSlot).store(slotPlane + o);
    });
    afterTriangle<W>(t, tile, s);
}

template<int W> void rasterizeVisibility(const TileBin& bin, TileBuffers& tile, TileCounters& counters)
{
    if constexpr (dcheck::kOn) dcheckTileLayout<W>(tile);
    // The per-triangle body is inlined into the bin loop and captures by
    // value: called per triangle, or reading its arguments through a
    // closure of references, the pass took 8% and 2.5% more instructions
    // (callgrind, avx2).
    withSlotOrder(bin.order, [&](auto order) {
        constexpr SlotOrder O = decltype(order)::value;
        const RasterTriangle* const* const triangles = bin.triangles;
        const std::uint32_t firstSlot = bin.firstSlot;
        TileBuffers* const t = &tile;
        TileCounters* const c = &counters;
        drawBin<W, O>(bin, tile, counters,
                         [triangles, firstSlot, t, c](std::uint32_t i) __attribute__((always_inline)) {
                             visibilityOf<W, O>(*triangles[i], firstSlot + i, *t, *c);
                         });
    });
}

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE
