// The reference renderer's account of one pixel: which triangle won it and
// the points whose lighting made its colour. For the tests and for the fuzz
// harness's guard at the model's one discontinuity (tests/fuzz/fuzz_soup.cpp).
//
// The illumination equation steps where N.L crosses 0 for some light: the
// specular term ks Ip max(R.V, 0)^n is switched on by [N.L > 0], and at
// N.L = 0 it need not be 0 (R = -L there, and R.V = -L.V may be close to 1
// for a light grazing the surface from behind the viewer). Two correct
// implementations whose N.L differ by one rounding may then differ by the
// whole specular term at that pixel; smallestLightCosine says how close to
// the step a pixel's shading points lie.
#pragma once

#include "phongrast/render.h"

#include <glm/glm.hpp>

#include <limits>

namespace phongrast {

struct ReferencePixel {
    bool covered = false;     // some triangle won the pixel
    Shading shading = Shading::Phong;
    int points = 0;           // Phong: 1 (the pixel); Gouraud: 3 (the triangle's vertices); flat: 1 (the centroid)
    glm::vec3 eyePosition[3]{}, eyeNormal[3]{};
    // min over the points and over the lights of |N.L|; infinity without lights
    float smallestLightCosine = std::numeric_limits<float>::infinity();
};

// Renders the scene as renderReference() does and reports pixel (x, y).
ReferencePixel probeReferencePixel(const Scene& scene, const RenderOptions& options, int x, int y);

} // namespace phongrast
