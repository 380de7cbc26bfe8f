// Homogeneous clipping of one triangle (Sutherland-Hodgman).
//
// Planes, in clip space of a [0, 1]-depth projection: near z >= 0, far z <= w,
// and the guard band |x| <= gx w, |y| <= gy w (gx, gy put the band at
// kGuardBandPixels around the viewport, see fixed_point.h). After near
// clipping w >= near > 0, so no later step divides by w <= 0.
#pragma once

#include "pipeline/frame_data.h"

namespace phongrast {

// At most 3 + 6 vertices: each plane adds at most one.
inline constexpr int kMaxClippedVertices = 9;


ClipPlanes makeClipPlanes(int width, int height);

// Bit i of the result is set when v is outside plane i.
unsigned outcode(const glm::vec4& clip, const ClipPlanes& planes);

// Clips triangle (a, b, c) into a convex polygon written to out; returns its
// vertex count (0 when nothing is left). Vertices on a shared edge are computed
// the same way from both triangles, so clipped meshes stay watertight.
int clipTriangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                 const ClipPlanes& planes, ClipVertex out[kMaxClippedVertices]);

} // namespace phongrast
