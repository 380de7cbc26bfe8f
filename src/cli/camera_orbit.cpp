#include "cli/camera_orbit.h"

#include <cmath>
#include <numbers>

namespace phongrast::cli {
namespace {

// v turned by the angle about the unit axis k, right-handed (Rodrigues).
glm::dvec3 turn(const glm::dvec3& v, const glm::dvec3& k, const CosSin& a)
{
    return v * a.cos + glm::cross(k, v) * a.sin + k * (glm::dot(k, v) * (1.0 - a.cos));
}

} // namespace

CosSin cosSinDegrees(double degrees)
{
    double r = std::fmod(degrees, 360.0); // exact
    if (r < 0.0) r += 360.0;
    if (r == 0.0) return {1.0, 0.0};
    if (r == 90.0) return {0.0, 1.0};
    if (r == 180.0) return {-1.0, 0.0};
    if (r == 270.0) return {0.0, -1.0};
    const double radians = r * (std::numbers::pi / 180.0);
    return {std::cos(radians), std::sin(radians)};
}

void turnAboutPivot(glm::dvec3& eye, glm::dvec3& target, const glm::dvec3& up, double azimuthDegrees,
                    double elevationDegrees)
{
    const glm::dvec3 across = glm::cross(eye, up);
    if (elevationDegrees != 0.0 && glm::length(across) > 0.0) {
        const glm::dvec3 horizontal = glm::normalize(across);
        const CosSin e = cosSinDegrees(elevationDegrees);
        eye = turn(eye, horizontal, e);
        target = turn(target, horizontal, e);
    }
    if (azimuthDegrees != 0.0) {
        const CosSin a = cosSinDegrees(azimuthDegrees);
        eye = turn(eye, up, a);
        target = turn(target, up, a);
    }
}

Camera orbitCamera(const Camera& camera, const glm::vec3& pivot, double azimuthDegrees, double elevationDegrees)
{
    if (azimuthDegrees == 0.0 && elevationDegrees == 0.0) return camera;
    const glm::dvec3 p(pivot);
    glm::dvec3 eye = glm::dvec3(camera.eye) - p, target = glm::dvec3(camera.target) - p;
    turnAboutPivot(eye, target, glm::normalize(glm::dvec3(camera.up)), azimuthDegrees, elevationDegrees);
    Camera out = camera;
    out.eye = glm::vec3(p + eye);
    out.target = glm::vec3(p + target);
    return out;
}

} // namespace phongrast::cli
