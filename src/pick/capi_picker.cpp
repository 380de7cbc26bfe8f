// The C API's picker (phongrast/phongrast_c.h), in the pick library beside
// the Picker it wraps. Its errors go through the core library's handler
// (capi::runGuarded), so that they share the thread's message and the
// callback with every other C function.
#include "capi/capi_internal.h"

#include "phongrast/error.h"
#include "phongrast/pick.h"
#include "phongrast/render.h"

#include <optional>
#include <string>
#include <vector>

using namespace phongrast;
using namespace phongrast::capi;

struct phongrast_picker {
    Picker picker;
};

namespace {

void store(phongrast_pick_hit& out, const PickHit& h)
{
    out.object_id = h.objectId;
    out.triangle_id = h.triangleId;
    capi::store(out.barycentric, h.barycentric);
    capi::store(out.world_position, h.worldPosition);
    capi::store(out.eye_position, h.eyePosition);
    capi::store(out.world_normal, h.worldNormal);
    capi::store(out.eye_normal, h.eyeNormal);
    out.distance = h.distance;
    out.depth = h.depth;
}

} // namespace

extern "C" {

phongrast_error phongrast_picker_create(const phongrast_scene* scene, int width, int height, int threads,
                                        phongrast_picker** out) noexcept
{
    return guarded(__func__, [&] {
        phongrast_picker*& o = clearedOut(out, "out");
        const phongrast_scene& s = deref(scene, "scene");
        // PickOptions takes any count (<= 0 meaning all CPUs); the C API
        // holds it to the renderer's range, so that a negative count is an
        // error rather than "all".
        if (threads < 0 || threads > kMaxThreads)
            throw Error("picker: thread count " + std::to_string(threads) + " is outside 0 .. " +
                        std::to_string(kMaxThreads));
        PickOptions options;
        options.width = width;
        options.height = height;
        options.threads = threads;
        o = new phongrast_picker{Picker(s.prepared, options)};
    });
}

void phongrast_picker_destroy(phongrast_picker* picker) noexcept { delete picker; }

phongrast_error phongrast_picker_update(phongrast_picker* picker, const phongrast_scene* scene) noexcept
{
    return guarded(__func__, [&] {
        phongrast_picker& p = deref(picker, "picker");
        p.picker.update(deref(scene, "scene").prepared);
    });
}

phongrast_error phongrast_picker_pick(const phongrast_picker* picker, float x, float y, phongrast_pick_hit* hit,
                                      int* is_hit) noexcept
{
    return guarded(__func__, [&] {
        const phongrast_picker& p = deref(picker, "picker");
        phongrast_pick_hit& h = deref(hit, "hit");
        int& isHit = deref(is_hit, "is_hit");
        const std::optional<PickHit> found = p.picker.pick(x, y);
        isHit = found ? 1 : 0;
        if (found) store(h, *found);
    });
}

phongrast_error phongrast_picker_pick_many(const phongrast_picker* picker, const float* xy, std::size_t count,
                                           phongrast_pick_hit* hits, int* is_hit) noexcept
{
    return guarded(__func__, [&] {
        const phongrast_picker& p = deref(picker, "picker");
        checkArray(xy, count, 2 * sizeof(float), "xy");
        checkArray(hits, count, sizeof(phongrast_pick_hit), "hits");
        checkArray(is_hit, count, sizeof(int), "is_hit");
        std::vector<glm::vec2> points(count);
        for (std::size_t i = 0; i < count; ++i) points[i] = glm::vec2(xy[2 * i], xy[2 * i + 1]);
        std::vector<std::optional<PickHit>> found(count);
        p.picker.pickMany(points, found); // throws before anything is written below
        for (std::size_t i = 0; i < count; ++i) {
            is_hit[i] = found[i] ? 1 : 0;
            if (found[i]) store(hits[i], *found[i]);
        }
    });
}

} // extern "C"
