// The eye-space point a pixel shows, from the pixel's position and its depth:
// where Phong lighting happens (PHONG_SPEC.md section 3: "lights each pixel at
// its interpolated eye-space position").
//
// For a triangle that is exactly its perspective-correct interpolated eye
// position, but computed from the view instead of from the triangle's
// vertices: the vertices' eye positions can be huge (a triangle reaching far
// out of the view volume), and interpolating them cancels away the precision
// that a float keeps; the pixel's position and eye depth are always of the
// size of what is seen. So the reference and the fast path, which compute it
// from the same two numbers, agree wherever the pixel is drawn.
//
// Pixel centre (px, py) = (x + 1/2, y + 1/2) in image pixels, y down.
// - Perspective views (clip w = -z_eye): from the eye depth w at the pixel,
//     P = (w (rx.x px + rx.y py + rx.z) + shift.x, w (ry.x px + ry.y py + ry.z) + shift.y, -w),
//   the point of the pixel's view ray at that depth.
// - Affine views (clip w = 1, orthographic): from the window depth d,
//     P_k = row_k.x px + row_k.y py + row_k.z d + row_k.w,
//   the inverse of the projection and viewport.
#pragma once

#include "phongrast/view.h"

#include <glm/glm.hpp>

namespace phongrast {

struct EyeFromPixel {
    bool perspective = true;
    glm::vec3 rx{0.0f}, ry{0.0f}; // perspective
    glm::vec2 shift{0.0f};        // perspective: constant terms (zero but for a projection translating clip x, y)
    glm::vec4 row[3]{};           // affine

    // The scalar definition; the kernels' lanes compute the same with FMA.
    glm::vec3 at(float px, float py, float w, float depth) const
    {
        if (perspective)
            return {w * (rx.x * px + rx.y * py + rx.z) + shift.x, w * (ry.x * px + ry.y * py + ry.z) + shift.y, -w};
        return {row[0].x * px + row[0].y * py + row[0].z * depth + row[0].w,
                row[1].x * px + row[1].y * py + row[1].z * depth + row[1].w,
                row[2].x * px + row[2].y * py + row[2].z * depth + row[2].w};
    }
};

// The map of a View whose projection is perspective (w = -z_eye) or affine
// (w = 1), the two kinds validation accepts; in double, rounded once.
EyeFromPixel makeEyeFromPixel(const View& view);

} // namespace phongrast
