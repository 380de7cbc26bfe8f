// Depth in SIMD lanes, bit-identical to depthAt (geometry/triangle_setup.h):
// z = (c + a dx) + b dy with separate multiplies and adds (never madd),
// dx = x - minX, dy = y - minY exactly converted to float, clamped with the
// reference's comparisons; the depth test is winsDepth's, exact in the visit
// order the caller states; and the depth bounds of the tile and of its
// blocks, which let a tile skip triangles hidden behind everything it holds
// where they lie.
#pragma once

#ifndef PHONGRAST_ISA_NAMESPACE
#error "include an ISA header (simd/vfloat*_*.h) before raster/depth_simd.h"
#endif

#include "raster/coverage_simd.h"
#include "raster/kernel_table.h"
#include "simd/vmath.h"

#include <cstddef>
#include <cstdint>

namespace phongrast::PHONGRAST_ISA_NAMESPACE {

// depthAt()'s clamp, with the reference's comparisons: max(a, b) is
// a > b ? a : b and min(a, b) is a < b ? a : b in every ISA (x86's maxps and
// minps to the letter), so with the constant first, 0 > z ? 0 : z keeps a
// NaN and -0 as depthAt's z < 0 ? 0 : z does, and likewise at 1. One
// instruction each instead of a compare and a blend.
template<int W> inline vfloat<W> clampDepth(vfloat<W> z)
{
    using F = vfloat<W>;
    return min(F(1.0f), max(F(0.0f), z));
}

// depthAt() for W pixels of a triangle, bit for bit, its coefficients
// broadcast once into locals (stores to the tile's float planes could alias
// the triangle's floats, so reading them through t would reload them for
// every vector).
template<int W> struct DepthLanes {
    vfloat<W> a, b, c;
    int offsetX, offsetY; // tile origin - box origin
    DepthLanes(const RasterTriangle& t, const TileBuffers& tile)
        : a(t.depth.a), b(t.depth.b), c(t.depth.c), offsetX(tile.x0 - t.minX), offsetY(tile.y0 - t.minY)
    {
    }
    vfloat<W> dx(int x) const { return toFloat(vint<W>(offsetX + x) + vint<W>::iota()); }
    float dy(int y) const { return float(offsetY + y); }
    // In two steps, the first shared by the rows of one column of vectors:
    // row(dx) = c + a dx, then (c + a dx) + b dy, clamped.
    vfloat<W> row(vfloat<W> dx) const { return c + a * dx; }
    vfloat<W> atRow(vfloat<W> row, float dy) const { return clampDepth(row + b * vfloat<W>(dy)); }
};

// dx and the depth row of the column of vectors at tile-local x, kept while
// consecutive visits stay in that column (walkCoverage visits a column's rows
// in turn).
template<int W> struct DepthColumn {
    int x = -1;
    vfloat<W> dx{0.0f}, row{0.0f};
    void moveTo(const DepthLanes<W>& depth, int column)
    {
        if (column == x) return;
        x = column;
        dx = depth.dx(column);
        row = depth.row(dx);
    }
};

// A lower bound of the depths depthAt() gives t at the pixel centres of span s.
inline float depthLowerBound(const RasterTriangle& t, const TileBuffers& tile, const TileSpan& s)
{
    const int ox = tile.x0 - t.minX, oy = tile.y0 - t.minY;
    return phongrast::depthLowerBound(t, ox + s.x0, oy + s.y0, ox + s.x1, oy + s.y1);
}

// The depth test for a visit order (SlotOrder), each exact for its order: a
// pixel's winner is the least depth, ties to the lowest slot (the first
// submitted), as the reference's "less" in submission order gives. In
// ascending order that is "less"; in descending order a tie goes to the one
// drawn later, "less or equal", and below the cleared 1; in any order a tie
// compares the slots, where the background's 0 is never beaten, so depth 1
// (the far plane, clamped) stays background as under "less". The last costs
// two more operations on the chain from one triangle's stores to the next
// one's loads: 5-10% of a frame of small meshes.
template<SlotOrder O, int W> inline vbool<W> winsDepth(vfloat<W> z, vfloat<W> old, vint<W> slot, vint<W> oldSlot)
{
    if constexpr (O == SlotOrder::Ascending) return z < old;
    else if constexpr (O == SlotOrder::Descending) return (z <= old) & (z < vfloat<W>(1.0f));
    else return (z < old) | ((z == old) & (slot < oldSlot));
}

// Whether a triangle whose depths are all at least lo can win no pixel of a
// tile whose stored depths are all at most bound: lo at the bound suffices
// in ascending order (a tie loses under "less"), else lo must lie beyond it.
template<SlotOrder O> inline bool behindBound(float lo, float bound)
{
    if constexpr (O == SlotOrder::Ascending) return lo >= bound;
    else return lo > bound;
}

// True when t cannot win a pixel of the tile (counted), by its depths there:
// behind the tile's bound, or behind the bounds of the blocks its span
// touches.
template<SlotOrder O>
inline bool hiddenByTileDepth(const RasterTriangle& t, const TileBuffers& tile, const TileSpan& s,
                              TileCounters& counters)
{
    const float bound = depthBoundOver(tile, s.x0, s.y0, s.x1, s.y1);
    if (!(bound < 1.0f)) return false;
    if (!behindBound<O>(depthLowerBound(t, tile, s), bound)) return false;
    ++counters.hiddenByTileDepth;
    return true;
}

// The tile's depth bound from its planes, once every pixel of it has a
// triangle: the largest stored depth (stored depths only decrease, so a bound
// stays valid as later triangles are drawn). Taken after
// a triangle that covers the whole tile (every pixel then has one: it or a
// nearer one), while the tile has no bound yet, and every kBoundEvery
// triangles of a bin, so that a dense mesh's tiles get one too (no one of
// their triangles covers a tile) and it tightens as nearer surfaces arrive.
// The pixel loops carry no bookkeeping. The depth plane alone tells whether
// every pixel has a triangle: an empty pixel holds the cleared 1, and no
// depth test stores 1 (boundTileBlocks), so a largest depth of 1 means an
// empty pixel, and the scan stops at the first row that has one.
inline constexpr std::size_t kBoundEvery = 256;

template<int W> inline void boundTileDepth(TileBuffers& tile)
{
    if constexpr (dcheck::kOn) dcheckTileLayout<W>(tile);
    using F = vfloat<W>;
    // Whole vectors of the row, then the lanes of a last one inside the tile
    // (the plane's padding holds the cleared 1).
    const int whole = tile.width / W * W;
    const vbool<W> inLast = firstLanes(tile.width - whole);
    F deepest(0.0f), deepest2(0.0f); // two chains of max
    for (int y = 0; y < tile.height; ++y) {
        const float* row = tile.depth + std::size_t(y) * std::size_t(tile.stride);
        int x = 0;
        for (; x + 2 * W <= whole; x += 2 * W) {
            deepest = max(deepest, F::load(row + x));
            deepest2 = max(deepest2, F::load(row + x + W));
        }
        if (x < whole) deepest = max(deepest, F::load(row + x));
        if (whole < tile.width) deepest = select(inLast, max(deepest, F::load(row + whole)), deepest);
        if (any(max(deepest, deepest2) >= F(1.0f))) return;
        if constexpr (dcheck::kOn)
            for (int k = 0; k < tile.width; ++k)
                PHONGRAST_DCHECK_NE(tile.slot[std::size_t(y) * std::size_t(tile.stride) + std::size_t(k)], 0u);
    }
    alignas(64) float lane[W];
    max(deepest, deepest2).store(lane);
    float bound = 0.0f;
    for (int k = 0; k < W; ++k) bound = lane[k] > bound ? lane[k] : bound;
    if (bound < tile.maxDepth) tile.maxDepth = bound;
}

// The block bounds (TileBuffers::blockDepth), for a tile that boundTileDepth
// could not bound as a whole: a full pass over its planes, taken once, when
// triangles that such bounds may skip are still to come (the back faces
// after a closed mesh's front faces, drawBin). Each is the largest depth in
// its block, 1 if a pixel of it is empty; like the tile's bound it stays
// valid as stored depths never increase (a tie may change a pixel's slot,
// never raise its depth). The depth plane alone tells: an empty pixel holds
// the cleared 1, and no depth test stores 1 (winsDepth: each form needs a
// depth below the stored one, or below 1).
template<int W> inline void boundTileBlocks(TileBuffers& tile)
{
    if constexpr (dcheck::kOn) dcheckTileLayout<W>(tile);
    using F = vfloat<W>;
    const int columns = boundBlockColumns(tile.width);
    for (int by = 0; by * kBoundBlockSide < tile.height; ++by) {
        float* bound = tile.blockDepth + std::size_t(by) * std::size_t(columns);
        for (int bx = 0; bx < columns; ++bx) bound[bx] = 0.0f;
        const int y0 = by * kBoundBlockSide, y1 = imin(y0 + kBoundBlockSide, tile.height);
        for (int x = 0; x < tile.width; x += W) {
            F deepest(0.0f);
            for (int y = y0; y < y1; ++y) {
                const std::size_t o = std::size_t(y) * std::size_t(tile.stride) + std::size_t(x);
                deepest = max(deepest, F::load(tile.depth + o));
                if constexpr (dcheck::kOn)
                    for (int k = 0; k < W && x + k < tile.width; ++k)
                        PHONGRAST_DCHECK_EQ(tile.slot[o + std::size_t(k)] == 0, tile.depth[o + std::size_t(k)] == 1.0f);
            }
            alignas(64) float lane[W];
            deepest.store(lane);
            for (int k = 0; k < W && x + k < tile.width; ++k) {
                float& b = bound[(x + k) / kBoundBlockSide];
                b = lane[k] > b ? lane[k] : b;
            }
        }
    }
    tile.blocksBounded = true;
}

// After t is drawn (its span in the tile s): the first triangle that covers
// the whole tile gives it a bound (drawn front to back, where skipping pays,
// that is the nearest surface already). Only a span that is the whole tile
// (a box containing it, coversWholeTile's first test) can cover it: checked
// here from the span in hand, so that a tiny triangle pays four compares of
// locals, not a call.
template<int W> [[gnu::always_inline]] inline void afterTriangle(const RasterTriangle& t, TileBuffers& tile, const TileSpan& s)
{
    if (tile.maxDepth < 1.0f) return;
    if (s.x0 != 0 || s.y0 != 0 || s.x1 != tile.width - 1 || s.y1 != tile.height - 1) return;
    if (coversWholeTile(t, tile)) boundTileDepth<W>(tile);
}

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE
