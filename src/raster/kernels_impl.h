// The kernels of raster/kernel_table.h, written once over the width W and
// compiled once per instruction set: each kernels.<isa>.cpp includes its ISA
// header (which opens namespace phongrast::<isa>) and then this file.
//
// Pixel layout: a vector holds W horizontally adjacent pixels of one tile
// row, starting at a tile-local x that is a multiple of W (the tiny-triangle
// window, windowVisibilityOf, holds 4 x 4 pixels at any x instead). Because the tile
// stride is a multiple of 16 (and so of W), a vector never crosses the end of
// a row's storage, so full-width loads and stores are safe; writes are
// "load, select under the mask, store", which leaves unmasked lanes as they
// were (a tile belongs to one thread).
//
// Coverage (exact, the reference's pixels): the tile part of the triangle's
// box is walked in blocks of BW x 8 pixels (BW = max(W, 8)). In a block with
// origin (bx, by) the reference's edge value is
//     E(bx + i, by + j) = E0 + 256 (stepX i + stepY j),
// E0 = E at the block origin, evaluated per block in int64 (as the reference
// does). So E >= 0  <=>  s(i, j) = stepX i + stepY j >= T = ceil(-E0 / 256)
// = -floor(E0 / 256) = -(E0 >> 8). With |stepX|, |stepY| < 2^24 (see
// geometry/fixed_point.h) and i < BW <= 16, j < 8, s fits easily in int32.
// Per block and edge: T > max s over the block -> the block is outside
// (rejected); T <= min s -> wholly inside that edge (no lane test); else T - 1
// lies within [min s, max s) and the lanes test s > T - 1 in int32. A block
// inside all three edges skips the edge tests. A small triangle's box is one
// block: no hierarchical descent.
//
// Depth (bit-identical to depthAt): z = (c + a dx) + b dy with separate
// multiplies and adds (never madd), dx = x - minX, dy = y - minY exactly
// converted to float, clamped with the reference's comparisons; the depth
// test is winsDepth's, exact in the visit order the caller states.
//
// Shading: perspective-correct barycentrics from the planes (b1 = bary1 /
// invW, b2 = bary2 / invW with rcp, b0 = 1 - b1 - b2); FMA is fine here.
#pragma once

#ifndef PHONGRAST_ISA_NAMESPACE
#error "include an ISA header (simd/vfloat*_*.h) before raster/kernels_impl.h"
#endif

