#include "cli/camera_overrides.h"

#include "cli/camera_orbit.h"
#include "scene/camera_up.h" // the library's rule for a usable up vector, header-only

#include "phongrast/camera_fit.h"
#include "phongrast/error.h"

#include <cfloat>
#include <cmath>
#include <cstdio>

namespace phongrast::cli {
namespace {

std::string show(const glm::vec3& v)
{
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%g, %g, %g)", double(v.x), double(v.y), double(v.z));
    return buf;
}

std::string show(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

// A double the command line accepted as finite can still be infinite as the
// float the camera holds (1e39).
float toFloat(const std::string& option, const std::string& text, double v)
{
    if (std::abs(v) > double(FLT_MAX))
        throw UsageError(option + ": '" + text + "' is beyond what a float holds (3.4e38)");
    return float(v);
}

glm::vec3 parsePoint(const std::string& option, const std::string& text)
{
    const std::vector<double> v = parseNumbers(option, text, 3);
    return {toFloat(option, text, v[0]), toFloat(option, text, v[1]), toFloat(option, text, v[2])};
}

float parseDistance(const std::string& option, const std::string& text)
{
    const float v = toFloat(option, text, parseNumbers(option, text, 1)[0]);
    if (!(v > 0.0f)) throw UsageError(option + ": '" + text + "' must be a positive distance");
    return v;
}

void requireCompatible(const CameraOverrides& o)
{
    if (o.orbitAzimuth && (o.eye || o.target || o.up))
        throw UsageError("--orbit places the eye, target and up itself: it cannot be combined with --eye, --target or "
                         "--up");
    if (o.near && o.far && !(*o.far > *o.near))
        throw UsageError("--far " + show(*o.far) + " must be greater than --near " + show(*o.near));
}

bool usableSphere(const glm::vec4& s)
{
    return std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.z) && s.w > 0.0f && s.w <= FLT_MAX;
}

glm::vec4 sphereOf(const PreparedScene& scene)
{
    const glm::vec4 s = scene.boundingSphere();
    if (!usableSphere(s))
        throw Error("the scene's bounding sphere (centre " + show(glm::vec3(s)) + ", radius " + show(s.w) +
                    ") is not a finite sphere of positive radius, which the camera options need");
    return s;
}

// --fov, --near and --far on a camera whatever placed it.
void applyLens(Camera& camera, const CameraOverrides& o)
{
    if (o.fovyDegrees) {
        if (camera.projection != Projection::Perspective)
            throw UsageError("--fov is a perspective camera's, and the scene's camera is orthographic");
        camera.fovyDegrees = *o.fovyDegrees;
    }
    if (o.near) camera.near = *o.near;
    if (o.far) camera.far = *o.far;
}

// What validateCameraShape would refuse, said in the options' terms.
void check(const Camera& c, const CameraOverrides& o)
{
    if (c.eye == c.target)
        throw UsageError("the camera's eye and target are the same point " + show(c.eye) + " (--eye, --target)");
    if (upIsDegenerate(c.target - c.eye, c.up)) {
        const std::string view = "the view direction, from eye " + show(c.eye) + " to target " + show(c.target);
        if (o.up) throw UsageError("--up " + show(c.up) + " is zero or parallel to " + view);
        throw UsageError("the camera's up " + show(c.up) + " is parallel to " + view + ": give --up");
    }
    if (!(c.far > c.near))
        throw UsageError("the camera's far plane (" + show(c.far) + ") is not beyond its near plane (" + show(c.near) +
                         "): give --near and --far with 0 < near < far");
}

} // namespace

bool CameraOverrides::empty() const
{
    return !eye && !target && !up && !fovyDegrees && !near && !far && !orbitAzimuth;
}

bool parseCameraOption(ArgumentCursor& cursor, const std::string& arg, CameraOverrides& o)
{
    if (arg == "--eye") o.eye = parsePoint(arg, cursor.value(arg));
    else if (arg == "--target") o.target = parsePoint(arg, cursor.value(arg));
    else if (arg == "--up") o.up = parsePoint(arg, cursor.value(arg));
    else if (arg == "--fov") {
        const std::string text = cursor.value(arg);
        const double v = parseNumbers(arg, text, 1)[0];
        if (!(v > 0.0 && v < 180.0)) throw UsageError(arg + ": '" + text + "' must be between 0 and 180 degrees (exclusive)");
        o.fovyDegrees = float(v);
    } else if (arg == "--near") o.near = parseDistance(arg, cursor.value(arg));
    else if (arg == "--far") o.far = parseDistance(arg, cursor.value(arg));
    else if (arg == "--orbit") {
        const std::string text = cursor.value(arg);
        const std::vector<double> v = parseNumbers(arg, text, 2);
        // Straight above or below the centre, the view direction would be the
        // up axis, which leaves the image's vertical undefined.
        if (!(v[1] > -90.0 && v[1] < 90.0))
            throw UsageError(arg + ": the elevation in '" + text + "' must be between -90 and 90 degrees (exclusive)");
        o.orbitAzimuth = v[0];
        o.orbitElevation = v[1];
    } else return false;
    requireCompatible(o);
    return true;
}

Camera CameraPlacement::at(double extraAzimuthDegrees) const
{
    return orbitCamera(camera, pivot, azimuth + extraAzimuthDegrees, elevation);
}

CameraPlacement placeCamera(const PreparedScene& scene, const CameraOverrides& o)
{
    CameraPlacement p;
    if (o.orbitAzimuth) {
        const glm::vec4 sphere = sphereOf(scene);
        p.camera = quickLookCamera(sphere);
        p.pivot = glm::vec3(sphere);
        p.azimuth = *o.orbitAzimuth;
        p.elevation = *o.orbitElevation;
        applyLens(p.camera, o);
        check(p.camera, o);
        return p;
    }
    const std::optional<Camera>& own = scene.camera();
    if (own && own->matrices)
        throw UsageError("the scene's camera is given as matrices (eyeFromWorld, clipFromEye), which cannot be moved: "
                         "of the camera options and --turntable, only --orbit (which replaces it) applies");
    std::optional<glm::vec4> sphere;
    if (own) {
        p.camera = *own;
        p.pivot = own->target;
    } else {
        // The quick-look camera's own target is one unit in front of its eye,
        // on the way to c; it turns about c, and a moved eye looks at c.
        sphere = sphereOf(scene);
        p.camera = quickLookCamera(*sphere);
        p.pivot = glm::vec3(*sphere);
        if (o.eye) p.camera.target = p.pivot;
    }
    if (o.eye) p.camera.eye = *o.eye;
    if (o.target) p.camera.target = *o.target;
    if (o.up) p.camera.up = *o.up;
    if (o.eye || o.target) {
        p.pivot = p.camera.target;
        if (!sphere) sphere = sphereOf(scene);
        Camera fitted = p.camera;
        fitNearFar(fitted, *sphere);
        p.camera.near = fitted.near;
        p.camera.far = fitted.far;
    }
    applyLens(p.camera, o);
    check(p.camera, o);
    return p;
}

} // namespace phongrast::cli
