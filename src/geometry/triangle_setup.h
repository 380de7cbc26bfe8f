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

#include "geometry/clip_vertex.h"
#include "phongrast/render.h"

#include <cstdint>

namespace phongrast {

struct Plane {
    float a, b, c;
    float at(float dx, float dy) const { return (c + a * dx) + b * dy; }
};

struct RasterTriangle {
    // Fixed-point vertices, interior-positive order.
    std::int32_t x[3], y[3];
    // Edge i: coefficients and biased value at the centre of pixel (minX, minY).
    std::int64_t stepX[3], stepY[3];
    std::int64_t edgeAtOrigin[3]; // includes bias
    std::int64_t bias[3];         // 0 for a top or left edge, -1 otherwise
    std::int64_t area2; // E_0 + E_1 + E_2 = twice the signed area, > 0
    // Inclusive pixel bounding box, clipped to the viewport.
    int minX, minY, maxX, maxY;
    Plane depth;   // window depth z/w in [0, 1], clamped on use
    // Perspective-correct barycentrics: b_i = plane_i / invW for i = 1, 2
    // (b_0 = 1 - b_1 - b_2). With Interpolation::Linear, invW == 1.
    Plane invW, bary1, bary2;
    // The three vertices (eye position, normal, Gouraud colour), in the same
    // order as x, y. They point into storage that outlives the triangle: the
    // frame's vertex arrays, or the clipper's output (primitive_assembly.h).
    const ClipVertex* vertex[3];
    float invWVertex[3];       // 1 / w of each vertex (1 for Linear)
    glm::vec3 flatColor;       // Shading::Flat: the triangle's one colour
    glm::vec3 geometricNormal; // unit eye-space face normal (fallback for a zero normal)
    std::uint32_t triangleId;  // index within its mesh
    std::uint32_t objectId;    // mesh index
    bool frontFacing;
};

struct Viewport {
    int width, height;
    Cull cull;
    Interpolation interpolation;
};

// Projects, snaps and sets up one clipped triangle. Returns false when it is
// culled: facing, degenerate after snapping, or covering no pixel centre of
// the viewport's bounding box. The vertices must outlive `out` (it keeps
// pointers to them).
bool setupTriangle(const ClipVertex& v0, const ClipVertex& v1, const ClipVertex& v2,
                   const Viewport& viewport, RasterTriangle& out);

// Depth at a pixel, exactly as every path computes it.
inline float depthAt(const RasterTriangle& t, int x, int y)
{
    float z = t.depth.at(float(x - t.minX), float(y - t.minY));
    return z < 0.0f ? 0.0f : (z > 1.0f ? 1.0f : z);
}

} // namespace phongrast
