#include "pick/pick_trace.h"

#include "pick/pick_hit.h"

namespace phongrast {
namespace {

template <int W> struct Packet;
template <> struct Packet<4> {
    using RayHit = RTCRayHit4;
    static void intersect(const int* valid, RTCScene s, RTCIntersectContext* c, RayHit* r) { rtcIntersect4(valid, s, c, r); }
};
template <> struct Packet<8> {
    using RayHit = RTCRayHit8;
    static void intersect(const int* valid, RTCScene s, RTCIntersectContext* c, RayHit* r) { rtcIntersect8(valid, s, c, r); }
};
template <> struct Packet<16> {
    using RayHit = RTCRayHit16;
    static void intersect(const int* valid, RTCScene s, RTCIntersectContext* c, RayHit* r) { rtcIntersect16(valid, s, c, r); }
};

std::optional<PickHit> resolve(const PickView& view, unsigned instID, unsigned primID, float u, float v)
{
    if (instID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    return makePickHit(view.scene.instance(instID), instID, primID, u, v, view.camera.eyeFromWorld());
}

template <int W>
void tracePacketW(const PickView& view, const glm::vec2* points, int count, bool coherent, std::optional<PickHit>* out)
{
    static_assert(alignof(typename Packet<W>::RayHit) >= 4 * W, "Embree needs 4 W byte alignment");
    typename Packet<W>::RayHit rh;
    alignas(64) int valid[W];
    for (int i = 0; i < W; ++i) {
        // Inactive lanes get a harmless ray too: Embree may load every lane.
        const PickRay ray = view.camera.rayAt(points[i < count ? i : 0].x, points[i < count ? i : 0].y);
        valid[i] = i < count ? -1 : 0;
        rh.ray.org_x[i] = ray.origin.x;
        rh.ray.org_y[i] = ray.origin.y;
        rh.ray.org_z[i] = ray.origin.z;
        rh.ray.tnear[i] = ray.tnear;
        rh.ray.dir_x[i] = ray.direction.x;
        rh.ray.dir_y[i] = ray.direction.y;
        rh.ray.dir_z[i] = ray.direction.z;
        rh.ray.time[i] = 0.0f;
        rh.ray.tfar[i] = ray.tfar;
        rh.ray.mask[i] = 0xFFFFFFFFu;
        rh.ray.id[i] = unsigned(i);
        rh.ray.flags[i] = 0;
        rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    Packet<W>::intersect(valid, view.scene.top(), &context, &rh);
    for (int i = 0; i < count; ++i)
        out[i] = resolve(view, rh.hit.instID[0][i], rh.hit.primID[i], rh.hit.u[i], rh.hit.v[i]);
}

} // namespace

std::optional<PickHit> traceOne(const PickView& view, glm::vec2 point)
{
    const PickRay ray = view.camera.rayAt(point.x, point.y);
    RTCRayHit rh;
    rh.ray.org_x = ray.origin.x;
    rh.ray.org_y = ray.origin.y;
    rh.ray.org_z = ray.origin.z;
    rh.ray.tnear = ray.tnear;
    rh.ray.dir_x = ray.direction.x;
    rh.ray.dir_y = ray.direction.y;
    rh.ray.dir_z = ray.direction.z;
    rh.ray.time = 0.0f;
    rh.ray.tfar = ray.tfar;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    rtcIntersect1(view.scene.top(), &context, &rh);
    return resolve(view, rh.hit.instID[0], rh.hit.primID, rh.hit.u, rh.hit.v);
}

void tracePacket(const PickView& view, int width, const glm::vec2* points, int count, bool coherent,
                 std::optional<PickHit>* out)
{
    switch (width) {
    case 16: tracePacketW<16>(view, points, count, coherent, out); return;
    case 8: tracePacketW<8>(view, points, count, coherent, out); return;
    case 4: tracePacketW<4>(view, points, count, coherent, out); return;
    default:
        for (int i = 0; i < count; ++i) out[i] = traceOne(view, points[i]);
    }
}

} // namespace phongrast
