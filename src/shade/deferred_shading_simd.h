// Deferred lighting of a tile (KernelTable::shadeTile), after the visibility
// pass: each visible pixel lit once, from the triangle its slot names.
#pragma once

#ifndef PHONGRAST_ISA_NAMESPACE
#error "include an ISA header (simd/vfloat*_*.h) before shade/deferred_shading_simd.h"
#endif

#include "raster/kernel_table.h"
#include "raster/tile_checks_simd.h"
#include "shade/shade_inputs_simd.h"

#include <cstddef>
#include <cstdint>

namespace phongrast::PHONGRAST_ISA_NAMESPACE {

// Lights the vectors of tile row y from x on while every drawn pixel of
// each belongs to t (given `slot`): a run of one triangle, which is most of
// a tile's vectors. Returns the x where the run stops (a vector with another
// triangle's pixels, or the row's end). The run's constants stay in this
// loop: t's inputs broadcast once, the lighting inlined (flatten), no
// per-vector dispatch.
template<Shading S, int W, bool C>
[[gnu::flatten]] int shadeRun(const RasterTriangle& t, std::uint32_t slot, const LightingLanes<W>& lighting,
                              const TileBuffers& tile, int x, int y, TileCounters& counters)
{
    using I = vint<W>;
    using B = vbool<W>;
    ShadeInputs<W> in;
    broadcastInputs<S, W, C>(t, in);
    in.dy = vfloat<W>(float(tile.y0 + y - t.minY));
    const int offsetX = tile.x0 - t.minX; // dx as DepthLanes::dx computes it
    const I mine{std::int32_t(slot)};
    const std::size_t row = std::size_t(y) * std::size_t(tile.stride);
    std::uint64_t shaded = 0;
    for (; x < tile.width; x += W) {
        const std::size_t o = row + std::size_t(x);
        const I slots = I::load(tile.slot + o);
        const B active = slots != I(0);
        if (any(active & (slots != mine))) break;
        if (none(active)) continue;
        if constexpr (dcheck::kOn) dcheckInBox(t, bits(active), tile.x0 + x, tile.y0 + y);
        in.dx = toFloat(I(offsetX + x) + I::iota());
        if constexpr (S == Shading::Phong)
            setPixels(in, toFloat(I(tile.x0 + x) + I::iota()), float(tile.y0 + y), vfloat<W>::load(tile.depth + o));
        storeColor<W>(tile, o, active, shadeInputs<S, W, C>(in, lighting));
        shaded += std::uint64_t(popcount(active));
    }
    counters.pixelsShaded += shaded;
    return x;
}

// Deferred lighting of a whole tile, one vector of W pixels at a time: a
// vector whose pixels all belong to one triangle is lit from that triangle's
// broadcast data; otherwise its lanes' triangles are blended in
// (shadeBlended), and lanes are lit together per distinct ShadeParams
// (material and shading). AnyColored: some triangle's ShadeParams has
// vertexColors (a separate instantiation, so that a tile without them runs
// the code it always ran).
template<int W, bool AnyColored>
void shadeTileOf(const RasterTriangle* const* bySlot, const ShadeParams* const* paramsBySlot, TileBuffers& tile,
                 TileCounters& counters)
{
    using I = vint<W>;
    using B = vbool<W>;
    if constexpr (dcheck::kOn) dcheckTileLayout<W>(tile);
    alignas(64) std::int32_t laneBit[W];
    for (int k = 0; k < W; ++k) laneBit[k] = std::int32_t(1u << k);
    const I laneBits = I::load(laneBit);
    LightingCache<W> lighting;
    for (int y = 0; y < tile.height; ++y) {
        const std::size_t row = std::size_t(y) * std::size_t(tile.stride);
        for (int x = 0; x < tile.width;) {
            const std::size_t o = row + std::size_t(x);
            const I slots = I::load(tile.slot + o);
            const B active = slots != I(0);
            if (none(active)) {
                x += W;
                continue;
            }
            const unsigned activeBits = bits(active);
            alignas(64) std::uint32_t slot[W];
            slots.store(slot);
            const std::uint32_t s0 = slot[__builtin_ctz(activeBits)];
            if (none(active & (slots != I(std::int32_t(s0))))) {
                const ShadeParams& p = *paramsBySlot[s0 - 1];
                const LightingLanes<W>& lanes = lighting.of(p);
                x = withShadingOf<AnyColored>(p, [&](auto s, auto c) {
                    return shadeRun<decltype(s)::value, W, decltype(c)::value>(*bySlot[s0 - 1], s0, lanes, tile, x, y,
                                                                                counters);
                });
                continue;
            }
            counters.pixelsShaded += std::uint64_t(popcount(active));
            if constexpr (dcheck::kOn)
                for (int k = 0; k < W && x + k < tile.width; ++k)
                    if (slot[k]) dcheckInBox(*bySlot[slot[k] - 1], 1u, tile.x0 + x + k, tile.y0 + y);
            const ShadeParams* params[W];
            for (int k = 0; k < W; ++k) params[k] = slot[k] ? paramsBySlot[slot[k] - 1] : nullptr;
            const I px = I(tile.x0 + x) + I::iota();
            unsigned todo = activeBits;
            while (todo) {
                const ShadeParams* p = params[__builtin_ctz(todo)];
                unsigned group = 0;
                for (int k = 0; k < W; ++k)
                    if (params[k] == p) group |= 1u << k;
                group &= todo;
                const B mask = (I(std::int32_t(group)) & laneBits) != I(0);
                const LightingLanes<W>& lanes = lighting.of(*p);
                storeColor<W>(tile, o, mask, withShadingOf<AnyColored>(*p, [&](auto s, auto c) {
                                  return shadeBlended<decltype(s)::value, W, decltype(c)::value>(
                                      bySlot, slots, slot, group, lanes, px, tile.y0 + y,
                                      vfloat<W>::load(tile.depth + o));
                              }));
                todo &= ~group;
            }
            x += W;
        }
    }
}

template<int W>
void shadeTile(const RasterTriangle* const* bySlot, const ShadeParams* const* paramsBySlot, TileBuffers& tile,
               TileCounters& counters, bool vertexColors)
{
    if (vertexColors) shadeTileOf<W, true>(bySlot, paramsBySlot, tile, counters);
    else shadeTileOf<W, false>(bySlot, paramsBySlot, tile, counters);
}

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE
