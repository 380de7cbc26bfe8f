#include "phongrast/camera_fit.h"

#include <algorithm>
#include <cmath>

namespace phongrast {

Camera quickLookCamera(const glm::vec4& sphere)
{
    const glm::vec3 c(sphere);
    const float r = sphere.w;
    const float d = r / std::sin(glm::radians(22.5f));
    Camera cam;
    cam.eye = c + glm::vec3(0.0f, 0.0f, d);
    cam.target = cam.eye - glm::vec3(0.0f, 0.0f, 1.0f);
    cam.up = {0.0f, 1.0f, 0.0f};
    cam.fovyDegrees = 45.0f;
    cam.near = d - 1.01f * r;
    cam.far = d + 1.01f * r;
    return cam;
}

void fitNearFar(Camera& camera, const glm::vec4& sphere)
{
    const float distance = glm::length(glm::vec3(sphere) - camera.eye);
    camera.far = distance + 1.01f * sphere.w;
    camera.near = std::max(distance - 1.01f * sphere.w, 0.01f * sphere.w);
}

} // namespace phongrast
