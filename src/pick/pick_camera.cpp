#include "pick/pick_camera.h"

namespace phongrast {

PickCamera::PickCamera(const View& view) : view_(view)
{
    worldFromEye_ = glm::inverse(glm::dmat4(view.eyeFromWorld));
    eye_ = glm::vec3(worldFromEye_[3]);
    eyeFromClip_ = glm::inverse(glm::dmat4(view.clipFromEye));
}

PickRay PickCamera::rayAt(float x, float y) const
{
    // Double precision: the direction is the one float rounding away from exact.
    const double sx = double(x) + 0.5, sy = double(y) + 0.5;
    const double nx = 2.0 * sx / view_.width - 1.0, ny = 1.0 - 2.0 * sy / view_.height;
    const auto eyePoint = [&](double depth) {
        const glm::dvec4 p = eyeFromClip_ * glm::dvec4(nx, ny, depth, 1.0); // homogeneous
        return glm::dvec3(p) / p.w;
    };
    PickRay ray;
    if (view_.perspective) {
        const glm::dvec3 onNear = eyePoint(0.0);
        const glm::dvec3 eyeDirection = onNear / -onNear.z; // eye-space z = -1
        ray.origin = eye_;
        ray.direction = glm::vec3(glm::dmat3(worldFromEye_) * eyeDirection);
        ray.tnear = view_.near;
        ray.tfar = view_.far;
    } else {
        const glm::dvec3 a = glm::dvec3(worldFromEye_ * glm::dvec4(eyePoint(0.0), 1.0));
        const glm::dvec3 b = glm::dvec3(worldFromEye_ * glm::dvec4(eyePoint(1.0), 1.0));
        ray.origin = glm::vec3(a);
        ray.direction = glm::vec3(b - a);
        ray.tnear = 0.0f;
        ray.tfar = 1.0f;
    }
    return ray;
}

} // namespace phongrast
