#include "geometry/clip_triangle.h"

#include "geometry/fixed_point.h"

#include <algorithm>

namespace phongrast {
namespace {

constexpr int kPlaneCount = 6;

// Signed distance to plane i, >= 0 inside.
float planeDistance(const glm::vec4& v, int plane, const ClipPlanes& p)
{
    switch (plane) {
    case 0: return v.z;                   // near
    case 1: return v.w - v.z;             // far
    case 2: return v.x + p.guardX * v.w;  // left guard band
    case 3: return p.guardX * v.w - v.x;  // right
    case 4: return v.y + p.guardY * v.w;  // bottom
    default: return p.guardY * v.w - v.y; // top
    }
}

} // namespace

ClipPlanes makeClipPlanes(int width, int height)
{
    // x_pixel = (x_ndc + 1) W / 2 stays within [-G, W + G] for |x_ndc| <= 1 + 2G / W;
    // the band is symmetric in NDC, so use the side that bounds |x_pixel| by G + W.
    const float g = kGuardBandPixels - float(std::max(width, height));
    return {1.0f + 2.0f * g / float(width), 1.0f + 2.0f * g / float(height)};
}

unsigned outcode(const glm::vec4& v, const ClipPlanes& p)
{
    // Plane by plane as planeDistance() numbers them; NaN counts as outside.
    return unsigned(!(v.z >= 0.0f)) | unsigned(!(v.w - v.z >= 0.0f)) << 1 |
           unsigned(!(v.x + p.guardX * v.w >= 0.0f)) << 2 | unsigned(!(p.guardX * v.w - v.x >= 0.0f)) << 3 |
           unsigned(!(v.y + p.guardY * v.w >= 0.0f)) << 4 | unsigned(!(p.guardY * v.w - v.y >= 0.0f)) << 5;
}

int clipTriangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                 const ClipPlanes& planes, ClipVertex out[kMaxClippedVertices])
{
    ClipVertex bufA[kMaxClippedVertices], bufB[kMaxClippedVertices];
    ClipVertex* in = bufA;
    ClipVertex* next = bufB;
    in[0] = a, in[1] = b, in[2] = c;
    int count = 3;
    for (int plane = 0; plane < kPlaneCount && count > 0; ++plane) {
        int kept = 0;
        for (int i = 0; i < count; ++i) {
            const ClipVertex& p = in[i];
            const ClipVertex& q = in[(i + 1) % count];
            const float dp = planeDistance(p.clip, plane, planes);
            const float dq = planeDistance(q.clip, plane, planes);
            const bool pIn = dp >= 0.0f, qIn = dq >= 0.0f;
            if (pIn) next[kept++] = p;
            if (pIn != qIn) {
                // Always interpolate from the inside vertex so that the edge
                // shared with a neighbour yields the very same new vertex.
                next[kept++] = pIn ? lerp(p, q, dp / (dp - dq)) : lerp(q, p, dq / (dq - dp));
            }
        }
        std::swap(in, next);
        count = kept;
    }
    std::copy(in, in + count, out);
    return count;
}

} // namespace phongrast
