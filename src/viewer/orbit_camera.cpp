#include "viewer/orbit_camera.h"

#include "cli/camera_orbit.h"
#include "phongrast/camera_fit.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace phongrast::viewer {
namespace {

constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

double elevationOf(const glm::dvec3& offset, const glm::dvec3& up)
{
    const double length = glm::length(offset);
    if (!(length > 0.0)) return 0.0;
    return std::asin(std::clamp(glm::dot(offset, up) / length, -1.0, 1.0)) / kRadiansPerDegree;
}

} // namespace

OrbitCamera::OrbitCamera(const Camera& home, const glm::vec3& pivot, const glm::vec4& sphere)
{
    rehome(home, pivot, sphere);
}

void OrbitCamera::rehome(const Camera& home, const glm::vec3& pivot, const glm::vec4& sphere)
{
    home_ = home;
    pivot_ = glm::dvec3(pivot);
    sphere_ = sphere;
    homeElevation_ = elevationOf(glm::dvec3(home.eye) - pivot_, glm::normalize(glm::dvec3(home.up)));
    orbit(0.0, 0.0); // the elevation limit may have moved with the home camera
}

void OrbitCamera::orbit(double azimuthDegrees, double elevationDegrees)
{
    azimuth_ = std::fmod(azimuth_ + azimuthDegrees, 360.0);
    // The limit is on the eye's total elevation; a home camera already past
    // it may stay where it is but not go further.
    const double lo = std::min(-kMaxElevationDegrees - homeElevation_, 0.0);
    const double hi = std::max(kMaxElevationDegrees - homeElevation_, 0.0);
    elevation_ = std::clamp(elevation_ + elevationDegrees, lo, hi);
}

void OrbitCamera::dragOrbit(double dx, double dy) { orbit(-dx * kDegreesPerPixel, dy * kDegreesPerPixel); }

void OrbitCamera::dragPan(double dx, double dy, int viewportHeight)
{
    if (viewportHeight <= 0) return;
    const Camera c = camera();
    const glm::dvec3 eye(c.eye), forward = glm::normalize(glm::dvec3(c.target) - eye);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(c.up)));
    const glm::dvec3 up = glm::cross(right, forward);
    double worldHeight = double(c.orthoHeight);
    if (c.projection == Projection::Perspective) {
        // The image's height in world units at the pivot's depth.
        const double depth = glm::dot(pivot_ + pan_ - eye, forward);
        const double distance = depth > 0.0 ? depth : glm::length(pivot_ + pan_ - eye);
        worldHeight = 2.0 * distance * std::tan(0.5 * double(c.fovyDegrees) * kRadiansPerDegree);
    }
    const double perPixel = worldHeight / double(viewportHeight);
    // The pointer drags the scene: the camera moves the other way.
    pan_ += (-right * dx + up * dy) * perPixel;
}

void OrbitCamera::zoom(double steps) { zoom_ = std::clamp(zoom_ * std::pow(kZoomPerStep, steps), kMinZoom, kMaxZoom); }

void OrbitCamera::reset()
{
    azimuth_ = elevation_ = 0.0;
    zoom_ = 1.0;
    pan_ = glm::dvec3(0.0);
}

bool OrbitCamera::moved() const { return azimuth_ != 0.0 || elevation_ != 0.0 || zoom_ != 1.0 || pan_ != glm::dvec3(0.0); }

Camera OrbitCamera::camera() const
{
    if (!moved()) return home_;
    glm::dvec3 eye = glm::dvec3(home_.eye) - pivot_, target = glm::dvec3(home_.target) - pivot_;
    cli::turnAboutPivot(eye, target, glm::normalize(glm::dvec3(home_.up)), azimuth_, elevation_); // as --orbit turns
    Camera out = home_;
    if (home_.projection == Projection::Perspective) {
        const glm::dvec3 step = eye * zoom_ - eye;
        eye += step;
        target += step;
    } else {
        out.orthoHeight = float(double(home_.orthoHeight) * zoom_);
    }
    const glm::dvec3 pivot = pivot_ + pan_;
    out.eye = glm::vec3(pivot + eye);
    out.target = glm::vec3(pivot + target);
    fitNearFar(out, sphere_);
    return out;
}

} // namespace phongrast::viewer
