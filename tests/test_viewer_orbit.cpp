// The viewer's orbit camera (src/viewer/orbit_camera.h), without a window:
// unmoved it is the scene's camera bit for bit; a drag turns the model with
// the pointer; up stays up; zoom and pan move as stated; reset is exact.
#include "viewer/orbit_camera.h"

#include "phongrast/camera_fit.h"
#include "scene/camera_up.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

using namespace phongrast;
using namespace phongrast::viewer;

namespace {

const glm::vec4 kSphere(0.5f, -0.25f, 1.0f, 2.0f);

OrbitCamera quickLook() { return OrbitCamera(quickLookCamera(kSphere), glm::vec3(kSphere), kSphere); }

bool sameBits(const Camera& a, const Camera& b)
{
    return std::memcmp(&a.eye, &b.eye, sizeof a.eye) == 0 && std::memcmp(&a.target, &b.target, sizeof a.target) == 0 &&
           std::memcmp(&a.up, &b.up, sizeof a.up) == 0 && a.fovyDegrees == b.fovyDegrees && a.near == b.near &&
           a.far == b.far && a.projection == b.projection && a.orthoHeight == b.orthoHeight;
}

// Where a world point lands in a width x height image: pixels, y down.
glm::dvec2 pixelOf(const Camera& c, const glm::vec3& p, int width, int height)
{
    const glm::vec3 e = glm::vec3(glm::lookAt(c.eye, c.target, c.up) * glm::vec4(p, 1.0f));
    const double t = std::tan(0.5 * double(c.fovyDegrees) * std::numbers::pi / 180.0);
    const double x = double(e.x) / -double(e.z) / t, y = double(e.y) / -double(e.z) / t; // [-1, 1] vertically
    return {0.5 * width + x * 0.5 * height, 0.5 * height - y * 0.5 * height};
}

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

} // namespace

TEST(ViewerOrbit, UnmovedAndResetAreTheHomeCameraBitForBit)
{
    const Camera home = quickLookCamera(kSphere);
    OrbitCamera orbit = quickLook();
    EXPECT_FALSE(orbit.moved());
    EXPECT_TRUE(sameBits(orbit.camera(), home));
    orbit.dragOrbit(37, -12);
    orbit.zoom(3);
    orbit.dragPan(5, 9, 480);
    EXPECT_TRUE(orbit.moved());
    EXPECT_FALSE(sameBits(orbit.camera(), home));
    orbit.reset();
    EXPECT_FALSE(orbit.moved());
    EXPECT_TRUE(sameBits(orbit.camera(), home));
    // A whole turn is no turn.
    orbit.orbit(360.0, 0.0);
    EXPECT_FALSE(orbit.moved());
}

TEST(ViewerOrbit, AnglesMeanWhatTheCommandLinesOrbitMeans)
{
    // --orbit AZ,EL: eye = c + d (cos EL sin AZ, sin EL, cos EL cos AZ).
    OrbitCamera orbit = quickLook();
    orbit.orbit(30.0, 20.0);
    const Camera c = orbit.camera();
    const double d = double(quickLookCamera(kSphere).eye.z - kSphere.z);
    const double az = 30.0 * std::numbers::pi / 180.0, el = 20.0 * std::numbers::pi / 180.0;
    const glm::dvec3 want = glm::dvec3(glm::vec3(kSphere)) + d * glm::dvec3(std::cos(el) * std::sin(az), std::sin(el),
                                                                             std::cos(el) * std::cos(az));
    EXPECT_NEAR(c.eye.x, want.x, 1e-5);
    EXPECT_NEAR(c.eye.y, want.y, 1e-5);
    EXPECT_NEAR(c.eye.z, want.z, 1e-5);
    // The view direction turned with the eye: still towards the centre.
    const glm::vec3 towardsCentre = glm::normalize(glm::vec3(kSphere) - c.eye);
    const glm::vec3 view = glm::normalize(c.target - c.eye);
    EXPECT_NEAR(glm::dot(towardsCentre, view), 1.0f, 1e-6f);
}

TEST(ViewerOrbit, DraggingRightTurnsTheModelsFrontRight)
{
    // The point of the sphere facing the camera moves right with the pointer,
    // the point on its top edge moves down when the pointer drags down (more
    // of the top comes into view).
    const glm::vec3 c(kSphere);
    const glm::vec3 front = c + glm::vec3(0.0f, 0.0f, kSphere.w);
    const glm::vec3 top = c + glm::vec3(0.0f, kSphere.w, 0.0f) * 0.7f + glm::vec3(0.0f, 0.0f, kSphere.w) * 0.7f;
    OrbitCamera orbit = quickLook();
    const glm::dvec2 before = pixelOf(orbit.camera(), front, 640, 480);
    orbit.dragOrbit(50, 0);
    EXPECT_LT(orbit.camera().eye.x, c.x) << "the eye goes left";
    EXPECT_GT(pixelOf(orbit.camera(), front, 640, 480).x, before.x + 10.0);
    EXPECT_DOUBLE_EQ(orbit.azimuth(), -50 * kDegreesPerPixel);

    orbit.reset();
    const glm::dvec2 topBefore = pixelOf(orbit.camera(), top, 640, 480);
    orbit.dragOrbit(0, 50);
    EXPECT_GT(orbit.camera().eye.y, c.y) << "the eye rises";
    EXPECT_GT(pixelOf(orbit.camera(), top, 640, 480).y, topBefore.y + 5.0);
}

