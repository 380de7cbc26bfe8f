// Tracing pick rays: one at a time (rtcIntersect1) or in packets of W = 4, 8
// or 16 rays (rtcIntersect4/8/16). The packet code is written once as a
// template over W; lanes past the end of a partial packet are switched off in
// the valid mask (-1 on, 0 off).
//
// Alignment: rtcIntersectW needs its RTCRayHitW aligned to 4 W bytes (16, 32,
// 64); the RTCRayHitW types carry that alignment themselves, and the valid
// mask gets alignas(64) as well.
#pragma once

#include "phongrast/pick.h"
#include "pick/pick_camera.h"
#include "pick/pick_scene.h"

namespace phongrast {

struct PickView {
    const PickScene& scene;
    const PickCamera& camera;
};

std::optional<PickHit> traceOne(const PickView& view, glm::vec2 point);

// Traces count <= width points (width = 1, 4, 8 or 16) and writes out[0 .. count).
// coherent: the points are neighbours (a rectangle), which lets Embree's
// packet traversal share more work.
void tracePacket(const PickView& view, int width, const glm::vec2* points, int count, bool coherent,
                 std::optional<PickHit>* out);

} // namespace phongrast
