// Camera options of the command line (--eye, --target, --up, --fov, --near,
// --far, --orbit) and the camera they make of a scene's.
//
// The rules, which `phongrast --help` and the README state for users:
// - Any subset may be given; what is not given comes from the scene's camera
//   or, when the scene has none, from the quick-look camera (BENCH_SCENES.md),
//   which looks at the centre c of the scene's bounding sphere.
// - When --eye or --target moves the camera, near and far not given are
//   fitted to the bounding sphere as for a scene file's camera without them
//   (camera_fit.h: far = D + 1.01 r, near = max(D - 1.01 r, 0.01 r), D the
//   distance from the eye to c), since the old ones may cut the scene away.
// - --orbit AZIMUTH,ELEVATION replaces the scene's camera with the quick-look
//   camera turned about c (camera_orbit.h), at the quick-look distance, with
//   its near and far (the distance to c is kept). --fov, --near and --far may
//   change it further; --eye, --target and --up, which it sets itself, may not.
// A camera given as matrices takes no option but --orbit; an orthographic
// camera takes no --fov.
#pragma once

#include "cli/arguments.h"

#include "phongrast/prepared_scene.h"

#include <optional>
#include <string>

namespace phongrast::cli {

struct CameraOverrides {
    std::optional<glm::vec3> eye, target, up;
    std::optional<float> fovyDegrees, near, far;
    std::optional<double> orbitAzimuth, orbitElevation; // degrees; both or neither

    bool empty() const;
};

// Parses arg (an option just read from cursor) into overrides when it is one
// of the camera options, checking what it can alone: three finite numbers,
// 0 < fov < 180, near > 0, far > near when both are given, an elevation
// strictly between -90 and 90, no --orbit beside --eye, --target or --up.
// False when arg is no camera option. Throws UsageError.
bool parseCameraOption(ArgumentCursor& cursor, const std::string& arg, CameraOverrides& overrides);

// A camera and the point it turns about, with the turn already asked for:
// at(turn) is the camera after `turn` more degrees of azimuth (a turntable's
// frame), at(0) the camera the options asked for.
struct CameraPlacement {
    Camera camera;
    glm::vec3 pivot{0.0f};
    double azimuth = 0.0, elevation = 0.0;

    Camera at(double extraAzimuthDegrees) const;
};

// The scene's camera with the overrides applied, checked as a whole (eye and
// target apart, up off the view direction, far beyond near): UsageError
// naming the options otherwise. The pivot is the camera's target, or c for
// the quick-look camera. Reads the scene's bounding sphere only when the
// quick-look camera or a near/far fit needs it.
CameraPlacement placeCamera(const PreparedScene& scene, const CameraOverrides& overrides);

} // namespace phongrast::cli
