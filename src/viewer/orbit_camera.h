// The viewer's camera: a look-at camera turned about a pivot, moved across
// the image plane and towards the pivot, always computed from its home camera
// and four numbers (so that reset is exact and no rounding drifts in).
//
// Conventions (those of the command line's --orbit, so that an azimuth and
// elevation mean the same there and here):
// - Angles are in degrees. Azimuth turns about the home camera's up axis
//   through the pivot, right-handed: seen from above, a positive azimuth moves
//   the eye counter-clockwise (for the quick-look camera, eye on +Z and up +Y,
//   towards +X), so the scene appears to turn left. Elevation, applied first,
//   raises the eye towards up about the horizontal axis cross(eye - pivot, up).
// - Up stays the home camera's up: the eye's elevation above the pivot's
//   horizontal plane is kept within +-kMaxElevationDegrees, so the view never
//   passes over a pole and flips.
// - Zoom scales the eye's distance from the pivot (the target moves with the
//   eye, so the view direction stays); for an orthographic camera it scales
//   the view volume's height instead, as moving the eye would change nothing.
// - Pan moves eye, target and pivot together in the image plane.
// - Unmoved, camera() is the home camera bit for bit (the scene's own image).
//   Moved, near and far are fitted to the scene's bounding sphere as for a
//   camera placed by --eye (camera_fit.h), since the home planes may cut the
//   scene away once the eye moves.
//
// Mouse and keys map onto it as users of model viewers expect (three.js's
// OrbitControls, Blender): dragging turns the model with the pointer, so a
// drag to the right turns the model's front to the right (the eye goes left,
// azimuth falls) and a drag down shows more of its top (elevation rises).
#pragma once

#include "phongrast/scene.h"

namespace phongrast::viewer {

inline constexpr double kMaxElevationDegrees = 89.0;
inline constexpr double kDegreesPerPixel = 0.4; // a drag across 450 pixels turns half round
inline constexpr double kZoomPerStep = 0.9;     // one wheel step brings the eye 10% closer
inline constexpr double kMinZoom = 1e-3, kMaxZoom = 1e3; // of the home distance (or height)

class OrbitCamera {
public:
    OrbitCamera() = default;
    // home must be a look-at camera (no matrices); sphere is the scene's
    // bounding sphere (xyz centre, w radius).
    OrbitCamera(const Camera& home, const glm::vec3& pivot, const glm::vec4& sphere);

    // Adds to the azimuth and elevation (the elevation clamped, see above).
    void orbit(double azimuthDegrees, double elevationDegrees);
    // A drag of (dx, dy) pixels, y down, with the left button.
    void dragOrbit(double dx, double dy);
    // A drag of (dx, dy) pixels in an image of viewportHeight pixels: the
    // point at the pivot's depth follows the pointer.
    void dragPan(double dx, double dy, int viewportHeight);
    // steps > 0 moves closer; each step scales the distance by kZoomPerStep.
    void zoom(double steps);
    void reset();
    // The scene's geometry changed (its sphere with it): the home camera and
    // pivot follow, the moves made so far stay.
    void rehome(const Camera& home, const glm::vec3& pivot, const glm::vec4& sphere);

    bool moved() const;
    Camera camera() const;
    const Camera& home() const { return home_; }
    double azimuth() const { return azimuth_; }
    double elevation() const { return elevation_; }
    double zoomFactor() const { return zoom_; }
    glm::dvec3 panOffset() const { return pan_; }

private:
    Camera home_;
    glm::dvec3 pivot_{0.0};
    glm::vec4 sphere_{0.0f, 0.0f, 0.0f, 1.0f};
    double homeElevation_ = 0.0; // of eye - pivot above the plane normal to up
    double azimuth_ = 0.0, elevation_ = 0.0, zoom_ = 1.0;
    glm::dvec3 pan_{0.0};
};

} // namespace phongrast::viewer