#include "geometry/fixed_point.h"
#include "raster/kernel_table.h"
#include "raster/triangle_setup_simd.h"
#include "shade/phong_lighting_simd.h"
#include "simd/vmath.h"

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace phongrast::PHONGRAST_ISA_NAMESPACE {

// Local helpers instead of std::min/max: nothing outside this namespace gets
// instantiated with this instruction set's flags.
inline int imin(int a, int b) { return a < b ? a : b; }
inline int imax(int a, int b) { return a > b ? a : b; }
inline std::int64_t lmin(std::int64_t a, std::int64_t b) { return a < b ? a : b; }
inline std::int64_t lmax(std::int64_t a, std::int64_t b) { return a > b ? a : b; }

inline constexpr int kBlockRows = 8;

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

// depthAt()'s clamp, with the reference's comparisons.
template<int W> inline vfloat<W> clampDepth(vfloat<W> z)
{
    using F = vfloat<W>;
    z = select(z < F(0.0f), F(0.0f), z);
    return select(z > F(1.0f), F(1.0f), z);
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

// What the lighting of W pixels reads from their triangles, one lane per
// pixel: broadcast from one triangle, or gathered lane by lane from several
// (deferred shading of a tile). The same operations run on either, so a
// pixel's colour does not depend on which of the two fed it.
template<int W> struct VPlane {
    vfloat<W> a, b, c;
};

template<int W> inline vfloat<W> planeAt(const VPlane<W>& q, vfloat<W> dx, vfloat<W> dy)
{
    return madd(q.b, dy, madd(q.a, dx, q.c));
}

template<int W> inline vfloat<W> interpolate(vfloat<W> b0, vfloat<W> b1, vfloat<W> b2, vfloat<W> a0, vfloat<W> a1,
                                             vfloat<W> a2)
{
    return madd(b0, a0, madd(b1, a1, b2 * a2));
}

template<int W> struct ShadeInputs {
    vfloat<W> dx, dy;                  // offsets from the triangle's box origin
    VPlane<W> invW, bary1, bary2;      // not for Flat
    vvec3<W> attribute[2][3];          // Gouraud: [0][v] colour; Phong: [0][v] eye position, [1][v] normal
    vvec3<W> flat;                     // Flat: the colour
    vfloat<W> orientation;             // Phong: -1 where set-up swapped vertices 1 and 2, else 1
    vfloat<W> vertexW[3];              // Phong: the vertices' clip w (eye depth)
    vfloat<W> px, py, depth;           // Phong: pixel centres in the image, and their window depth
};

// Colour of W pixels from their inputs; `lighting` (Phong only) holds the
// constants of their material and lights.
template<Shading S, int W> inline vvec3<W> shadeInputs(const ShadeInputs<W>& in, const LightingLanes<W>& lighting)
{
    using F = vfloat<W>;
    if constexpr (S == Shading::Flat) {
        return in.flat;
    } else {
        const F rw = rcp(planeAt(in.invW, in.dx, in.dy));
        const F b1 = planeAt(in.bary1, in.dx, in.dy) * rw;
        const F b2 = planeAt(in.bary2, in.dx, in.dy) * rw;
        const F b0 = F(1.0f) - b1 - b2;
        const auto lerp3 = [&](const vvec3<W>* a) -> vvec3<W> {
            return {interpolate(b0, b1, b2, a[0].x, a[1].x, a[2].x), interpolate(b0, b1, b2, a[0].y, a[1].y, a[2].y),
                    interpolate(b0, b1, b2, a[0].z, a[1].z, a[2].z)};
        };
        if constexpr (S == Shading::Gouraud) {
            return lerp3(in.attribute[0]);
        } else {
            // The lit point from the pixel and its eye depth (shade/eye_from_pixel.h),
            // not from the vertices' eye positions.
            const F w = interpolate(b0, b1, b2, in.vertexW[0], in.vertexW[1], in.vertexW[2]);
            const vvec3<W> P = lighting.eyeFromPixel.at(in.px, in.py, w, in.depth);
            const vvec3<W> n = lerp3(in.attribute[1]);
            const F len2 = dot(n, n);
            const vbool<W> hasLength = len2 > F(0.0f);
            const F inv = rsqrt(select(hasLength, len2, F(1.0f)));
            vvec3<W> N = n * inv;
            // geometricNormal() of each lane's triangle: its eye positions are in
            // set-up order, the orientation undoes set-up's swap.
            if (!all(hasLength)) N = select(hasLength, N, unitFaceNormals<W>(in.attribute[0], in.orientation));
            return shadePoints(lighting, P, N);
        }
    }
}

template<int W> inline VPlane<W> broadcast(const Plane& q) { return {vfloat<W>(q.a), vfloat<W>(q.b), vfloat<W>(q.c)}; }
template<int W> inline VPlane<W> select(vbool<W> m, const VPlane<W>& t, const VPlane<W>& f)
{
    return {select(m, t.a, f.a), select(m, t.b, f.b), select(m, t.c, f.c)};
}

// Calls f(lanes, value) for each input of `in` that shading S reads, with
// t's value of it (a float, glm::vec3 or Plane); dx, dy are the caller's.
template<Shading S, int W, class Field> inline void forEachInput(const RasterTriangle& t, ShadeInputs<W>& in, Field&& f)
{
    if constexpr (S == Shading::Flat) {
        f(in.flat, t.flatColor);
    } else {
        f(in.invW, t.invW);
        f(in.bary1, t.bary1);
        f(in.bary2, t.bary2);
        for (int v = 0; v < 3; ++v) {
            if constexpr (S == Shading::Gouraud) {
                f(in.attribute[0][v], t.vertex[v]->color);
            } else {
                f(in.attribute[0][v], t.vertex[v]->eyePos);
                f(in.attribute[1][v], t.vertex[v]->eyeNormal);
                f(in.vertexW[v], t.vertex[v]->clip.w);
            }
        }
        if constexpr (S == Shading::Phong) f(in.orientation, t.frontFacing ? -1.0f : 1.0f);
    }
}

// t's lighting inputs broadcast to every lane of `in` (the fields shading S
// does not read are left as they were).
template<Shading S, int W> inline void broadcastInputs(const RasterTriangle& t, ShadeInputs<W>& in)
{
    forEachInput<S, W>(t, in, [](auto& lanes, const auto& value) { lanes = broadcast<W>(value); });
}

// The same into the lanes of m only.
template<Shading S, int W> inline void blendInputs(const RasterTriangle& t, vbool<W> m, ShadeInputs<W>& in)
{
    forEachInput<S, W>(t, in, [m](auto& lanes, const auto& value) { lanes = select(m, broadcast<W>(value), lanes); });
}

// The lighting constants (LightingLanes) of the material last asked for,
// broadcast again only when the material or lights change: a tile's or a
// triangle's vectors mostly share one mesh. Phong only; the other shadings
// light nothing per pixel.
template<int W> struct LightingCache {
    LightingLanes<W> lanes;
    bool ready = false;
    const LightingLanes<W>& of(const ShadeParams& p)
    {
        if (p.shading == Shading::Phong && (!ready || lanes.material != p.material || lanes.lights != p.lights)) {
            lanes.prepare(*p.material, *p.lights);
            ready = true;
        }
        return lanes;
    }
};

// The pixel inputs of Phong lighting: pixels x + lane at row y (integer image
// coordinates, exact in float), their centres half a pixel on.
template<int W> inline void setPixels(ShadeInputs<W>& in, vfloat<W> x, float y, vfloat<W> depth)
{
    in.px = x + vfloat<W>(0.5f);
    in.py = vfloat<W>(y + 0.5f);
    in.depth = depth;
}

// Colour of the W pixels at image pixels (px[k], py) whose lanes hold
// several triangles: lane k of the triangle of slot[k], for the lanes of
// `group` (the others, if any, are lit as group's first lane's triangle and
// left to the caller's mask). The inputs are broadcast from the first
// triangle and blended in from each other one under its lanes' mask: a few
// distinct triangles per vector, where a lane-by-lane transpose of ~30 floats
// would cost W scalar copies of each. The same floats reach the lighting as
// on the one-triangle path, so a pixel's colour does not depend on its
// neighbours.
template<Shading S, int W>
inline vvec3<W> shadeBlended(const RasterTriangle* const* bySlot, vint<W> slots, const std::uint32_t* slot,
                             unsigned group, const LightingLanes<W>& lighting, vint<W> px, int py, vfloat<W> depth)
{
    using I = vint<W>;
    ShadeInputs<W> in;
    const std::uint32_t first = slot[__builtin_ctz(group)];
    const RasterTriangle& t0 = *bySlot[first - 1];
    broadcastInputs<S, W>(t0, in);
    I originX(t0.minX), originY(t0.minY);
    for (unsigned rest = group & ~bits(slots == I(std::int32_t(first))); rest != 0;) {
        const std::uint32_t sk = slot[__builtin_ctz(rest)];
        const vbool<W> m = slots == I(std::int32_t(sk));
        const RasterTriangle& t = *bySlot[sk - 1];
        blendInputs<S, W>(t, m, in);
        originX = select(m, I(t.minX), originX);
        originY = select(m, I(t.minY), originY);
        rest &= ~bits(m);
    }
    // Exact integer offsets, converted like DepthLanes::dx: the same floats as shadeRun's.
    in.dx = toFloat(px - originX);
    in.dy = toFloat(I(py) - originY);
    if constexpr (S == Shading::Phong) setPixels(in, toFloat(px), float(py), depth);
    return shadeInputs<S, W>(in, lighting);
}

template<int W> inline void storeColor(const TileBuffers& tile, std::size_t o, vbool<W> m, const vvec3<W>& c)
{
    using F = vfloat<W>;
    select(m, c.x, F::load(tile.red + o)).store(tile.red + o);
    select(m, c.y, F::load(tile.green + o)).store(tile.green + o);
    select(m, c.z, F::load(tile.blue + o)).store(tile.blue + o);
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
    if (s.x1 - xStart < BW && s.y1 - s.y0 < BH) {
        // The span lies in one block: no block classification, the lane
        // test s > T - 1 (laneThreshold) holds for every case.
        I laneS[3], rowStep[3], threshold[3];
        for (int i = 0; i < 3; ++i) {
            threshold[i] = I(laneThreshold(t, i, originX, originY));
            laneS[i] = I(stepX(t, i)) * I::iota();
            rowStep[i] = I(stepY(t, i));
        }
        std::uint64_t covered = 0;
        for (int c = 0; c < BW && xStart + c <= s.x1; c += W) {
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
                covered += unsigned(popcount(cov));
                visit(x, y, cov);
            }
        }
        counters.pixelsCovered += covered;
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
    std::uint64_t covered = 0; // a local: stores to the tile's planes cannot alias it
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
                    covered += unsigned(popcount(cov));
                    visit(x, y, cov);
                }
            }
        }
        for (int i = 0; i < 3; ++i) eRow[i] += blockStepY[i];
    }
    counters.pixelsCovered += covered;
}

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

