// Triangle setup: from three clipped vertices to what the rasterizer needs.
// Shared by the reference and the fast path, so both cover the same pixels
// and compute bit-identical depth.
//
// Edge functions (fixed point, see fixed_point.h): vertices are reordered so
// that the interior is positive; edge i runs from vertex i+1 to vertex i+2
// (opposite vertex i) and
//     E_i(p) = stepX_i (p.x - x_{i+1}) + stepY_i (p.y - y_{i+1})
// in subpixel units. A pixel is covered when E_i + bias_i >= 0 for all three
// edges, bias_i = 0 for a top or left edge and -1 otherwise (top-left rule in
// y-down screen space: a top edge is horizontal with the interior below, a
// left edge goes up). So a pixel centre on an edge shared by two triangles
// belongs to exactly one of them.
//
// Depth and the interpolation planes are affine in pixel offsets from the
// bounding box origin (dx = x - minX, dy = y - minY):
//     q(dx, dy) = (q.c + q.a dx) + q.b dy      (float, in this order, no FMA)
#pragma once

#include "geometry/face_normal.h"
#include "geometry/fixed_point.h"
#include "pipeline/frame_data.h"

#include <cstddef>
#include <cstdint>

namespace phongrast {



ScreenVertex projectVertex(const glm::vec4& clip, const Viewport& viewport);

// Sets up one clipped triangle from its vertices and their projections.
// Returns false when it is culled: facing, degenerate after snapping, or
// covering no pixel centre of the viewport's bounding box. The vertices must
// outlive `out` (it keeps pointers to them). Planes are left unset when
// `interpolates` is false (flat shading).
bool setupTriangle(const ClipVertex* const vertex[3], const ScreenVertex screen[3], const Viewport& viewport,
                   bool interpolates, RasterTriangle& out);

// The same, projecting the vertices itself.
bool setupTriangle(const ClipVertex& v0, const ClipVertex& v1, const ClipVertex& v2,
                   const Viewport& viewport, RasterTriangle& out);

// Edge i's steps, and its biased value at pixel offset (dx, dy) from the box
// origin in int64. Also called from the per-ISA kernels: static, so that each translation
// unit keeps its own copy compiled with its own flags (an inline function
// would let the linker pick one, say the AVX-512 unit's, for every caller).
static inline std::int32_t stepX(const RasterTriangle& t, int i)
{
    return i < 2 ? t.stepX01[i] : -(t.stepX01[0] + t.stepX01[1]);
}
static inline std::int32_t stepY(const RasterTriangle& t, int i)
{
    return i < 2 ? t.stepY01[i] : -(t.stepY01[0] + t.stepY01[1]);
}
// Always inlined: the kernels call it per triangle, where a call costs as much as the work.
[[gnu::always_inline]] static inline std::int64_t edgeAt(const RasterTriangle& t, int i, std::int64_t dx, std::int64_t dy)
{
    return t.edgeAtOrigin[i] + std::int64_t(stepX(t, i)) * kSubpixelScale * dx +
           std::int64_t(stepY(t, i)) * kSubpixelScale * dy;
}

// Edge i's extremes over the pixel centres of the image box [x0, x1] x
// [y0, y1] (an affine function's extremes lie at corners): the largest is
// negative when the whole box is outside the edge, the smallest >= 0 when
// the whole box is inside it.
static inline std::int64_t maxEdgeOver(const RasterTriangle& t, int i, int x0, int y0, int x1, int y1)
{
    return edgeAt(t, i, (stepX(t, i) > 0 ? x1 : x0) - t.minX, (stepY(t, i) > 0 ? y1 : y0) - t.minY);
}
static inline std::int64_t minEdgeOver(const RasterTriangle& t, int i, int x0, int y0, int x1, int y1)
{
    return edgeAt(t, i, (stepX(t, i) > 0 ? x0 : x1) - t.minX, (stepY(t, i) > 0 ? y0 : y1) - t.minY);
}

// Whether the triangle covers a pixel centre of its box, for a box of at
// most 2 x 2 pixels (set-up's early test; the SIMD set-up tests the same
// centres with the same integers).
static inline bool coversABoxCentre(const RasterTriangle& t)
{
    for (int dy = 0; dy <= t.maxY - t.minY; ++dy)
        for (int dx = 0; dx <= t.maxX - t.minX; ++dx)
            if (edgeAt(t, 0, dx, dy) >= 0 && edgeAt(t, 1, dx, dy) >= 0 && edgeAt(t, 2, dx, dy) >= 0) return true;
    return false;
}

// Twice the triangle's area in subpixels squared (> 0): the unbiased edge
// values sum to it at every point.
inline std::int64_t doubleArea(const RasterTriangle& t)
{
    return (t.edgeAtOrigin[0] - t.bias[0]) + (t.edgeAtOrigin[1] - t.bias[1]) + (t.edgeAtOrigin[2] - t.bias[2]);
}

// Unit eye-space normal of the triangle as submitted, normalize((b - a) x
// (c - a)), or +Z when it has no area in eye space: Phong's fallback where the
// interpolated normal vanishes. Computed on demand (rarely needed).
inline glm::vec3 geometricNormal(const RasterTriangle& t)
{
    const ClipVertex* a = t.vertex[0];
    const ClipVertex* b = t.frontFacing ? t.vertex[2] : t.vertex[1];
    const ClipVertex* c = t.frontFacing ? t.vertex[1] : t.vertex[2];
    return unitFaceNormal(a->eyePos, b->eyePos, c->eyePos, glm::vec3(0.0f, 0.0f, 1.0f));
}

// A lower bound of the depths depthAt() gives t at the pixel centres of the
// box [dx0, dx1] x [dy0, dy1] (offsets from t's box origin): the plane's
// least corner value, lowered by far more than float rounding can move
// (c + a dx) + b dy or this bound itself (each of the few float operations
// here or in depthAt errs by at most 2^-24 of `size`; 2^-19 of it is 32 such
// errors), then clamped as depthAt clamps. Float, as it runs for every
// triangle and every triangle-tile pair. Static for the kernels, like stepX.
static inline float depthLowerBound(const RasterTriangle& t, int dx0, int dy0, int dx1, int dy1)
{
    const float c = t.depth.c;
    const float ax0 = t.depth.a * float(dx0), ax1 = t.depth.a * float(dx1);
    const float by0 = t.depth.b * float(dy0), by1 = t.depth.b * float(dy1);
    const float axLo = ax0 < ax1 ? ax0 : ax1, byLo = by0 < by1 ? by0 : by1;
    const float ax = ax0 < 0.0f ? -ax0 : ax0, ax1Abs = ax1 < 0.0f ? -ax1 : ax1;
    const float by = by0 < 0.0f ? -by0 : by0, by1Abs = by1 < 0.0f ? -by1 : by1;
    const float size = (c < 0.0f ? -c : c) + (ax > ax1Abs ? ax : ax1Abs) + (by > by1Abs ? by : by1Abs);
    const float lo = ((c + axLo) + byLo) - (size * 0x1p-19f + 0x1p-100f);
    return lo <= 0.0f ? 0.0f : lo >= 1.0f ? 1.0f : lo;
}

// At most every depth t has at a pixel it covers (its whole box's lower
// bound): a triangle-tile pair can be skipped on this alone, without
// reading the triangle, once the tile's stored depths all lie below it.
static inline float nearestDepth(const RasterTriangle& t)
{
    return depthLowerBound(t, 0, 0, t.maxX - t.minX, t.maxY - t.minY);
}

// Depth at a pixel, exactly as every path computes it.
inline float depthAt(const RasterTriangle& t, int x, int y)
{
    float z = t.depth.at(float(x - t.minX), float(y - t.minY));
    return z < 0.0f ? 0.0f : (z > 1.0f ? 1.0f : z);
}

} // namespace phongrast
