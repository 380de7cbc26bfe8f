// Lights resolved to eye space for one frame: lighting runs in eye
// coordinates (PHONG_SPEC.md section 2), where the viewer sits at the origin.
#pragma once

#include "shade/eye_from_pixel.h"

#include <glm/glm.hpp>

#include <vector>

namespace phongrast {

struct EyePointLight {
    glm::vec3 position;  // eye space
    glm::vec3 intensity; // Ip
    float c1, c2, c3;    // fatt = min(1 / (c1 + c2 d + c3 d^2), 1)
};

struct EyeDirectionalLight {
    glm::vec3 towardsLight; // unit, eye space
    glm::vec3 intensity;
};

// What per-pixel lighting needs of the frame: the lights, and where in eye
// space each pixel's lit point lies.
struct EyeLights {
    glm::vec3 ambient{0.0f};
    std::vector<EyePointLight> points;
    std::vector<EyeDirectionalLight> directionals;
    EyeFromPixel eyeFromPixel;
};

} // namespace phongrast
