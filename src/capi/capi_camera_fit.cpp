// The C API's cameras fitted to a bounding sphere (phongrast/camera_fit.h).
#include "capi/capi_internal.h"

#include "phongrast/camera_fit.h"

#include <cmath>

using namespace phongrast;
using namespace phongrast::capi;

namespace {

glm::vec4 checkedSphere(const float* sphere)
{
    deref(sphere, "sphere");
    const glm::vec4 s(sphere[0], sphere[1], sphere[2], sphere[3]);
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.z) || !std::isfinite(s.w) || !(s.w > 0.0f))
        throw ArgumentError("sphere must be finite with a positive radius, not (" + std::to_string(s.x) + ", " +
                            std::to_string(s.y) + ", " + std::to_string(s.z) + ") radius " + std::to_string(s.w));
    return s;
}

} // namespace

phongrast_error phongrast_scene_bounding_sphere(const phongrast_scene* scene, float sphere_out[4]) noexcept
{
    return guarded(__func__, [&] {
        const phongrast_scene& s = deref(scene, "scene");
        deref(sphere_out, "sphere_out");
        const glm::vec4 sphere = s.prepared.boundingSphere();
        for (int i = 0; i < 4; ++i) sphere_out[i] = sphere[i];
    });
}

phongrast_error phongrast_quick_look_camera(const float sphere[4], phongrast_camera* camera_out) noexcept
{
    return guarded(__func__, [&] {
        const glm::vec4 s = checkedSphere(sphere);
        deref(camera_out, "camera_out");
        storeCamera(camera_out, quickLookCamera(s));
    });
}

phongrast_error phongrast_camera_fit_near_far(phongrast_camera* camera, const float sphere[4]) noexcept
{
    return guarded(__func__, [&] {
        const glm::vec4 s = checkedSphere(sphere);
        phongrast_camera& c = deref(camera, "camera");
        Camera fitted = toCamera(c);
        fitNearFar(fitted, s);
        c.near_plane = fitted.near;
        c.far_plane = fitted.far;
    });
}