TEST(ViewerOrbit, UpStaysUpAndTheElevationStopsShortOfThePoles)
{
    OrbitCamera orbit = quickLook();
    orbit.dragOrbit(123, 100000); // far past the top
    const Camera c = orbit.camera();
    EXPECT_EQ(c.up, quickLookCamera(kSphere).up);
    EXPECT_DOUBLE_EQ(orbit.elevation(), kMaxElevationDegrees);
    const glm::dvec3 offset = glm::dvec3(c.eye) - glm::dvec3(glm::vec3(kSphere));
    EXPECT_NEAR(degrees(std::asin(offset.y / glm::length(offset))), kMaxElevationDegrees, 1e-4);
    EXPECT_FALSE(upIsDegenerate(c.target - c.eye, c.up));
    orbit.dragOrbit(0, -200000); // and past the bottom
    EXPECT_DOUBLE_EQ(orbit.elevation(), -kMaxElevationDegrees);

    // A scene camera already 30 degrees up reaches the same limit sooner.
    Camera raised;
    raised.target = glm::vec3(0.0f);
    raised.eye = glm::vec3(0.0f, std::sin(float(std::numbers::pi) / 6.0f), std::cos(float(std::numbers::pi) / 6.0f)) * 4.0f;
    OrbitCamera scene(raised, raised.target, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    scene.orbit(0.0, 90.0);
    EXPECT_NEAR(scene.elevation(), kMaxElevationDegrees - 30.0, 1e-4);
}

TEST(ViewerOrbit, ZoomScalesTheDistanceAndKeepsTheViewDirection)
{
    OrbitCamera orbit = quickLook();
    const Camera home = orbit.camera();
    const double d0 = glm::length(glm::dvec3(home.eye) - glm::dvec3(glm::vec3(kSphere)));
    orbit.zoom(2);
    const Camera c = orbit.camera();
    const double d = glm::length(glm::dvec3(c.eye) - glm::dvec3(glm::vec3(kSphere)));
    EXPECT_NEAR(d, d0 * kZoomPerStep * kZoomPerStep, 1e-5 * d0);
    EXPECT_NEAR(glm::dot(glm::normalize(c.target - c.eye), glm::normalize(home.target - home.eye)), 1.0f, 1e-6f);
    // Near and far follow the eye (the home planes would cut the sphere).
    Camera fitted = c;
    fitNearFar(fitted, kSphere);
    EXPECT_EQ(c.near, fitted.near);
    EXPECT_EQ(c.far, fitted.far);
    EXPECT_LT(c.near, home.near);
    orbit.zoom(1e6);
    EXPECT_DOUBLE_EQ(orbit.zoomFactor(), kMinZoom);
    orbit.zoom(-1e6);
    EXPECT_DOUBLE_EQ(orbit.zoomFactor(), kMaxZoom);
}

TEST(ViewerOrbit, ZoomOfAnOrthographicCameraScalesItsHeight)
{
    Camera ortho;
    ortho.projection = Projection::Orthographic;
    ortho.orthoHeight = 3.0f;
    ortho.eye = glm::vec3(0.0f, 0.0f, 5.0f);
    OrbitCamera orbit(ortho, ortho.target, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    orbit.zoom(1);
    EXPECT_FLOAT_EQ(orbit.camera().orthoHeight, float(3.0 * kZoomPerStep));
    EXPECT_EQ(orbit.camera().eye, ortho.eye);
}

TEST(ViewerOrbit, PanMakesThePivotFollowThePointer)
{
    OrbitCamera orbit = quickLook();
    orbit.dragOrbit(40, 30); // from an oblique view, so that every axis takes part
    const glm::vec3 pivot(kSphere);
    const glm::dvec2 before = pixelOf(orbit.camera(), pivot, 640, 480);
    orbit.dragPan(30, -20, 480);
    const glm::dvec2 after = pixelOf(orbit.camera(), pivot, 640, 480);
    EXPECT_NEAR(after.x - before.x, 30.0, 0.01);
    EXPECT_NEAR(after.y - before.y, -20.0, 0.01);
    EXPECT_EQ(orbit.camera().up, quickLookCamera(kSphere).up);
    // Orbiting afterwards turns about the moved pivot: it stays on its pixel.
    const glm::dvec2 moved = pixelOf(orbit.camera(), pivot + glm::vec3(orbit.panOffset()), 640, 480);
    orbit.dragOrbit(25, 0);
    const glm::dvec2 turned = pixelOf(orbit.camera(), pivot + glm::vec3(orbit.panOffset()), 640, 480);
    EXPECT_NEAR(turned.x, moved.x, 0.01);
    EXPECT_NEAR(turned.y, moved.y, 0.01);
}
