// Rays through pixels, with the renderer's camera (a View, resolved once for
// the renderer and the picker alike).
//
// Image point (sx, sy) (continuous, y down, pixel (x, y) covering [x, x+1) x
// [y, y+1)) maps to NDC (2 sx / W - 1, 1 - 2 sy / H), the inverse of the
// viewport mapping in geometry/triangle_setup.cpp.
// - A perspective View: the ray starts at the eye and its direction is scaled
//   so that its eye-space z component is -1: the ray parameter t then *is*
//   the eye-space depth, and the rasterizer's clip range becomes
//   tnear = near, tfar = far.
// - Any other projection (orthographic, or an affine one given as a matrix):
//   the ray runs from the pixel's point on the near plane (clip depth 0) to
//   its point on the far plane (depth 1), t from 0 to 1.
// (Embree keeps t when it moves a ray into an instance's object space, since
// that map is affine.)
#pragma once

#include "phongrast/view.h"

namespace phongrast {

struct PickRay {
    glm::vec3 origin;    // world space
    glm::vec3 direction; // world space, not unit
    float tnear, tfar;
};

class PickCamera {
public:
    PickCamera() = default;
    explicit PickCamera(const View& view);

    // The ray through pick coordinates (x, y), i.e. image point (x + 1/2, y + 1/2).
    PickRay rayAt(float x, float y) const;

    int width() const { return view_.width; }
    int height() const { return view_.height; }
    const glm::mat4& eyeFromWorld() const { return view_.eyeFromWorld; }

private:
    View view_;
    glm::dmat4 worldFromEye_{1.0};
    glm::dmat4 eyeFromClip_{1.0};
    glm::vec3 eye_{0.0f};
};

} // namespace phongrast
