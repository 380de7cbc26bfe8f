// The forward path (KernelTable::rasterizeAndShade): coverage, depth and
// lighting in one pass, for tiles whose triangles barely overlap.
#pragma once

#ifndef PHONGRAST_ISA_NAMESPACE
#error "include an ISA header (simd/vfloat*_*.h) before raster/forward_shading_simd.h"
#endif

#include "raster/coverage_simd.h"
#include "raster/depth_simd.h"
#include "raster/draw_bin_simd.h"
#include "raster/kernel_table.h"
#include "raster/pixels8_simd.h"
#include "shade/shade_inputs_simd.h"

#include <cstddef>
#include <cstdint>

namespace phongrast::PHONGRAST_ISA_NAMESPACE {

// A span that fits the tiny-triangle window (coverage_simd.h): its pixels
// tested, depth-tested and lit in W / 4-row vectors of it, the same floats
// reaching the depth test and the lighting as on the row walk.
template<Shading S, int W, SlotOrder O, bool C, bool P>
[[gnu::always_inline]] inline void windowShadeOf(const RasterTriangle& t, const ShadeParams& p, std::uint32_t slot,
                                                 TileBuffers& tile, const TileSpan& s, ShadeInputs<W>& in,
                                                 LightingCache<W>& lighting, vint<W> flat8, TileCounters& counters)
{
    using F = vfloat<W>;
    using I = vint<W>;
    const Window w = windowOf(t, tile, s);
    const I i = windowColumn<W>();
    const F dx = toFloat(I(std::int32_t(w.originX)) + i);
    const F b(t.depth.b);
    const F row = F(t.depth.c) + F(t.depth.a) * dx;
    const std::size_t stride = std::size_t(tile.stride);
    const I slotLanes{std::int32_t(slot)};
    std::uint64_t shaded = 0;
    walkWindow<W>(t, tile, s, w, counters, [&](std::size_t o, I j, vbool<W> cov) __attribute__((always_inline)) {
        const F dy = toFloat(I(std::int32_t(w.originY)) + j);
        const F z = clampDepth(row + b * dy);
        const F old = loadRows4(tile.depth + o, stride);
        const I oldSlot = loadRows4(tile.slot + o, stride);
        const vbool<W> pass = cov & winsDepth<O, W>(z, old, slotLanes, oldSlot);
        if (none(pass)) return;
        storeRows4Where(pass, tile.depth + o, stride, z, old);
        storeRows4Where(pass, tile.slot + o, stride, slotLanes, oldSlot);
        in.dx = dx;
        in.dy = dy;
        if constexpr (S == Shading::Phong) {
            in.px = toFloat(I(tile.x0 + w.wx) + i) + F(0.5f);
            in.py = toFloat(I(tile.y0 + w.wy) + j) + F(0.5f);
            in.depth = z;
        }
        if constexpr (P) storeRows4Where(pass, tile.pixels8 + o, stride, flat8, loadRows4(tile.pixels8 + o, stride));
        else storeColorRows4<W>(tile, o, stride, pass, shadeInputs<S, W, C>(in, lighting.template forShading<S>(p)));
        shaded += std::uint64_t(popcount(pass));
    });
    counters.pixelsShaded += shaded;
}

// P: into tile.pixels8, which only flat colours are drawn into (packed
// once per triangle, flat8).
template<Shading S, int W, SlotOrder O, bool C, bool P>
void rasterizeAndShadeAs(const RasterTriangle& t, const ShadeParams& p, std::uint32_t slot, TileBuffers& tile,
                         TileCounters& counters)
{
    static_assert(!P || S == Shading::Flat);
    using F = vfloat<W>;
    using I = vint<W>;
    TileSpan s;
    if (!clipToTile(t, tile, s)) return;
    const I slotLanes{std::int32_t(slot)};
    const DepthLanes<W> depth(t, tile);
    if (hiddenByTileDepth<O>(t, tile, s, counters)) return;
    ShadeInputs<W> in;
    broadcastInputs<S, W, C>(t, in); // once per triangle, not per vector
    LightingCache<W> lighting;    // prepared at the first pixel lit
    I flat8(std::int32_t(0));
    if constexpr (P) flat8 = packPixels8(in.flat.x, in.flat.y, in.flat.z, tile.bgra8);
    if constexpr (W >= kWindowSide) {
        if (fitsWindow(s, tile)) {
            windowShadeOf<S, W, O, C, P>(t, p, slot, tile, s, in, lighting, flat8, counters);
            afterTriangle<W>(t, tile, s);
            return;
        }
    }
    LaneTally<W> shaded;
    DepthColumn<W> column;
    // The planes read from a copy: the intrinsics' stores may alias any
    // object, tile's pointers and stride included, which would otherwise be
    // loaded again after every store of the walk. (The window's few
    // vectors gain nothing from one: instruction counts even.)
    const TileBuffers planes = tile;
    walkCoverage<W>(t, tile, s, counters, [&](int x, int y, vbool<W> cov) {
        const std::size_t o = std::size_t(y) * std::size_t(planes.stride) + std::size_t(x);
        column.moveTo(depth, x);
        const F dx = column.dx;
        const float dy = depth.dy(y);
        const F z = depth.atRow(column.row, dy);
        const F old = F::load(planes.depth + o);
        const I oldSlot = I::load(planes.slot + o);
        const vbool<W> pass = cov & winsDepth<O, W>(z, old, slotLanes, oldSlot);
        // A flat colour costs less to store unchanged than a mispredicted
        // branch on the depth test (an edge's rows, a hidden layer's).
        if constexpr (S != Shading::Flat) {
            if (none(pass)) return;
        }
        storeWhere(pass, planes.depth + o, z, old);
        storeWhere(pass, planes.slot + o, slotLanes, oldSlot);
        in.dx = dx;
        in.dy = F(dy);
        if constexpr (S == Shading::Phong)
            setPixels(in, toFloat(I(planes.x0 + x) + I::iota()), float(planes.y0 + y), z);
        if constexpr (P) storeWhere(pass, planes.pixels8 + o, flat8, I::load(planes.pixels8 + o));
        else storeColor<W>(planes, o, pass, shadeInputs<S, W, C>(in, lighting.template forShading<S>(p)));
        shaded.add(pass);
    });
    counters.pixelsShaded += shaded.total();
    afterTriangle<W>(t, tile, s);
}

// AnyColored: some of bin.params has vertexColors (a separate instantiation,
// so that a tile without them runs the code it always ran). Pixels8: every
// triangle is flat, into tile.pixels8.
template<int W, bool AnyColored, bool Pixels8 = false>
void rasterizeAndShadeOf(const TileBin& bin, TileBuffers& tile, TileCounters& counters)
{
    withSlotOrder(bin.order, [&](auto order) {
        constexpr SlotOrder O = decltype(order)::value;
        const RasterTriangle* const* const triangles = bin.triangles;
        const ShadeParams* const* const params = bin.params;
        const std::uint32_t firstSlot = bin.firstSlot;
        TileBuffers* const t = &tile;
        TileCounters* const c = &counters;
        drawBin<W, O>(bin, tile, counters,
                         [triangles, params, firstSlot, t, c](std::uint32_t i) __attribute__((always_inline)) {
                             const ShadeParams& p = *params[i];
                             if constexpr (Pixels8) {
                                 PHONGRAST_DCHECK(p.shading == Shading::Flat);
                                 rasterizeAndShadeAs<Shading::Flat, W, O, false, true>(*triangles[i], p,
                                                                                       firstSlot + i, *t, *c);
                             } else {
                                 withShadingOf<AnyColored>(p, [&](auto s, auto colored) {
                                     rasterizeAndShadeAs<decltype(s)::value, W, O, decltype(colored)::value, false>(
                                         *triangles[i], p, firstSlot + i, *t, *c);
                                 });
                             }
                         });
    });
}

template<int W> void rasterizeAndShade(const TileBin& bin, TileBuffers& tile, TileCounters& counters)
{
    if constexpr (dcheck::kOn) dcheckTileLayout<W>(tile);
    if (tile.pixels8) rasterizeAndShadeOf<W, false, true>(bin, tile, counters);
    else if (bin.vertexColors) rasterizeAndShadeOf<W, true>(bin, tile, counters);
    else rasterizeAndShadeOf<W, false>(bin, tile, counters);
}

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE
