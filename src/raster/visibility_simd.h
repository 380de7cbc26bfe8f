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
    using F = vfloat<W>;
    using I = vint<W>;
    const Window w = windowOf(t, tile, s);
    const F a(t.depth.a), b(t.depth.b), c(t.depth.c);
    const F row = c + a * toFloat(I(std::int32_t(w.originX)) + windowColumn<W>());
    const std::size_t stride = std::size_t(tile.stride);
    const I slotLanes{std::int32_t(slot)};
    walkWindow<W>(t, tile, s, w, counters, [&](std::size_t o, I j, vbool<W> cov) __attribute__((always_inline)) {
        const F z = clampDepth(row + b * toFloat(I(std::int32_t(w.originY)) + j));
        const F old = loadRows4(tile.depth + o, stride);
        const I oldSlot = loadRows4(tile.slot + o, stride);
        const vbool<W> pass = cov & winsDepth<O, W>(z, old, slotLanes, oldSlot);
        // A blend and whole stores, not storeRows4Where: masked stores here
        // measured slower on sphere:1000000's deferred frames (README,
        // Performance). Perhaps as the next tiny triangle soon reloads the
        // window, which a masked store may not forward to.
        storeRows4(tile.depth + o, stride, select(pass, z, old));
        storeRows4(tile.slot + o, stride, select(pass, slotLanes, oldSlot));
    });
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
        storeWhere(pass, depthPlane + o, z, old);
        storeWhere(pass, slotPlane + o, slotLanes, oldSlot);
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
