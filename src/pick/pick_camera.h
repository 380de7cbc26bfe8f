// Rays through pixels, with the renderer's camera.
//
// The camera is resolved by makeFrameContext, exactly as for a frame. Image
// point (sx, sy) (continuous, y down, pixel (x, y) covering [x, x+1) x
// [y, y+1)) maps to NDC (2 sx / W - 1, 1 - 2 sy / H), the inverse of the
// viewport mapping in geometry/triangle_setup.cpp. The ray starts at the eye
// and its direction is scaled so that its eye-space z component is -1: the
// ray parameter t then *is* the eye-space depth, and the rasterizer's clip
// range becomes tnear = near, tfar = far. (Embree keeps t when it moves a ray
// into an instance's object space, since that map is affine.)
#pragma once

#include "frame/frame_context.h"

namespace phongrast {

struct PickRay {
    glm::vec3 origin;    // world space: the eye
    glm::vec3 direction; // world space, not unit: eye-space z component is -1
    float tnear, tfar;   // eye-space depth range
};

class PickCamera {
public:
    PickCamera() = default;
    PickCamera(const FrameContext& frame, int width, int height);

    // The ray through pick coordinates (x, y), i.e. image point (x + 1/2, y + 1/2).
    PickRay rayAt(float x, float y) const;

    int width() const { return width_; }
    int height() const { return height_; }
    const glm::mat4& eyeFromWorld() const { return eyeFromWorld_; }

private:
    int width_ = 0, height_ = 0;
    glm::mat4 eyeFromWorld_{1.0f};
    glm::dmat3 worldFromEyeLinear_{1.0};
    glm::dmat4 eyeFromClip_{1.0};
    glm::vec3 eye_{0.0f};
    float near_ = 0.0f, far_ = 0.0f;
};

} // namespace phongrast
