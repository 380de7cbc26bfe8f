// Turning a look-at camera about a point: the one rotation behind --orbit
// and --turntable, and the viewer's mouse orbit (viewer/orbit_camera.h).
//
// Angles are in degrees. Azimuth turns about the camera's up axis through the
// pivot, right-handed: seen from above (from +up looking down) the eye goes
// counter-clockwise, so for the quick-look camera (eye on +Z, up +Y) a
// positive azimuth moves the eye towards +X and the scene's front appears to
// move left. Elevation, applied first, raises the eye towards up about the
// horizontal axis cross(eye - pivot, up) through the pivot. Eye and target
// turn together (the camera keeps looking the way it looked relative to the
// pivot); up, the field of view and near and far stay.
#pragma once

#include "phongrast/scene.h"

namespace phongrast::cli {

// Exact at multiples of 90 degrees (cos 90 is 0, not 6e-17), so that quarter
// turns move a camera to exactly the point typed by hand.
struct CosSin {
    double cos, sin;
};
CosSin cosSinDegrees(double degrees);

// eye and target, given as offsets from the pivot, turned in place: by the
// elevation about the horizontal axis cross(eye, up), then by the azimuth
// about up (unit). An eye on the up axis has no horizontal axis and keeps its
// elevation.
void turnAboutPivot(glm::dvec3& eye, glm::dvec3& target, const glm::dvec3& up, double azimuthDegrees,
                    double elevationDegrees);

// The camera turned about pivot. Computed in double, rounded to float once at
// the end; with both angles zero, the camera itself, bit for bit.
Camera orbitCamera(const Camera& camera, const glm::vec3& pivot, double azimuthDegrees, double elevationDegrees);

} // namespace phongrast::cli
