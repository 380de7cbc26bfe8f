#include "pick/pick_camera.h"

namespace phongrast {

PickCamera::PickCamera(const FrameContext& frame, int width, int height)
    : width_(width), height_(height), eyeFromWorld_(frame.eyeFromWorld), near_(frame.camera.near),
      far_(frame.camera.far)
{
    const glm::dmat4 worldFromEye = glm::inverse(glm::dmat4(frame.eyeFromWorld));
    worldFromEyeLinear_ = glm::dmat3(worldFromEye);
    eye_ = glm::vec3(worldFromEye[3]);
    eyeFromClip_ = glm::inverse(glm::dmat4(frame.clipFromEye));
}

PickRay PickCamera::rayAt(float x, float y) const
{
    // Double precision: the direction is the one float rounding away from exact.
    const double sx = double(x) + 0.5, sy = double(y) + 0.5;
    const glm::dvec4 ndc(2.0 * sx / width_ - 1.0, 1.0 - 2.0 * sy / height_, 0.0, 1.0);
    const glm::dvec4 onNear = eyeFromClip_ * ndc; // a point on the near plane, homogeneous
    const glm::dvec3 p = glm::dvec3(onNear) / onNear.w;
    const glm::dvec3 eyeDirection = p / -p.z; // eye-space z = -1
    PickRay ray;
    ray.origin = eye_;
    ray.direction = glm::vec3(worldFromEyeLinear_ * eyeDirection);
    ray.tnear = near_;
    ray.tfar = far_;
    return ray;
}

} // namespace phongrast
