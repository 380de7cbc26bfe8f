// Coverage in SIMD lanes: exactly the reference's pixels (the fixed-point
// edge functions of geometry/triangle_setup.h, edgeAt), W pixels at a time.
//
// Pixel layout: a vector holds W horizontally adjacent pixels of one tile
// row, starting at a tile-local x that is a multiple of W (the tiny-triangle
// window, visibility_simd.h, holds 4 x 4 pixels at any x instead). Because
// the tile stride is a multiple of 16 (and so of W), a vector never crosses
// the end of a row's storage, so full-width loads and stores are safe; writes
// are "load, select under the mask, store", which leaves unmasked lanes as
// they were (a tile belongs to one thread).
//
// The tile part of the triangle's box is walked in blocks of BW x 8 pixels
// (BW = max(W, 8)). In a block with origin (bx, by) the reference's edge
// value is
//     E(bx + i, by + j) = E0 + 256 (stepX i + stepY j),
// E0 = E at the block origin, evaluated per block in int64 (as the reference
// does). So E >= 0  <=>  s(i, j) = stepX i + stepY j >= T = ceil(-E0 / 256)
// = -floor(E0 / 256) = -(E0 >> 8). With |stepX|, |stepY| < 2^24 (see
// geometry/fixed_point.h) and i < BW <= 16, j < 8, s fits easily in int32.
// Per block and edge: T > max s over the block -> the block is outside
// (rejected); T <= min s -> wholly inside that edge (no lane test); else T - 1
// lies within [min s, max s) and the lanes test s > T - 1 in int32. A block
// inside all three edges skips the edge tests. A span of up to kDirectSide
// pixels a side is one block for most visits (its s still in int32): no
// classification.
#pragma once

#ifndef PHONGRAST_ISA_NAMESPACE
#error "include an ISA header (simd/vfloat*_*.h) before raster/coverage_simd.h"
#endif

#include "geometry/fixed_point.h"
#include "raster/kernel_table.h"
#include "raster/tile_checks_simd.h"
#include "simd/vmath.h"

#include <cstddef>
#include <cstdint>