// True when t cannot win a pixel of the tile (counted), by its depths there.
template<SlotOrder O>
inline bool hiddenByTileDepth(const RasterTriangle& t, const TileBuffers& tile, const TileSpan& s,
                              TileCounters& counters)
{
    if (!(tile.maxDepth < 1.0f)) return false;
    if (!behindBound<O>(depthLowerBound(t, tile, s), tile.maxDepth)) return false;
    ++counters.hiddenByTileDepth;
    return true;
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

// The tile's depth bound from its planes, once every pixel of it has a
// triangle: the largest stored depth (stored depths only decrease, so a bound
// stays valid as later triangles are drawn). Taken after
// a triangle that covers the whole tile (every pixel then has one: it or a
// nearer one), while the tile has no bound yet, and every kBoundEvery
// triangles of a bin, so that a dense mesh's tiles get one too (no one of
// their triangles covers a tile) and it tightens as nearer surfaces arrive.
// The pixel loops carry no bookkeeping; a scan stops at the first vector
// with an empty pixel.
inline constexpr std::size_t kBoundEvery = 256;

template<int W> inline void boundTileDepth(TileBuffers& tile)
{
    using F = vfloat<W>;
    using I = vint<W>;
    const vbool<W> inRow = firstLanes(tile.width % W == 0 ? W : tile.width % W);
    F deepest(0.0f);
    for (int y = 0; y < tile.height; ++y) {
        const std::size_t row = std::size_t(y) * std::size_t(tile.stride);
        for (int x = 0; x < tile.width; x += W) {
            const vbool<W> lanes = x + W <= tile.width ? vbool<W>(true) : inRow;
            if (any(lanes & (I::load(tile.slot + row + std::size_t(x)) == I(0)))) return;
            deepest = select(lanes, max(deepest, F::load(tile.depth + row + std::size_t(x))), deepest);
        }
    }
    alignas(64) float lane[W];
    deepest.store(lane);
    float bound = 0.0f;
    for (int k = 0; k < W; ++k) bound = lane[k] > bound ? lane[k] : bound;
    if (bound < tile.maxDepth) tile.maxDepth = bound;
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

// The bins' triangles were set up long ago (a big mesh's are far out of
// cache): their lines are fetched this many triangles ahead, so that the
// misses overlap instead of queueing.
inline constexpr std::size_t kPrefetchAhead = 8;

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

template<Shading S, int W, SlotOrder O>
void rasterizeAndShadeAs(const RasterTriangle& t, const ShadeParams& p, std::uint32_t slot, TileBuffers& tile,
                         TileCounters& counters)
{
    using F = vfloat<W>;
    using I = vint<W>;
    TileSpan s;
    if (!clipToTile(t, tile, s)) return;
    const I slotLanes{std::int32_t(slot)};
    const DepthLanes<W> depth(t, tile);
    if (hiddenByTileDepth<O>(t, tile, s, counters)) return;
    ShadeInputs<W> in;
    broadcastInputs<S, W>(t, in); // once per triangle, not per vector
    LightingCache<W> lighting;    // prepared at the first pixel lit
    std::uint64_t shaded = 0;
    DepthColumn<W> column;
    walkCoverage<W>(t, tile, s, counters, [&](int x, int y, vbool<W> cov) {
        const std::size_t o = std::size_t(y) * std::size_t(tile.stride) + std::size_t(x);
        column.moveTo(depth, x);
        const F dx = column.dx;
        const float dy = depth.dy(y);
        const F z = depth.atRow(column.row, dy);
        const F old = F::load(tile.depth + o);
        const I oldSlot = I::load(tile.slot + o);
        const vbool<W> pass = cov & winsDepth<O, W>(z, old, slotLanes, oldSlot);
        if (none(pass)) return;
        select(pass, z, old).store(tile.depth + o);
        select(pass, slotLanes, oldSlot).store(tile.slot + o);
        in.dx = dx;
        in.dy = F(dy);
        if constexpr (S == Shading::Phong)
            setPixels(in, toFloat(I(tile.x0 + x) + I::iota()), float(tile.y0 + y), z);
        storeColor<W>(tile, o, pass, shadeInputs<S, W>(in, lighting.of(p)));
        shaded += std::uint64_t(popcount(pass));
    });
    counters.pixelsShaded += shaded;
    afterTriangle<W>(t, tile, s);
}

// Calls body(std::integral_constant<Shading, s>{}): one switch from the
// run-time shading to the kernels compiled for each.
template<class Body> inline decltype(auto) withShading(Shading s, Body&& body)
{
    switch (s) {
    case Shading::Flat: return body(std::integral_constant<Shading, Shading::Flat>{});
    case Shading::Gouraud: return body(std::integral_constant<Shading, Shading::Gouraud>{});
    case Shading::Phong: break;
    }
    return body(std::integral_constant<Shading, Shading::Phong>{});
}

// A bin at a time, not a triangle: the per-triangle call's prologue and its
// reloads of the tile's constants are then paid once per tile. Calls
// draw(i) for each i = bin.visit[n] in turn but those that bin.nearest
// shows to be hidden behind the tile's depth bound (counted, never read),
// prefetching a few triangles ahead, and bounds the tile's depth every
// kBoundEvery triangles and after the last (so a second call, say the back
// faces after the front ones, starts with a tight bound; a scan stops at the
// first empty pixel).
//
// What is prefetched: both lines of each record 2 kPrefetchAhead triangles
// ahead, and kPrefetchAhead ahead, through the by then cached second line,
// the vertices its lighting reads (not Flat's). The visibility pass itself
// reads only the first line, but the deferred lighting after it waited on the
// second line and the vertices of nearly every record it lit (on a dense
// mesh: a third of its time); the forward pass reads all of them at once.
template<int W, SlotOrder O, class Draw>
[[gnu::always_inline]] inline void drawBin(const TileBin& bin, TileBuffers& tile, TileCounters& counters,
                                           Draw&& draw)
{
    constexpr std::size_t recordAhead = 2 * kPrefetchAhead;
    const auto likelyDrawn = [&](std::uint32_t i) {
        return !behindBound<O>(bin.nearest[i], tile.maxDepth); // else likely skipped: not worth the bandwidth
    };
    const auto prefetchRecord = [&](std::size_t n) {
        const std::uint32_t i = bin.visit[n];
        if (!likelyDrawn(i)) return;
        const char* t = reinterpret_cast<const char*>(bin.triangles[i]);
        __builtin_prefetch(t);
        __builtin_prefetch(t + 64);
    };
    const auto prefetchVertices = [&](std::size_t n) {
        const std::uint32_t i = bin.visit[n];
        if (!likelyDrawn(i) || bin.params[i]->shading == Shading::Flat) return;
        for (const ClipVertex* v : bin.triangles[i]->vertex) {
            // eyePos through color: 36 bytes, in at most two lines.
            const char* first = reinterpret_cast<const char*>(&v->eyePos);
            __builtin_prefetch(first);
            __builtin_prefetch(first + (sizeof(ClipVertex) - offsetof(ClipVertex, eyePos) - 1));
        }
    };
    const std::size_t count = bin.count;
    for (std::size_t n = 0; n < count && n < recordAhead; ++n) prefetchRecord(n);
    for (std::size_t n = 0; n < count; ++n) {
        if (n + recordAhead < count) prefetchRecord(n + recordAhead);
        if (n + kPrefetchAhead < count) prefetchVertices(n + kPrefetchAhead);
        const std::uint32_t i = bin.visit[n];
        if (likelyDrawn(i)) draw(i);
        else ++counters.hiddenByTileDepth;
        if ((n + 1) % kBoundEvery == 0) boundTileDepth<W>(tile);
    }
    if (count % kBoundEvery != 0) boundTileDepth<W>(tile);
}

// Calls body(std::integral_constant<SlotOrder, o>{}): one switch from the
// run-time order to the kernels compiled for each.
template<class Body> inline void withSlotOrder(SlotOrder o, Body&& body)
{
    switch (o) {
    case SlotOrder::Ascending: return body(std::integral_constant<SlotOrder, SlotOrder::Ascending>{});
    case SlotOrder::Descending: return body(std::integral_constant<SlotOrder, SlotOrder::Descending>{});
    case SlotOrder::Any: break;
    }
    body(std::integral_constant<SlotOrder, SlotOrder::Any>{});
}

template<int W> void rasterizeVisibility(const TileBin& bin, TileBuffers& tile, TileCounters& counters)
{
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

template<int W> void rasterizeAndShade(const TileBin& bin, TileBuffers& tile, TileCounters& counters)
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
                             withShading(p.shading, [&](auto s) {
                                 rasterizeAndShadeAs<decltype(s)::value, W, O>(*triangles[i], p, firstSlot + i, *t, *c);
                             });
                         });
    });
}

// Lights the vectors of tile row y from x on while every drawn pixel of
// each belongs to t (given `slot`): a run of one triangle, which is most of
// a tile's vectors. Returns the x where the run stops (a vector with another
// triangle's pixels, or the row's end). The run's constants stay in this
// loop: t's inputs broadcast once, the lighting inlined (flatten), no
// per-vector dispatch.
template<Shading S, int W>
[[gnu::flatten]] int shadeRun(const RasterTriangle& t, std::uint32_t slot, const LightingLanes<W>& lighting,
                              const TileBuffers& tile, int x, int y, TileCounters& counters)
{
    using I = vint<W>;
    using B = vbool<W>;
    ShadeInputs<W> in;
    broadcastInputs<S, W>(t, in);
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
        in.dx = toFloat(I(offsetX + x) + I::iota());
        if constexpr (S == Shading::Phong)
            setPixels(in, toFloat(I(tile.x0 + x) + I::iota()), float(tile.y0 + y), vfloat<W>::load(tile.depth + o));
        storeColor<W>(tile, o, active, shadeInputs<S, W>(in, lighting));
        shaded += std::uint64_t(popcount(active));
    }
    counters.pixelsShaded += shaded;
    return x;
}

// Deferred lighting of a whole tile, one vector of W pixels at a time: a
// vector whose pixels all belong to one triangle is lit from that triangle's
// broadcast data; otherwise its lanes' triangles are blended in
// (shadeBlended), and lanes are lit together per distinct ShadeParams
// (material and shading).
template<int W>
void shadeTile(const RasterTriangle* const* bySlot, const ShadeParams* const* paramsBySlot, TileBuffers& tile,
               TileCounters& counters)
{
    using I = vint<W>;
    using B = vbool<W>;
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
                x = withShading(p.shading, [&](auto c) {
                    return shadeRun<decltype(c)::value, W>(*bySlot[s0 - 1], s0, lanes, tile, x, y, counters);
                });
                continue;
            }
            counters.pixelsShaded += std::uint64_t(popcount(active));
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
                storeColor<W>(tile, o, mask, withShading(p->shading, [&](auto c) {
                                  return shadeBlended<decltype(c)::value, W>(bySlot, slots, slot, group, lanes, px,
                                                                             tile.y0 + y, vfloat<W>::load(tile.depth + o));
                              }));
                todo &= ~group;
            }
            x += W;
        }
    }
}

