// phongrast — the camera a frame is drawn with, resolved once.
//
// A scene's camera (or, when it has none, BENCH_SCENES.md's quick-look camera
// fitted to its bounding sphere) becomes the two matrices of a View for an
// image of width x height pixels. The renderer, the reference renderer and
// the picker all draw and cast rays with this one View, so their images and
// picks agree.
//
// Spaces: object --model--> world --eyeFromWorld--> eye --clipFromEye--> clip.
// Window depth is clip z / w in [0, 1]; pixel (x, y), y down from the top
// row, is sampled at its centre (x + 1/2, y + 1/2).
#pragma once

#include "phongrast/export.h"

#include <glm/glm.hpp>

namespace phongrast {

struct View {
    int width = 0, height = 0;
    glm::mat4 eyeFromWorld{1.0f};
    glm::mat4 clipFromEye{1.0f};
    // True when clip w is -(eye z), as for every perspective projection: the
    // rays of the image then start at the eye-space origin. Otherwise (an
    // orthographic or other affine projection) each pixel's ray starts on the
    // near plane.
    bool perspective = true;
    // Perspective only: eye-space depths (-z) of the near and far planes.
    float near = 0.0f, far = 0.0f;
};

} // namespace phongrast