namespace phongrast::PHONGRAST_ISA_NAMESPACE {

// Local helpers instead of std::min/max: nothing outside this namespace gets
// instantiated with this instruction set's flags.
inline int imin(int a, int b) { return a < b ? a : b; }
inline int imax(int a, int b) { return a > b ? a : b; }
inline std::int64_t lmin(std::int64_t a, std::int64_t b) { return a < b ? a : b; }
inline std::int64_t lmax(std::int64_t a, std::int64_t b) { return a > b ? a : b; }

inline constexpr int kBlockRows = 8;

// A span of at most kDirectSide x kDirectSide pixels (counted from its
// first vector's x; the whole of a default 64 x 64 tile) is walked as one
// block, every edge tested on every vector: the block classification's
// branches, mispredicted on every mesh, cost more than the edge tests they
// save, even on a tile a huge triangle covers. Lane values then stay within
// |step| (63 + 64) < 2^31 (the row walk steps once past the last row): int32.
inline constexpr int kDirectSide = 64;
static_assert(((std::int64_t(1) << 24) - 1) * (2 * kDirectSide - 1) < (std::int64_t(1) << 31), "lanes in int32");

// The lanes of masks counted W at a time and summed once at the end: a
// masked add a vector (one instruction at AVX-512) rather than a movemask,
// a popcount and an add. A lane counts one pixel of each vector visited: at
// most a tile's pixels over W, far from overflowing.
template<int W> struct LaneTally {
    vint<W> counts{0};
    void add(vbool<W> m) { counts = select(m, counts + vint<W>(1), counts); }
    std::uint64_t total() const { return std::uint64_t(reduceAdd(counts)); }
};

// The triangle's pixel box clipped to the tile, tile-local, inclusive.
struct TileSpan {
    int x0, y0, x1, y1;
};

inline bool clipToTile(const RasterTriangle& t, const TileBuffers& tile, TileSpan& s)
{
    s.x0 = imax(t.minX, tile.x0) - tile.x0;
    s.y0 = imax(t.minY, tile.y0) - tile.y0;
    s.x1 = imin(t.maxX, tile.x0 + tile.width - 1) - tile.x0;
    s.y1 = imin(t.maxY, tile.y0 + tile.height - 1) - tile.y0;
    return s.x0 <= s.x1 && s.y0 <= s.y1;
}

// Edge i's lane threshold T - 1 for a block or window whose origin is
// (dx, dy) pixels from t's box origin: a lane with s = stepX i + stepY j
// is inside the edge when s > T - 1 (E >= 0 <=> s >= T = -(E0 >> 8)),
// T - 1 clamped to int32 (T - 1 >= max s, outside, clamps to at least max s;
// T - 1 < min s, inside, to at most T - 1).
[[gnu::always_inline]] inline std::int32_t laneThreshold(const RasterTriangle& t, int i, std::int64_t dx, std::int64_t dy)
{
    const std::int64_t T1 = -(edgeAt(t, i, dx, dy) >> kSubpixelBits) - 1;
    return std::int32_t(lmax(lmin(T1, INT32_MAX), INT32_MIN));
}

// Calls visit(x, y, mask) for every vector of W pixels (tile-local x, y) with
// at least one pixel inside t and the span; counts covered pixels. With
// EveryRow, a triangle whose span is one block is visited on every row of it,
// covered or not: for a visit cheap enough that a branch on the mask (as
// unpredictable as tiny triangles' rows) costs more than the visit itself.
template<int W, bool EveryRow = false, class Visit>
inline void walkCoverage(const RasterTriangle& t, const TileBuffers& tile, const TileSpan& s,
                         TileCounters& counters, Visit&& visit)
{
    using I = vint<W>;
    using B = vbool<W>;
    constexpr int BW = W < 8 ? 8 : W; // block width in pixels, a multiple of W
    constexpr int BH = kBlockRows;
    const int xStart = s.x0 & ~(W - 1);
    const std::int64_t originX = std::int64_t(tile.x0) + xStart - t.minX;
    const std::int64_t originY = std::int64_t(tile.y0) + s.y0 - t.minY;
    // EveryRow's visit is too cheap to carry the edge tests that blocks
    // inside the triangle skip: it walks one block at most directly.
    constexpr int directWidth = EveryRow ? BW : kDirectSide, directRows = EveryRow ? BH : kDirectSide;
    if (s.x1 - xStart < directWidth && s.y1 - s.y0 < directRows) {
        // No block classification: the lane test s > T - 1 (laneThreshold)
        // holds for every case.
        I laneS[3], rowStep[3], threshold[3];
        for (int i = 0; i < 3; ++i) {
            threshold[i] = I(laneThreshold(t, i, originX, originY));
            laneS[i] = I(stepX(t, i)) * I::iota();
            rowStep[i] = I(stepY(t, i));
        }
        LaneTally<W> covered;
        for (int c = 0; c < directWidth && xStart + c <= s.x1; c += W) {
            const int x = xStart + c;
            const I px = I(x) + I::iota();
            const B inSpan = (px > I(s.x0 - 1)) & (px < I(s.x1 + 1));
            I e0 = laneS[0] + I(stepX(t, 0) * c), e1 = laneS[1] + I(stepX(t, 1) * c), e2 = laneS[2] + I(stepX(t, 2) * c);
            for (int y = s.y0; y <= s.y1; ++y) {
                const B cov = inSpan & (e0 > threshold[0]) & (e1 > threshold[1]) & (e2 > threshold[2]);
                e0 = e0 + rowStep[0], e1 = e1 + rowStep[1], e2 = e2 + rowStep[2];
                if constexpr (!EveryRow) {
                    if (none(cov)) continue;
                }
                covered.add(cov);
                if constexpr (dcheck::kOn) dcheckVector<W>(tile, x, y);
                visit(x, y, cov);
            }
        }
        counters.pixelsCovered += covered.total();
        return;
    }
    std::int32_t sx[3], sy[3];
    std::int64_t sMin[3], sMax[3], eRow[3], blockStepX[3], blockStepY[3];
    I laneS[3];
    for (int i = 0; i < 3; ++i) {
        sx[i] = stepX(t, i);
        sy[i] = stepY(t, i);
        sMin[i] = lmin(0, std::int64_t(sx[i]) * (BW - 1)) + lmin(0, std::int64_t(sy[i]) * (BH - 1));
        sMax[i] = lmax(0, std::int64_t(sx[i]) * (BW - 1)) + lmax(0, std::int64_t(sy[i]) * (BH - 1));
        laneS[i] = I(sx[i]) * I::iota();
        eRow[i] = edgeAt(t, i, originX, originY);
        blockStepX[i] = std::int64_t(sx[i]) * kSubpixelScale * BW;
        blockStepY[i] = std::int64_t(sy[i]) * kSubpixelScale * BH;
    }
    const I lanes = I::iota();
    LaneTally<W> covered; // a local: stores to the tile's planes cannot alias it
    for (int by = s.y0; by <= s.y1; by += BH) {
        const int rows = imin(BH, s.y1 - by + 1);
        std::int64_t e[3] = {eRow[0], eRow[1], eRow[2]};
        for (int bx = xStart; bx <= s.x1; bx += BW) {
            /* classify the block against each edge */
            bool outside = false, partial = false;
            std::int32_t threshold[3] = {INT32_MIN, INT32_MIN, INT32_MIN};
            for (int i = 0; i < 3; ++i) {
                const std::int64_t T = -(e[i] >> kSubpixelBits); // E >= 0 <=> s >= T
                if (T > sMax[i]) outside = true;
                else if (T > sMin[i]) partial = true, threshold[i] = std::int32_t(T - 1);
                else threshold[i] = INT32_MIN; // s > INT32_MIN always: |s| < 2^30
                e[i] += blockStepX[i];
            }
            if (outside) continue;
            for (int j = 0; j < rows; ++j) {
                const int y = by + j;
                for (int c = 0; c < BW && bx + c <= s.x1; c += W) {
                    const int x = bx + c;
                    B cov = true;
                    if (x < s.x0 || x + W - 1 > s.x1) {
                        const I px = I(x) + lanes;
                        cov = (px > I(s.x0 - 1)) & (px < I(s.x1 + 1));
                    }
                    /* perform edge tests */
                    if (partial)
                        for (int i = 0; i < 3; ++i)
                            cov &= (laneS[i] + I(sx[i] * c + sy[i] * j)) > I(threshold[i]);
                    if (none(cov)) continue;
                    covered.add(cov);
                    if constexpr (dcheck::kOn) dcheckVector<W>(tile, x, y);
                    visit(x, y, cov);
                }
            }
        }
        for (int i = 0; i < 3; ++i) eRow[i] += blockStepY[i];
    }
    counters.pixelsCovered += covered.total();
}

// True when t covers every pixel centre of the tile: each edge is
// non-negative at its worst corner of the tile.
inline bool coversWholeTile(const RasterTriangle& t, const TileBuffers& tile)
{
    if (t.minX > tile.x0 || t.minY > tile.y0 || t.maxX < tile.x0 + tile.width - 1 || t.maxY < tile.y0 + tile.height - 1)
        return false; // its box does not even contain the tile (most triangles: a compare or two)
    for (int i = 0; i < 3; ++i)
        if (minEdgeOver(t, i, tile.x0, tile.y0, tile.x0 + tile.width - 1, tile.y0 + tile.height - 1) < 0) return false;
    return true;
}

// A span of at most kWindowSide pixels a side (most triangles of a dense
// mesh) is tested in a window of 4 x 4 tile pixels, W / 4 rows per vector,
// instead of a vector per row: one vector at W = 16. The window is the
// span's corner pulled back inside the tile (so it needs a tile of 4 x 4 or
// more); its lanes outside the span are masked off. Coverage and depth are
// walkCoverage's and DepthLanes', lane for lane: s = stepX i + stepY j >
// T - 1 with T from the edge at the window origin, and (c + a dx) + b dy.
// Like the row walk's single block, branch-free: a vector with no pixel
// won is rewritten unchanged.
inline constexpr int kWindowSide = 4;

inline bool fitsWindow(const TileSpan& s, const TileBuffers& tile)
{
    return s.x1 - s.x0 < kWindowSide && s.y1 - s.y0 < kWindowSide && tile.width >= kWindowSide &&
           tile.height >= kWindowSide;
}

// The window of span s: its tile-local corner, and that corner's offset
// from t's box origin.
struct Window {
    int wx, wy;
    std::int64_t originX, originY;
};

inline Window windowOf(const RasterTriangle& t, const TileBuffers& tile, const TileSpan& s)
{
    const int wx = imin(s.x0, tile.width - kWindowSide), wy = imin(s.y0, tile.height - kWindowSide);
    // The window's four rows of four lie inside the tile (fitsWindow).
    PHONGRAST_DCHECK(wx >= 0 && wx + kWindowSide <= tile.stride);
    PHONGRAST_DCHECK(wy >= 0 && wy + kWindowSide <= tile.height);
    return {wx, wy, std::int64_t(tile.x0) + wx - t.minX, std::int64_t(tile.y0) + wy - t.minY};
}

// The lane's window column i and the window row j0 of its first vector.
template<int W> inline vint<W> windowColumn() { return vint<W>::iota() & vint<W>(kWindowSide - 1); }
template<int W> inline vint<W> windowRow() { return srl(vint<W>::iota(), 2); }

// Calls visit(o, j, cov) for each of the window's W / 4-row vectors: o the
// tile offset of its first row's window corner (for loadRows4 / storeRows4),
// j each lane's window row, cov its lanes covered within the span; counts
// the covered pixels.
template<int W, class Visit>
[[gnu::always_inline]] inline void walkWindow(const RasterTriangle& t, const TileBuffers& tile, const TileSpan& s,
                                              const Window& w, TileCounters& counters, Visit&& visit)
{
    static_assert(W >= kWindowSide && W % kWindowSide == 0, "whole rows of the window per vector");
    using I = vint<W>;
    using B = vbool<W>;
    constexpr int kRows = W / kWindowSide; // window rows per vector
    const I i = windowColumn<W>(), j0 = windowRow<W>();
    I laneS[3], threshold[3], vectorStep[3]; // vectorStep: the next kRows rows
    for (int e = 0; e < 3; ++e) {
        threshold[e] = I(laneThreshold(t, e, w.originX, w.originY));
        laneS[e] = I(stepX(t, e)) * i + I(stepY(t, e)) * j0;
        vectorStep[e] = I(stepY(t, e) * kRows);
    }
    const B inColumns = (i > I(s.x0 - w.wx - 1)) & (i < I(s.x1 - w.wx + 1));
    const std::size_t stride = std::size_t(tile.stride);
    std::uint64_t covered = 0;
    for (int v = 0; v < kWindowSide / kRows; ++v) {
        const I j = j0 + I(v * kRows);
        B cov = inColumns & (j > I(s.y0 - w.wy - 1)) & (j < I(s.y1 - w.wy + 1));
        for (int e = 0; e < 3; ++e) {
            cov &= laneS[e] > threshold[e];
            laneS[e] = laneS[e] + vectorStep[e];
        }
        covered += unsigned(popcount(cov));
        visit(std::size_t(w.wy + v * kRows) * stride + std::size_t(w.wx), j, cov);
    }
    counters.pixelsCovered += covered;
}

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE
