#include "geometry/triangle_setup.h"

#include "geometry/fixed_point.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace phongrast {
namespace {

bool isTopLeft(std::int64_t dx, std::int64_t dy) { return (dy == 0 && dx > 0) || dy < 0; }

// Plane through three per-vertex values, in pixel offsets from the box
// origin. lambda_i = E_i / area2 is affine in the pixel position: it grows by
// stepX_i 256 / area2 per pixel in x, stepY_i 256 / area2 in y, and is the
// unbiased edge value over area2 at the origin.
struct BarycentricPlanes {
    double a[3], b[3], c[3];
};

BarycentricPlanes barycentricPlanes(const RasterTriangle& t, std::int64_t area2)
{
    BarycentricPlanes p;
    const double inv = 1.0 / double(area2);
    for (int i = 0; i < 3; ++i) {
        p.a[i] = double(stepX(t, i)) * kSubpixelScale * inv;
        p.b[i] = double(stepY(t, i)) * kSubpixelScale * inv;
        p.c[i] = double(t.edgeAtOrigin[i] - t.bias[i]) * inv;
    }
    return p;
}

Plane makePlane(const BarycentricPlanes& p, double v0, double v1, double v2)
{
    return {float(p.a[0] * v0 + p.a[1] * v1 + p.a[2] * v2), float(p.b[0] * v0 + p.b[1] * v1 + p.b[2] * v2),
            float(p.c[0] * v0 + p.c[1] * v1 + p.c[2] * v2)};
}

} // namespace

ScreenVertex projectVertex(const glm::vec4& c, const Viewport& vp)
{
    ScreenVertex s;
    s.invW = 1.0f / c.w;
    const float xPix = (c.x * s.invW * 0.5f + 0.5f) * float(vp.width);
    const float yPix = (0.5f - c.y * s.invW * 0.5f) * float(vp.height);
    s.x = snapToFixed(xPix);
    s.y = snapToFixed(yPix);
    s.z = c.z * s.invW;
    return s;
}

bool setupTriangle(const ClipVertex& v0, const ClipVertex& v1, const ClipVertex& v2, const Viewport& vp,
                   RasterTriangle& t)
{
    const ClipVertex* v[3] = {&v0, &v1, &v2};
    const ScreenVertex s[3] = {projectVertex(v0.clip, vp), projectVertex(v1.clip, vp), projectVertex(v2.clip, vp)};
    return setupTriangle(v, s, vp, true, t);
}

bool setupTriangle(const ClipVertex* const v[3], const ScreenVertex s[3], const Viewport& vp, bool interpolates,
                   RasterTriangle& t)
{
    std::int32_t x[3] = {s[0].x, s[1].x, s[2].x}, y[3] = {s[0].y, s[1].y, s[2].y};
    std::int64_t area2 = std::int64_t(x[1] - x[0]) * (y[2] - y[0]) - std::int64_t(x[2] - x[0]) * (y[1] - y[0]);
    if (area2 == 0) return false;
    // Counter-clockwise in NDC (y up) is clockwise on screen (y down): negative area.
    t.frontFacing = area2 < 0;
    if ((vp.cull == Cull::Back && !t.frontFacing) || (vp.cull == Cull::Front && t.frontFacing))
        return false;
    int order[3] = {0, 1, 2};
    if (area2 < 0) {
        std::swap(order[1], order[2]);
        std::swap(x[1], x[2]);
        std::swap(y[1], y[2]);
        area2 = -area2;
    }

    // Pixels whose centre 256 p + 128 lies within the fixed-point bounds.
    const std::int32_t loX = std::min({x[0], x[1], x[2]}), hiX = std::max({x[0], x[1], x[2]});
    const std::int32_t loY = std::min({y[0], y[1], y[2]}), hiY = std::max({y[0], y[1], y[2]});
    // ceil(a / 256) = floor((a + 255) / 256). Checked in int before the
    // 16-bit box is stored: off the viewport, a bound may not fit.
    const int minX = std::max(0, floorToPixel(loX - kHalfPixel + kSubpixelScale - 1));
    const int minY = std::max(0, floorToPixel(loY - kHalfPixel + kSubpixelScale - 1));
    const int maxX = std::min(vp.width - 1, floorToPixel(hiX - kHalfPixel));
    const int maxY = std::min(vp.height - 1, floorToPixel(hiY - kHalfPixel));
    if (minX > maxX || minY > maxY) return false;
    t.minX = std::int16_t(minX), t.minY = std::int16_t(minY), t.maxX = std::int16_t(maxX), t.maxY = std::int16_t(maxY);

    const std::int64_t originX = std::int64_t(minX) * kSubpixelScale + kHalfPixel;
    const std::int64_t originY = std::int64_t(minY) * kSubpixelScale + kHalfPixel;
    for (int i = 0; i < 3; ++i) {
        const int a = (i + 1) % 3, b = (i + 2) % 3;
        const std::int32_t dx = x[b] - x[a], dy = y[b] - y[a];
        const std::int32_t sx = -dy, sy = dx;
        if (i < 2) t.stepX01[i] = sx, t.stepY01[i] = sy; // edge 2's are derived, and equal these
        const std::int64_t e = std::int64_t(sx) * (originX - x[a]) + std::int64_t(sy) * (originY - y[a]);
        t.bias[i] = isTopLeft(dx, dy) ? 0 : -1;
        t.edgeAtOrigin[i] = e + t.bias[i];
    }

    // A box of at most 2 x 2 pixels (most triangles of a dense mesh): its
    // centres are tested here, and a triangle covering none of them is culled
    // before its record is written, binned and visited by a tile.
    if (maxX - minX < 2 && maxY - minY < 2 && !coversABoxCentre(t)) return false;

    for (int i = 0; i < 3; ++i) t.vertex[i] = v[order[i]];
    const BarycentricPlanes p = barycentricPlanes(t, area2);
    t.depth = makePlane(p, s[order[0]].z, s[order[1]].z, s[order[2]].z);
    if (!interpolates) return true;
    const bool perspective = vp.interpolation == Interpolation::Perspective;
    float invW[3];
    for (int i = 0; i < 3; ++i) invW[i] = perspective ? s[order[i]].invW : 1.0f;
    // Plane i scaled by its vertex's 1/w.
    const auto scaled = [&](int i, double w) { return Plane{float(p.a[i] * w), float(p.b[i] * w), float(p.c[i] * w)}; };
    t.bary0 = scaled(0, invW[0]);
    t.bary1 = scaled(1, invW[1]);
    t.bary2 = scaled(2, invW[2]);
    return true;
}

} // namespace phongrast
