// What the lighting of W pixels reads from their triangles, and the colour it
// gives them (the SIMD form of the reference's shadePixel,
// src/reference/reference_renderer.cpp): perspective-correct barycentrics
// from the planes (b_i = bary_i / (bary0 + bary1 + bary2) with rcp; FMA is
// fine here), Gouraud colours interpolated, Phong's normal interpolated and
// its point found from the pixel
// (shade/eye_from_pixel.h), lit by shade/phong_lighting_simd.h. Phong of a
// mesh with vertex colours (template flag C) also interpolates the colours,
// its kd = ka, from the same barycentrics: no plane of its own in the
// record, the colours ride in the ClipVertex the normals come from.
#pragma once

#ifndef PHONGRAST_ISA_NAMESPACE
#error "include an ISA header (simd/vfloat*_*.h) before shade/shade_inputs_simd.h"
#endif

#include "geometry/triangle_setup.h"
#include "raster/kernel_table.h"
#include "shade/phong_lighting_simd.h"
#include "simd/vmath.h"

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace phongrast::PHONGRAST_ISA_NAMESPACE {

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
    VPlane<W> bary0, bary1, bary2;     // not for Flat
    vvec3<W> attribute[2][3];          // Gouraud: [0][v] colour; Phong: [0][v] eye position, [1][v] normal
    vvec3<W> color[3];                 // Phong with vertex colours: [v] kd = ka
    vvec3<W> flat;                     // Flat: the colour
    vfloat<W> orientation;             // Phong: -1 where set-up swapped vertices 1 and 2, else 1
    vfloat<W> vertexW[3];              // Phong: the vertices' clip w (eye depth)
    vfloat<W> px, py, depth;           // Phong: pixel centres in the image, and their window depth
};

// Colour of W pixels from their inputs; `lighting` (Phong only) holds the
// constants of their material and lights (prepared for vertex colours when C).
// Phong reads its vertices' eye positions only where an interpolated normal
// has no length (their face normal stands in): eyePositions() returns them,
// in.attribute[0] unless the caller fills them only then.
template<Shading S, int W, bool C = false, class EyePositions>
inline vvec3<W> shadeInputs(const ShadeInputs<W>& in, const LightingLanes<W>& lighting, EyePositions&& eyePositions)
{
    using F = vfloat<W>;
    if constexpr (S == Shading::Flat) {
        return in.flat;
    } else {
        const F p0 = planeAt(in.bary0, in.dx, in.dy), p1 = planeAt(in.bary1, in.dx, in.dy);
        const F p2 = planeAt(in.bary2, in.dx, in.dy);
        const F rw = rcp((p0 + p1) + p2); // w
        const F b0 = p0 * rw, b1 = p1 * rw, b2 = p2 * rw;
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
            if (!all(hasLength)) N = select(hasLength, N, unitFaceNormals<W>(eyePositions(), in.orientation));
            if constexpr (C) return shadePointsColored(lighting, P, N, lerp3(in.color));
            else return shadePoints(lighting, P, N);
        }
    }
}

template<Shading S, int W, bool C = false>
inline vvec3<W> shadeInputs(const ShadeInputs<W>& in, const LightingLanes<W>& lighting)
{
    return shadeInputs<S, W, C>(in, lighting, [&in] { return in.attribute[0]; });
}

template<int W> inline VPlane<W> broadcast(const Plane& q) { return {vfloat<W>(q.a), vfloat<W>(q.b), vfloat<W>(q.c)}; }
template<int W> inline VPlane<W> select(vbool<W> m, const VPlane<W>& t, const VPlane<W>& f)
{
    return {select(m, t.a, f.a), select(m, t.b, f.b), select(m, t.c, f.c)};
}

// Calls f(lanes, value) for each input of `in` that shading S (with vertex
// colours when C) reads, with t's value of it (a float, glm::vec3 or Plane);
// dx, dy are the caller's. Without EyePositions, Phong's eye positions are
// left out (see shadeInputs).
template<Shading S, int W, bool C, bool EyePositions = true, class Field>
inline void forEachInput(const RasterTriangle& t, ShadeInputs<W>& in, Field&& f)
{
    if constexpr (S == Shading::Flat) {
        f(in.flat, t.flatColor);
    } else {
        f(in.bary0, t.bary0);
        f(in.bary1, t.bary1);
        f(in.bary2, t.bary2);
        for (int v = 0; v < 3; ++v) {
            if constexpr (S == Shading::Gouraud) {
                f(in.attribute[0][v], t.vertex[v]->color);
            } else {
                if constexpr (EyePositions) f(in.attribute[0][v], t.vertex[v]->eyePos);
                f(in.attribute[1][v], t.vertex[v]->eyeNormal);
                f(in.vertexW[v], t.vertex[v]->clip.w);
                if constexpr (C) f(in.color[v], t.vertex[v]->color);
            }
        }
        if constexpr (S == Shading::Phong) f(in.orientation, t.frontFacing ? -1.0f : 1.0f);
    }
}

// t's lighting inputs broadcast to every lane of `in` (the fields shading S
// does not read are left as they were).
template<Shading S, int W, bool C = false, bool EyePositions = true>
inline void broadcastInputs(const RasterTriangle& t, ShadeInputs<W>& in)
{
    const auto f = [](auto& lanes, const auto& value) { lanes = broadcast<W>(value); };
    forEachInput<S, W, C, EyePositions>(t, in, f);
}

// The same into the lanes of m only.
template<Shading S, int W, bool C = false, bool EyePositions = true>
inline void blendInputs(const RasterTriangle& t, vbool<W> m, ShadeInputs<W>& in)
{
    const auto f = [m](auto& lanes, const auto& value) { lanes = select(m, broadcast<W>(value), lanes); };
    forEachInput<S, W, C, EyePositions>(t, in, f);
}

// The lighting constants (LightingLanes) of the material last asked for,
// broadcast again only when the material or lights change: a tile's or a
// triangle's vectors mostly share one mesh. Phong only; the other shadings
// light nothing per pixel.
template<int W> struct LightingCache {
    LightingLanes<W> lanes;
    bool ready = false;
    // The constants for shading S, which only Phong reads: the other
    // shadings skip the check on every vector.
    template<Shading S> const LightingLanes<W>& forShading(const ShadeParams& p)
    {
        if constexpr (S == Shading::Phong) return of(p);
        else return lanes;
    }
    const LightingLanes<W>& of(const ShadeParams& p)
    {
        if (p.shading == Shading::Phong && (!ready || lanes.material != p.material || lanes.lights != p.lights ||
                                            lanes.vertexColors != p.vertexColors)) {
            lanes.prepare(*p.material, *p.lights, p.vertexColors);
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
template<Shading S, int W, bool C = false>
[[gnu::always_inline]] inline vvec3<W> shadeBlended(const RasterTriangle* const* bySlot, vint<W> slots, const std::uint32_t* slot,
                             unsigned group, const LightingLanes<W>& lighting, vint<W> px, int py, vfloat<W> depth)
{
    using I = vint<W>;
    ShadeInputs<W> in;
    const std::uint32_t first = slot[__builtin_ctz(group)];
    const RasterTriangle& t0 = *bySlot[first - 1];
    // Each other triangle of the group, with the mask of its lanes.
    const auto forOthers = [&](auto&& f) __attribute__((always_inline)) {
        for (unsigned rest = group & ~bits(slots == I(std::int32_t(first))); rest != 0;) {
            const std::uint32_t sk = slot[__builtin_ctz(rest)];
            const vbool<W> m = slots == I(std::int32_t(sk));
            f(*bySlot[sk - 1], m);
            rest &= ~bits(m);
        }
    };
    // Phong's eye positions are blended in only if a lane needs them
    // (shadeInputs): nine of the most selects per triangle, rarely read.
    broadcastInputs<S, W, C, false>(t0, in);
    I originX(t0.minX), originY(t0.minY);
    forOthers([&](const RasterTriangle& t, vbool<W> m) __attribute__((always_inline)) {
        blendInputs<S, W, C, false>(t, m, in);
        originX = select(m, I(t.minX), originX);
        originY = select(m, I(t.minY), originY);
    });
    // Exact integer offsets, converted like DepthLanes::dx: the same floats as shadeRun's.
    in.dx = toFloat(px - originX);
    in.dy = toFloat(I(py) - originY);
    if constexpr (S == Shading::Phong) setPixels(in, toFloat(px), float(py), depth);
    return shadeInputs<S, W, C>(in, lighting, [&] {
        vvec3<W>* P = in.attribute[0];
        for (int v = 0; v < 3; ++v) P[v] = broadcast<W>(t0.vertex[v]->eyePos);
        forOthers([&](const RasterTriangle& t, vbool<W> m) __attribute__((always_inline)) {
            for (int v = 0; v < 3; ++v) P[v] = select(m, broadcast<W>(t.vertex[v]->eyePos), P[v]);
        });
        return static_cast<const vvec3<W>*>(P);
    });
}

template<int W> inline void storeColor(const TileBuffers& tile, std::size_t o, vbool<W> m, const vvec3<W>& c)
{
    using F = vfloat<W>;
    storeWhere(m, tile.red + o, c.x, F::load(tile.red + o));
    storeWhere(m, tile.green + o, c.y, F::load(tile.green + o));
    storeWhere(m, tile.blue + o, c.z, F::load(tile.blue + o));
}

// The same for a window of rows of four (loadRows4 / storeRows4) at o.
template<int W>
inline void storeColorRows4(const TileBuffers& tile, std::size_t o, std::size_t stride, vbool<W> m, const vvec3<W>& c)
{
    storeRows4Where(m, tile.red + o, stride, c.x, loadRows4(tile.red + o, stride));
    storeRows4Where(m, tile.green + o, stride, c.y, loadRows4(tile.green + o, stride));
    storeRows4Where(m, tile.blue + o, stride, c.z, loadRows4(tile.blue + o, stride));
}

// Calls body(shading, colored), std::integral_constant<Shading, s> and
// std::bool_constant: one switch from p's run-time shading to the kernels
// compiled for each, and whether it interpolates vertex colours per pixel
// (Phong of a mesh with colours; Flat and Gouraud colours were lit with them).
// MayColor false: the caller knows p has no vertex colours, and the kernels
// for them are not instantiated.
template<bool MayColor = true, class Body> inline decltype(auto) withShadingOf(const ShadeParams& p, Body&& body)
{
    switch (p.shading) {
    case Shading::Flat: return body(std::integral_constant<Shading, Shading::Flat>{}, std::false_type{});
    case Shading::Gouraud: return body(std::integral_constant<Shading, Shading::Gouraud>{}, std::false_type{});
    case Shading::Phong: break;
    }
    if constexpr (MayColor)
        if (p.vertexColors) return body(std::integral_constant<Shading, Shading::Phong>{}, std::true_type{});
    return body(std::integral_constant<Shading, Shading::Phong>{}, std::false_type{});
}

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE
