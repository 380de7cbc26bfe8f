#include "geometry/clip_triangle.h"

#include "geometry/fixed_point.h"

#include <algorithm>

namespace phongrast {
namespace {

constexpr int kPlaneCount = 6;

// Signed distance to plane i, >= 0 inside. In double: a vertex at 1e12 would
// lose the whole guard band (about 1e3 w) in a float sum, and the
// intersection of an edge between two such vertices would land anywhere.
double planeDistance(const glm::vec4& v, int plane, const ClipPlanes& p)
{
    const double x = v.x, y = v.y, z = v.z, w = v.w;
    switch (plane) {
    case 0: return z;                          // near
    case 1: return w - z;                      // far
    case 2: return x + double(p.guardX) * w;   // left guard band
    case 3: return double(p.guardX) * w - x;   // right
    case 4: return y + double(p.guardY) * w;   // bottom
    default: return double(p.guardY) * w - y;  // top
    }
}

// The point of edge inside -> outside on plane i, t = dIn / (dIn - dOut),
// interpolated in double (the ends may be huge and the result small), with
// the plane's own coordinate set exactly onto the plane: the vertex is then
// inside every later float outcode test, and rounding cannot move it back out.
ClipVertex intersect(const ClipVertex& in, const ClipVertex& out, double t, int plane, const ClipPlanes& p)
{
    const auto mix = [t](float a, float b) { return float(double(a) + (double(b) - double(a)) * t); };
    ClipVertex v;
    for (int k = 0; k < 4; ++k) v.clip[k] = mix(in.clip[k], out.clip[k]);
    for (int k = 0; k < 3; ++k) {
        v.eyePos[k] = mix(in.eyePos[k], out.eyePos[k]);
        v.eyeNormal[k] = mix(in.eyeNormal[k], out.eyeNormal[k]);
        v.color[k] = mix(in.color[k], out.color[k]);
    }
    switch (plane) {
    case 0: v.clip.z = 0.0f; break;
    case 1: v.clip.z = v.clip.w; break;
    case 2: v.clip.x = -p.guardX * v.clip.w; break;
    case 3: v.clip.x = p.guardX * v.clip.w; break;
    case 4: v.clip.y = -p.guardY * v.clip.w; break;
    default: v.clip.y = p.guardY * v.clip.w; break;
    }
    return v;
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
            const double dp = planeDistance(p.clip, plane, planes);
            const double dq = planeDistance(q.clip, plane, planes);
            const bool pIn = dp >= 0.0, qIn = dq >= 0.0;
            if (pIn) next[kept++] = p;
            if (pIn != qIn) {
                // Always interpolate from the inside vertex so that the edge
                // shared with a neighbour yields the very same new vertex.
                next[kept++] = pIn ? intersect(p, q, dp / (dp - dq), plane, planes)
                                   : intersect(q, p, dq / (dq - dp), plane, planes);
            }
        }
        std::swap(in, next);
        count = kept;
    }
    std::copy(in, in + count, out);
    return count;
}

} // namespace phongrast