// The tile write-out's row packers (KernelTable::packColorFloat, packColor8,
// packIds). The planes' stride is a multiple of 16, so whole vectors stay
// inside a row (the colour planes' unwritten floats past the tile width are
// selected away or land past the row's end in the output row, which holds the
// width rounded up to 16).
template<int W>
void packColorFloat(const TileBuffers& tile, int y, const float background[3], float* color)
{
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

// toByte (phongrast/target.h) lane by lane, bit for bit: c clamped to
// [0, 1] with NaN to 0 (which toByte maps to 0 as well), then c 255 + 0.5 as
// a multiply and an add (never madd), truncated.
template<int W> inline vint<W> toBytes(vfloat<W> c)
{
    using F = vfloat<W>;
    const F v = select(c > F(0.0f), select(c > F(1.0f), F(1.0f), c), F(0.0f));
    return toInt(v * F(255.0f) + F(0.5f));
}

template<int W>
void packColor8(const TileBuffers& tile, int y, std::uint32_t background, const int offset[3], std::uint32_t* pixels)
{
    using F = vfloat<W>;
    using I = vint<W>;
    const I alpha{std::int32_t(0xff000000u)}, backgroundPixel{std::int32_t(background)};
    const int shiftR = 8 * offset[0], shiftG = 8 * offset[1], shiftB = 8 * offset[2];
    const std::size_t row = std::size_t(y) * std::size_t(tile.stride);
    for (int x = 0; x < tile.width; x += W) {
        const std::size_t o = row + std::size_t(x);
        const vbool<W> empty = I::load(tile.slot + o) == I(0);
        const I pixel = (toBytes(F::load(tile.red + o)) << shiftR) | (toBytes(F::load(tile.green + o)) << shiftG) |
                        (toBytes(F::load(tile.blue + o)) << shiftB) | alpha;
        select(empty, backgroundPixel, pixel).store(pixels + x);
    }
}

template<int W>
void packIds(const TileBuffers& tile, int y, const std::uint32_t* idOfSlot, std::uint32_t* ids)
{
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

// geometry/vertex_stage.h for W vertices at once. Clip and eye positions and
// normals follow glm's operation order exactly (mat4 * vec4 is
// (m0 x + m1 y) + (m2 z + m3 w), mat3 * vec3 is (m0 x + m1 y) + m2 z, no
// FMA), so they are bit-identical to transformVertex: clip coordinates decide
// coverage and depth. out[i] receives vertex i, for i in [begin, end).
template<int W>
void transformVertices(const FrameContext& frame, const MeshFrame& mesh, std::size_t begin, std::size_t end,
                       ClipVertex* out, ScreenVertex* screen, std::uint8_t* outcodes)
{
    using F = vfloat<W>;
    using I = vint<W>;
    const F guardX(frame.planes.guardX), guardY(frame.planes.guardY);
    const EyeLights& lights = frame.lights;
    const F width(float(frame.viewport.width)), height(float(frame.viewport.height));
    const F maxFixed{float(kMaxFixed)};
    const glm::vec3* positions = mesh.mesh->positions.data();
    const glm::vec3* normals = mesh.mesh->normals.data();
    const glm::mat4& E = mesh.eyeFromObject;
    const glm::mat4& C = mesh.clipFromObject;
    const glm::mat3& Nm = mesh.normalToEye;
    const bool gouraud = mesh.shading == Shading::Gouraud;
    LightingLanes<W> lighting;
    if (gouraud) lighting.prepare(mesh.mesh->material, lights);
    for (std::size_t i = begin; i < end; i += W) {
        const int n = int(end - i < std::size_t(W) ? end - i : std::size_t(W));
        alignas(64) float in[6][W];
        for (int k = 0; k < W; ++k) {
            const std::size_t v = i + std::size_t(k < n ? k : 0); // tail lanes repeat a real vertex
            in[0][k] = positions[v].x, in[1][k] = positions[v].y, in[2][k] = positions[v].z;
            in[3][k] = normals[v].x, in[4][k] = normals[v].y, in[5][k] = normals[v].z;
        }
        const F x = F::load(in[0]), y = F::load(in[1]), z = F::load(in[2]);
        const F nx = F::load(in[3]), ny = F::load(in[4]), nz = F::load(in[5]);
        const auto row4 = [&](const glm::mat4& M, int r) {
            return (F(M[0][r]) * x + F(M[1][r]) * y) + (F(M[2][r]) * z + F(M[3][r])); // w = 1
        };
        alignas(64) float res[13][W];
        const F cx = row4(C, 0), cy = row4(C, 1), cz = row4(C, 2), cw = row4(C, 3);
        cx.store(res[0]), cy.store(res[1]), cz.store(res[2]), cw.store(res[3]);
        const vvec3<W> P = {row4(E, 0), row4(E, 1), row4(E, 2)};
        // projectVertex, operation by operation.
        alignas(64) float screenZ[2][W];
        alignas(64) std::int32_t screenXY[2][W];
        const F invW = F(1.0f) / cw;
        const auto snap = [&](F pixels) {
            F s = pixels * F(float(kSubpixelScale));
            s = select(s >= -maxFixed, s, -maxFixed); // also NaN
            s = select(s > maxFixed, maxFixed, s);
            return toInt(round(s)); // lrint: ties to even
        };
        snap((cx * invW * F(0.5f) + F(0.5f)) * width).store(screenXY[0]);
        snap((F(0.5f) - cy * invW * F(0.5f)) * height).store(screenXY[1]);
        (cz * invW).store(screenZ[0]);
        invW.store(screenZ[1]);
        // computeOutcodes: outcode() plane by plane (NaN counts as outside),
        // kNonFinite when a clip or eye coordinate is inf or NaN (x - x != 0).
        const auto outside = [](F distance, int plane) { return select(distance >= F(0.0f), I(0), I(1 << plane)); };
        const I code = outside(cz, 0) | outside(cw - cz, 1) | outside(cx + guardX * cw, 2) |
                       outside(guardX * cw - cx, 3) | outside(cy + guardY * cw, 4) | outside(guardY * cw - cy, 5);
        const auto finite = [](F v) { return (v - v) == F(0.0f); };
        const vbool<W> allFinite = finite(cx) & finite(cy) & finite(cz) & finite(cw) & finite(P.x) & finite(P.y) &
                                   finite(P.z);
        alignas(64) std::int32_t codes[W];
        select(allFinite, code, I(kNonFinite)).store(codes);
        const vvec3<W> n3 = {(F(Nm[0][0]) * nx + F(Nm[1][0]) * ny) + F(Nm[2][0]) * nz,
                             (F(Nm[0][1]) * nx + F(Nm[1][1]) * ny) + F(Nm[2][1]) * nz,
                             (F(Nm[0][2]) * nx + F(Nm[1][2]) * ny) + F(Nm[2][2]) * nz};
        const F len = sqrt((n3.x * n3.x + n3.y * n3.y) + n3.z * n3.z);
        const vbool<W> hasLength = len > F(0.0f);
        const F safeLen = select(hasLength, len, F(1.0f));
        const vvec3<W> N = select(hasLength, vvec3<W>{n3.x / safeLen, n3.y / safeLen, n3.z / safeLen},
                                  vvec3<W>{F(0.0f), F(0.0f), F(1.0f)});
        P.x.store(res[4]), P.y.store(res[5]), P.z.store(res[6]);
        N.x.store(res[7]), N.y.store(res[8]), N.z.store(res[9]);
        const vvec3<W> color = gouraud ? shadePoints(lighting, P, N)
                                       : vvec3<W>{F(0.0f), F(0.0f), F(0.0f)};
        color.x.store(res[10]), color.y.store(res[11]), color.z.store(res[12]);
        for (int k = 0; k < n; ++k) {
            ClipVertex& v = out[i + std::size_t(k)];
            v.clip = {res[0][k], res[1][k], res[2][k], res[3][k]};
            v.eyePos = {res[4][k], res[5][k], res[6][k]};
            v.eyeNormal = {res[7][k], res[8][k], res[9][k]};
            v.color = {res[10][k], res[11][k], res[12][k]};
            screen[i + std::size_t(k)] = {screenXY[0][k], screenXY[1][k], screenZ[0][k], screenZ[1][k]};
            outcodes[i + std::size_t(k)] = std::uint8_t(codes[k]);
        }
    }
}

template<int W> constexpr KernelTable makeKernelTable(Isa isa, const char* name)
{
    return {isa, name, W, &rasterizeVisibility<W>, &shadeTile<W>, &rasterizeAndShade<W>, &packColorFloat<W>,
            &packColor8<W>, &packIds<W>, &setupTriangles<W>, &transformVertices<W>};
}

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE
