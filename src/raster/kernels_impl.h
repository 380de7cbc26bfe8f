// The kernels of raster/kernel_table.h, written once over the width W and
// compiled once per instruction set: each kernels.<isa>.cpp includes its ISA
// header (which opens namespace phongrast::<isa>) and then this file.
//
// Pixel layout: a vector holds W horizontally adjacent pixels of one tile
// row, starting at a tile-local x that is a multiple of W. Because the tile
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
// converted to float, clamped with the reference's comparisons; test "less".
//
// Shading: perspective-correct barycentrics from the planes (b1 = bary1 /
// invW, b2 = bary2 / invW with rcp, b0 = 1 - b1 - b2); FMA is fine here.
#pragma once

#ifndef PHONGRAST_ISA_NAMESPACE
#error "include an ISA header (simd/vfloat*_*.h) before raster/kernels_impl.h"
#endif

#include "geometry/fixed_point.h"
#include "raster/kernel_table.h"
#include "shade/phong_lighting_simd.h"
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

template<int W> inline vfloat<W> planeAt(const Plane& q, vfloat<W> dx, vfloat<W> dy)
{
    return madd(vfloat<W>(q.b), dy, madd(vfloat<W>(q.a), dx, vfloat<W>(q.c)));
}

// Offsets from the box origin of the W pixels of the vector at tile-local (x, y).
template<int W> inline vfloat<W> offsetX(const RasterTriangle& t, const TileBuffers& tile, int x)
{
    return toFloat(vint<W>(tile.x0 + x - t.minX) + vint<W>::iota());
}

// depthAt() for W pixels, bit for bit.
template<int W> inline vfloat<W> depthLanes(const RasterTriangle& t, vfloat<W> dx, float dy)
{
    using F = vfloat<W>;
    F z = (F(t.depth.c) + F(t.depth.a) * dx) + F(t.depth.b) * F(dy);
    z = select(z < F(0.0f), F(0.0f), z);
    return select(z > F(1.0f), F(1.0f), z);
}

// Colour of W pixels of t at offsets (dx, dy) from its box origin.
template<Shading S, int W>
inline vvec3<W> shadeLanes(const RasterTriangle& t, const ShadeParams& p, vfloat<W> dx, vfloat<W> dy)
{
    using F = vfloat<W>;
    if constexpr (S == Shading::Flat) {
        return {F(t.flatColor.x), F(t.flatColor.y), F(t.flatColor.z)};
    } else {
        const F rw = rcp(planeAt(t.invW, dx, dy));
        const F b1 = planeAt(t.bary1, dx, dy) * rw;
        const F b2 = planeAt(t.bary2, dx, dy) * rw;
        const F b0 = F(1.0f) - b1 - b2;
        const auto lerp3 = [&](glm::vec3 ClipVertex::*member) -> vvec3<W> {
            const glm::vec3 &a0 = t.vertex[0]->*member, &a1 = t.vertex[1]->*member, &a2 = t.vertex[2]->*member;
            return {interpolate(b0, b1, b2, a0.x, a1.x, a2.x), interpolate(b0, b1, b2, a0.y, a1.y, a2.y),
                    interpolate(b0, b1, b2, a0.z, a1.z, a2.z)};
        };
        if constexpr (S == Shading::Gouraud) {
            return lerp3(&ClipVertex::color);
        } else {
            const vvec3<W> P = lerp3(&ClipVertex::eyePos);
            const vvec3<W> n = lerp3(&ClipVertex::eyeNormal);
            const F len2 = dot(n, n);
            const vbool<W> hasLength = len2 > F(0.0f);
            const F inv = rsqrt(select(hasLength, len2, F(1.0f)));
            const vvec3<W> geometric = {F(t.geometricNormal.x), F(t.geometricNormal.y), F(t.geometricNormal.z)};
            const vvec3<W> N = select(hasLength, n * inv, geometric);
            return shadePoints(*p.material, *p.lights, P, N);
        }
    }
}

template<int W> inline void storeColor(const TileBuffers& tile, std::size_t o, vbool<W> m, const vvec3<W>& c)
{
    using F = vfloat<W>;
    select(m, c.x, F::load(tile.red + o)).store(tile.red + o);
    select(m, c.y, F::load(tile.green + o)).store(tile.green + o);
    select(m, c.z, F::load(tile.blue + o)).store(tile.blue + o);
}

// Calls visit(x, y, mask) for every vector of W pixels (tile-local x, y) with
// at least one pixel inside t and the span; counts covered pixels.
template<int W, class Visit>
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
    std::int32_t sx[3], sy[3];
    std::int64_t sMin[3], sMax[3], eRow[3], blockStepX[3], blockStepY[3];
    I laneS[3];
    for (int i = 0; i < 3; ++i) {
        sx[i] = std::int32_t(t.stepX[i]);
        sy[i] = std::int32_t(t.stepY[i]);
        sMin[i] = lmin(0, std::int64_t(sx[i]) * (BW - 1)) + lmin(0, std::int64_t(sy[i]) * (BH - 1));
        sMax[i] = lmax(0, std::int64_t(sx[i]) * (BW - 1)) + lmax(0, std::int64_t(sy[i]) * (BH - 1));
        laneS[i] = I(sx[i]) * I::iota();
        eRow[i] = t.edgeAtOrigin[i] + t.stepX[i] * kSubpixelScale * originX + t.stepY[i] * kSubpixelScale * originY;
        blockStepX[i] = t.stepX[i] * kSubpixelScale * BW;
        blockStepY[i] = t.stepY[i] * kSubpixelScale * BH;
    }
    const I lanes = I::iota();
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
                    counters.pixelsCovered += std::uint64_t(popcount(cov));
                    visit(x, y, cov);
                }
            }
        }
        for (int i = 0; i < 3; ++i) eRow[i] += blockStepY[i];
    }
}

template<int W>
void rasterizeVisibility(const RasterTriangle& t, std::uint32_t slot, TileBuffers& tile, TileCounters& counters)
{
    using F = vfloat<W>;
    using I = vint<W>;
    TileSpan s;
    if (!clipToTile(t, tile, s)) return;
    const I slotLanes{std::int32_t(slot)};
    walkCoverage<W>(t, tile, s, counters, [&](int x, int y, vbool<W> cov) {
        const std::size_t o = std::size_t(y) * std::size_t(tile.stride) + std::size_t(x);
        const F z = depthLanes<W>(t, offsetX<W>(t, tile, x), float(tile.y0 + y - t.minY));
        const F old = F::load(tile.depth + o);
        const vbool<W> pass = cov & (z < old);
        if (none(pass)) return;
        select(pass, z, old).store(tile.depth + o);
        select(pass, slotLanes, I::load(tile.slot + o)).store(tile.slot + o);
    });
}

template<Shading S, int W>
void rasterizeAndShadeAs(const RasterTriangle& t, const ShadeParams& p, std::uint32_t slot, TileBuffers& tile,
                         TileCounters& counters)
{
    using F = vfloat<W>;
    using I = vint<W>;
    TileSpan s;
    if (!clipToTile(t, tile, s)) return;
    const I slotLanes{std::int32_t(slot)};
    walkCoverage<W>(t, tile, s, counters, [&](int x, int y, vbool<W> cov) {
        const std::size_t o = std::size_t(y) * std::size_t(tile.stride) + std::size_t(x);
        const F dx = offsetX<W>(t, tile, x);
        const float dy = float(tile.y0 + y - t.minY);
        const F z = depthLanes<W>(t, dx, dy);
        const F old = F::load(tile.depth + o);
        const vbool<W> pass = cov & (z < old);
        if (none(pass)) return;
        select(pass, z, old).store(tile.depth + o);
        select(pass, slotLanes, I::load(tile.slot + o)).store(tile.slot + o);
        storeColor<W>(tile, o, pass, shadeLanes<S, W>(t, p, dx, F(dy)));
        counters.pixelsShaded += std::uint64_t(popcount(pass));
    });
}

template<Shading S, int W>
void shadeVisibleAs(const RasterTriangle& t, const ShadeParams& p, std::uint32_t slot, TileBuffers& tile,
                    TileCounters& counters)
{
    using I = vint<W>;
    TileSpan s;
    if (!clipToTile(t, tile, s)) return;
    // Only t holds its slot, and only inside its box: no span mask needed.
    const I slotLanes{std::int32_t(slot)};
    const int xStart = s.x0 & ~(W - 1);
    for (int y = s.y0; y <= s.y1; ++y) {
        const std::size_t row = std::size_t(y) * std::size_t(tile.stride);
        const vfloat<W> dy(float(tile.y0 + y - t.minY));
        for (int x = xStart; x <= s.x1; x += W) {
            const vbool<W> won = I::load(tile.slot + row + std::size_t(x)) == slotLanes;
            if (none(won)) continue;
            storeColor<W>(tile, row + std::size_t(x), won, shadeLanes<S, W>(t, p, offsetX<W>(t, tile, x), dy));
            counters.pixelsShaded += std::uint64_t(popcount(won));
        }
    }
}

template<int W>
void rasterizeAndShade(const RasterTriangle& t, const ShadeParams& p, std::uint32_t slot, TileBuffers& tile,
                       TileCounters& counters)
{
    switch (p.shading) {
    case Shading::Flat: return rasterizeAndShadeAs<Shading::Flat, W>(t, p, slot, tile, counters);
    case Shading::Gouraud: return rasterizeAndShadeAs<Shading::Gouraud, W>(t, p, slot, tile, counters);
    case Shading::Phong: return rasterizeAndShadeAs<Shading::Phong, W>(t, p, slot, tile, counters);
    }
}

template<int W>
void shadeVisible(const RasterTriangle& t, const ShadeParams& p, std::uint32_t slot, TileBuffers& tile,
                  TileCounters& counters)
{
    switch (p.shading) {
    case Shading::Flat: return shadeVisibleAs<Shading::Flat, W>(t, p, slot, tile, counters);
    case Shading::Gouraud: return shadeVisibleAs<Shading::Gouraud, W>(t, p, slot, tile, counters);
    case Shading::Phong: return shadeVisibleAs<Shading::Phong, W>(t, p, slot, tile, counters);
    }
}

// geometry/vertex_stage.h for W vertices at once. Clip and eye positions and
// normals follow glm's operation order exactly (mat4 * vec4 is
// (m0 x + m1 y) + (m2 z + m3 w), mat3 * vec3 is (m0 x + m1 y) + m2 z, no
// FMA), so they are bit-identical to transformVertex: clip coordinates decide
// coverage and depth. out[i] receives vertex i, for i in [begin, end).
template<int W>
void transformVertices(const MeshFrame& mesh, const EyeLights& lights, std::size_t begin, std::size_t end,
                       ClipVertex* out)
{
    using F = vfloat<W>;
    const glm::vec3* positions = mesh.mesh->positions.data();
    const glm::vec3* normals = mesh.mesh->normals.data();
    const glm::mat4& E = mesh.eyeFromObject;
    const glm::mat4& C = mesh.clipFromObject;
    const glm::mat3& Nm = mesh.normalToEye;
    const bool gouraud = mesh.shading == Shading::Gouraud;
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
        for (int r = 0; r < 4; ++r) row4(C, r).store(res[r]);
        const vvec3<W> P = {row4(E, 0), row4(E, 1), row4(E, 2)};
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
        const vvec3<W> color = gouraud ? shadePoints(mesh.mesh->material, lights, P, N)
                                       : vvec3<W>{F(0.0f), F(0.0f), F(0.0f)};
        color.x.store(res[10]), color.y.store(res[11]), color.z.store(res[12]);
        for (int k = 0; k < n; ++k) {
            ClipVertex& v = out[i + std::size_t(k)];
            v.clip = {res[0][k], res[1][k], res[2][k], res[3][k]};
            v.eyePos = {res[4][k], res[5][k], res[6][k]};
            v.eyeNormal = {res[7][k], res[8][k], res[9][k]};
            v.color = {res[10][k], res[11][k], res[12][k]};
        }
    }
}

template<int W> constexpr KernelTable makeKernelTable(Isa isa, const char* name)
{
    return {isa, name, W, &rasterizeVisibility<W>, &shadeVisible<W>, &rasterizeAndShade<W>, &transformVertices<W>};
}

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE
