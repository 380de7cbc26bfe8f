// The illumination equation of PHONG_SPEC.md section 1, term by term, against
// values computed by hand (shade/phong_lighting.h), and emissive-only
// rendering through the reference renderer.
//
// Geometry of the point tests: the surface normal is N = +Z; a light or the
// viewer "at angle a" lies in the XZ plane at angle a from N. The viewer is the
// eye-space origin, so V = -P / |P|: a point P = -5 (sin a, 0, cos a) sees the
// viewer at angle a.
#include "phongrast/image_io.h"
#include "reference_test_util.h"
#include "phongrast/procedural.h"
#include "shade/phong_lighting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

using namespace phongrast;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kTol = 2e-6f;

const glm::vec3 kNormal(0.0f, 0.0f, 1.0f);

glm::vec3 atAngle(double degrees)
{
    const double a = degrees * kPi / 180.0;
    return {float(std::sin(a)), 0.0f, float(std::cos(a))};
}

// A point on the surface that sees the viewer at `degrees` from the normal.
glm::vec3 pointSeeingViewerAt(double degrees) { return -5.0f * atAngle(degrees); }

Material material(float ka, float kd, float ks, float n, float ke = 0.0f)
{
    Material m;
    m.ke = glm::vec3(ke);
    m.ka = glm::vec3(ka);
    m.kd = glm::vec3(kd);
    m.ks = glm::vec3(ks);
    m.n = n;
    return m;
}

EyeLights directional(const glm::vec3& towardsLight, const glm::vec3& ip = glm::vec3(1.0f))
{
    EyeLights l;
    l.directionals.push_back({towardsLight, ip});
    return l;
}

void expectVecNear(const glm::vec3& got, const glm::vec3& want, float tol = kTol)
{
    EXPECT_NEAR(got.x, want.x, tol);
    EXPECT_NEAR(got.y, want.y, tol);
    EXPECT_NEAR(got.z, want.z, tol);
}

} // namespace

TEST(Lighting, AmbientAloneIsIaTimesKa)
{
    Material m = material(0.0f, 0.9f, 0.9f, 8.0f);
    m.ka = {0.1f, 0.2f, 0.3f};
    EyeLights lights;
    lights.ambient = {0.5f, 0.25f, 1.0f};
    // No lights: only the ambient term, the same for every normal and point.
    expectVecNear(shadePoint(m, lights, {0, 0, -3}, kNormal), {0.05f, 0.05f, 0.3f});
    expectVecNear(shadePoint(m, lights, {1, 2, -7}, glm::normalize(glm::vec3(1, -1, 0))), {0.05f, 0.05f, 0.3f});
}

TEST(Lighting, EmissiveAddsItsOwnColour)
{
    Material m = material(0.5f, 0.0f, 0.0f, 1.0f);
    m.ke = {0.25f, 0.0f, 0.125f};
    EyeLights lights;
    lights.ambient = glm::vec3(0.5f);
    expectVecNear(shadePoint(m, lights, {0, 0, -3}, kNormal), {0.5f, 0.25f, 0.375f});
}

TEST(Lighting, DiffuseFollowsLambertsCosine)
{
    const Material m = material(0.0f, 0.8f, 0.0f, 1.0f);
    const glm::vec3 p = pointSeeingViewerAt(0.0);
    // theta = 0: kd; 60: kd / 2 (L = (sqrt 3 / 2, 0, 1 / 2) exactly); 90 and 120: nothing.
    expectVecNear(shadePoint(m, directional(atAngle(0)), p, kNormal), glm::vec3(0.8f));
    expectVecNear(shadePoint(m, directional({std::sqrt(3.0f) / 2.0f, 0.0f, 0.5f}), p, kNormal), glm::vec3(0.4f));
    EXPECT_EQ(shadePoint(m, directional({1.0f, 0.0f, 0.0f}), p, kNormal), glm::vec3(0.0f)); // 90 degrees exactly
    EXPECT_EQ(shadePoint(m, directional(atAngle(120)), p, kNormal), glm::vec3(0.0f));
    // And a generic angle: cos 37 degrees.
    expectVecNear(shadePoint(m, directional(atAngle(37)), p, kNormal), glm::vec3(float(0.8 * std::cos(37 * kPi / 180))));
}

TEST(Lighting, SpecularPeakAtAlphaZeroIsKsForEveryExponent)
{
    for (const float n : {1.0f, 2.0f, 10.0f, 32.0f, 128.0f, 1000.0f}) {
        SCOPED_TRACE("n = " + std::to_string(n));
        const Material m = material(0.0f, 0.0f, 0.5f, n);
        // Light and viewer both along N: R = N = V.
        // R.V is 1 within a few float ulps, raised to the n: allow n ulps.
        const float tol = 1e-6f + 0.5f * n * 3.0e-7f;
        expectVecNear(shadePoint(m, directional(atAngle(0)), pointSeeingViewerAt(0), kNormal), glm::vec3(0.5f), tol);
        // Light at 30 degrees, viewer at -30 degrees: the mirror direction.
        expectVecNear(shadePoint(m, directional(atAngle(30)), pointSeeingViewerAt(-30), kNormal), glm::vec3(0.5f), tol);
    }
}

TEST(Lighting, SpecularFallsAsCosAlphaToTheN)
{
    // Light along N (R = N), viewer at alpha = 30 degrees: ks cos(30)^n.
    const glm::vec3 p = pointSeeingViewerAt(30);
    for (const float n : {1.0f, 2.0f, 8.0f, 32.0f, 100.0f}) {
        SCOPED_TRACE("n = " + std::to_string(n));
        const Material m = material(0.0f, 0.0f, 0.5f, n);
        const double want = 0.5 * std::pow(std::cos(30.0 * kPi / 180.0), double(n));
        expectVecNear(shadePoint(m, directional(atAngle(0)), p, kNormal), glm::vec3(float(want)), 1e-6f);
    }
    // Light at 20 degrees: R at -20; viewer at +25: alpha = 45 degrees.
    const Material m = material(0.0f, 0.0f, 1.0f, 3.0f);
    const double want = std::pow(std::cos(45.0 * kPi / 180.0), 3.0);
    expectVecNear(shadePoint(m, directional(atAngle(20)), pointSeeingViewerAt(25), kNormal), glm::vec3(float(want)), 1e-6f);
}

TEST(Lighting, SpecularIsClampedWhenRDotVIsNegative)
{
    // Light along N, viewer at 120 degrees (below the surface): R.V = -1/2,
    // and (-1/2)^2 must not sneak in as +1/4.
    const Material m = material(0.0f, 0.3f, 0.5f, 2.0f);
    expectVecNear(shadePoint(m, directional(atAngle(0)), pointSeeingViewerAt(120), kNormal), glm::vec3(0.3f));
}

TEST(Lighting, NoSpecularWhereTheLightIsBehindTheSurface)
{
    const Material m = material(0.0f, 0.7f, 0.9f, 1.0f);
    // N.L = 0 exactly with the viewer on the mirror direction R = -L (R.V = 1):
    // the [N.L > 0] factor removes the highlight.
    EXPECT_EQ(shadePoint(m, directional({1.0f, 0.0f, 0.0f}), pointSeeingViewerAt(-90), kNormal), glm::vec3(0.0f));
    // N.L < 0, viewer on R = 2 (N.L) N - L.
    const glm::vec3 l = atAngle(100);
    const glm::vec3 r = 2.0f * glm::dot(kNormal, l) * kNormal - l;
    EXPECT_EQ(shadePoint(m, directional(l), -5.0f * r, kNormal), glm::vec3(0.0f));
    // The same through a point light below the surface.
    EyeLights point;
    point.points.push_back({{0.0f, 0.0f, -10.0f}, glm::vec3(1.0f), 1.0f, 0.0f, 0.0f});
    EXPECT_EQ(shadePoint(m, point, {0.0f, 0.0f, -5.0f}, kNormal), glm::vec3(0.0f));
}

TEST(Lighting, AttenuationOnBothSidesOfItsClamp)
{
    EyePointLight l{{0, 0, 0}, glm::vec3(1.0f), 1.0f, 0.5f, 0.25f};
    EXPECT_FLOAT_EQ(attenuation(l, 2.0f), 1.0f / 3.0f); // 1 / (1 + 1 + 1)
    EXPECT_FLOAT_EQ(attenuation(l, 4.0f), 1.0f / 7.0f); // 1 / (1 + 2 + 4)
    EXPECT_FLOAT_EQ(attenuation(l, 0.0f), 1.0f);        // 1 / 1
    l = {{0, 0, 0}, glm::vec3(1.0f), 0.25f, 0.1f, 0.0f};
    EXPECT_FLOAT_EQ(attenuation(l, 2.0f), 1.0f);        // 1 / 0.45 > 1: clamped
    l = {{0, 0, 0}, glm::vec3(1.0f), 0.5f, 0.25f, 0.0f};
    EXPECT_FLOAT_EQ(attenuation(l, 2.0f), 1.0f);        // exactly 1 / 1
    l = {{0, 0, 0}, glm::vec3(1.0f), 0.0f, 0.0f, 0.0f};
    EXPECT_FLOAT_EQ(attenuation(l, 3.0f), 1.0f);        // 1 / 0 = inf, clamped

    // Through shadePoint: light 2 units above P along N, viewer along N too,
    // so N.L = R.V = 1 and I = fatt Ip (kd + ks).
    const Material m = material(0.0f, 0.6f, 0.3f, 16.0f);
    EyeLights lights;
    lights.points.push_back({{0.0f, 0.0f, -2.0f}, glm::vec3(1.0f), 1.0f, 0.5f, 0.25f});
    expectVecNear(shadePoint(m, lights, {0.0f, 0.0f, -4.0f}, kNormal), glm::vec3(0.9f / 3.0f));
    lights.points[0].c1 = 0.1f; // 1 / (0.1 + 1 + 1) < 1 still
    expectVecNear(shadePoint(m, lights, {0.0f, 0.0f, -4.0f}, kNormal), glm::vec3(float(0.9 / 2.1)));
    lights.points[0] = {{0.0f, 0.0f, -2.0f}, glm::vec3(1.0f), 0.2f, 0.1f, 0.0f}; // 1 / 0.4: clamped to 1
    expectVecNear(shadePoint(m, lights, {0.0f, 0.0f, -4.0f}, kNormal), glm::vec3(0.9f));
}

TEST(Lighting, PointLightDirectionDependsOnThePointDirectionalDoesNot)
{
    const Material m = material(0.0f, 1.0f, 0.0f, 1.0f);
    EyeLights point;
    point.points.push_back({{0.0f, 0.0f, -1.0f}, glm::vec3(1.0f), 1.0f, 0.0f, 0.0f});
    // Below the light: N.L = 1. One unit to the side: L = normalize(-1, 0, 1), N.L = 1 / sqrt 2.
    expectVecNear(shadePoint(m, point, {0.0f, 0.0f, -2.0f}, kNormal), glm::vec3(1.0f));
    expectVecNear(shadePoint(m, point, {1.0f, 0.0f, -2.0f}, kNormal), glm::vec3(float(1.0 / std::sqrt(2.0))));
    // A directional light along N lights both points alike, with no attenuation.
    const EyeLights dir = directional(kNormal, glm::vec3(0.5f));
    expectVecNear(shadePoint(m, dir, {0.0f, 0.0f, -2.0f}, kNormal), glm::vec3(0.5f));
    expectVecNear(shadePoint(m, dir, {1.0f, 0.0f, -2.0f}, kNormal), glm::vec3(0.5f));
    expectVecNear(shadePoint(m, dir, {100.0f, -40.0f, -900.0f}, kNormal), glm::vec3(0.5f));
    // A point light far away along N approaches the directional light.
    EyeLights far;
    far.points.push_back({{0.0f, 0.0f, 1e6f}, glm::vec3(0.5f), 1.0f, 0.0f, 0.0f});
    expectVecNear(shadePoint(m, far, {1.0f, 0.0f, -2.0f}, kNormal), glm::vec3(0.5f), 1e-6f);
}

TEST(Lighting, LightsAddUp)
{
    const Material m = material(0.1f, 0.6f, 0.4f, 5.0f);
    EyeLights a = directional(atAngle(30), glm::vec3(0.7f));
    EyeLights b;
    b.points.push_back({{1.0f, 2.0f, 0.0f}, {0.2f, 0.9f, 0.4f}, 1.0f, 0.1f, 0.01f});
    EyeLights both = a;
    both.points = b.points;
    both.ambient = glm::vec3(0.3f);
    EyeLights ambient;
    ambient.ambient = glm::vec3(0.3f);
    const glm::vec3 p(0.3f, -0.2f, -3.0f), n = glm::normalize(glm::vec3(0.2f, 0.1f, 1.0f));
    expectVecNear(shadePoint(m, both, p, n), shadePoint(m, a, p, n) + shadePoint(m, b, p, n) + shadePoint(m, ambient, p, n));
}

TEST(Lighting, ChannelsAreIndependent)
{
    // Every coefficient and intensity differs per channel; each channel must be
    // the single-channel equation with that channel's numbers.
    Material m;
    m.ke = {0.01f, 0.02f, 0.03f};
    m.ka = {0.2f, 0.0f, 0.4f};
    m.kd = {0.9f, 0.5f, 0.0f};
    m.ks = {0.0f, 0.3f, 0.8f};
    m.n = 4.0f;
    EyeLights lights;
    lights.ambient = {0.5f, 1.0f, 0.25f};
    const glm::vec3 l = atAngle(60);
    lights.directionals.push_back({l, {1.0f, 0.5f, 0.2f}});
    const glm::vec3 p = pointSeeingViewerAt(-40); // alpha = 20 degrees from R (at -60)
    const double cosTheta = 0.5, specular = std::pow(std::cos(20.0 * kPi / 180.0), 4.0);
    const glm::vec3 got = shadePoint(m, lights, p, kNormal);
    for (int c = 0; c < 3; ++c) {
        const double want = m.ke[c] + lights.ambient[c] * m.ka[c] +
                            lights.directionals[0].intensity[c] * (m.kd[c] * cosTheta + m.ks[c] * specular);
        EXPECT_NEAR(got[c], want, 1e-5) << "channel " << c;
    }
}

// Emissive alone (Ia = 0, no lights): every covered pixel is its object's ke
// in every shading, and the object-id buffer says which object it is.
TEST(Lighting, EmissiveAloneGivesOneColourPerObject)
{
    Scene scene;
    const glm::vec3 ke[2] = {{0.2f, 0.4f, 0.6f}, {0.9f, 0.1f, 0.3f}};
    for (int i = 0; i < 2; ++i) {
        Mesh s = makeSphere(300);
        s.model[3] = glm::vec4(i == 0 ? -1.1f : 1.1f, 0.3f * float(i), 0.0f, 1.0f);
        s.material = test::emissiveMaterial(ke[i]);
        s.material.kd = s.material.ks = glm::vec3(0.8f); // no light to reflect
        s.material.ka = glm::vec3(1.0f);                 // Ia = 0
        scene.meshes.push_back(s);
    }
    scene.lighting = Lighting{}; // present and empty: no quick-look lights
    for (const Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        SCOPED_TRACE("shading " + std::to_string(int(shading)));
        const Framebuffer fb = test::render(scene, test::smallOptions(96, 64, shading));
        std::size_t perObject[3] = {0, 0, 0};
        std::set<std::tuple<int, int, int>> bytes[3];
        for (int y = 0; y < fb.height; ++y)
            for (int x = 0; x < fb.width; ++x) {
                const std::size_t p = fb.index(x, y);
                const std::uint32_t object = fb.objectId[p];
                ASSERT_LE(object, 2u);
                ASSERT_EQ(object == 0, fb.triangleId[p] == 0) << "ids disagree at " << x << "," << y;
                ++perObject[object];
                const glm::vec3 c = fb.colorAt(x, y);
                const glm::vec3 want = object == 0 ? scene.background : ke[object - 1];
                ASSERT_NEAR(c.x, want.x, 1e-6f) << x << "," << y;
                ASSERT_NEAR(c.y, want.y, 1e-6f) << x << "," << y;
                ASSERT_NEAR(c.z, want.z, 1e-6f) << x << "," << y;
                bytes[object].insert({toByte(c.x), toByte(c.y), toByte(c.z)});
            }
        EXPECT_GT(perObject[1], 300u);
        EXPECT_GT(perObject[2], 300u);
        EXPECT_GT(perObject[0], 300u);
        for (int o = 0; o < 3; ++o) EXPECT_EQ(bytes[o].size(), 1u) << "object " << o; // flat silhouettes
    }
}

// A finite but enormous scene (a vertex at 1e30 sets the quick-look light
// 1e30 away): the light's distance overflows float, so it has no direction
// and adds nothing; the colour stays finite (it was NaN: fatt = 1 / (0 inf)).
TEST(Lighting, ALightWhoseDistanceOverflowsAddsNothing)
{
    const Material m = material(0.1f, 0.7f, 0.5f, 32.0f);
    EyeLights lights = directional(glm::normalize(glm::vec3(-1.0f, 1.0f, 1.0f)));
    lights.ambient = glm::vec3(0.2f);
    const glm::vec3 P(0.0f, 0.0f, -3.0f);
    const glm::vec3 without = shadePoint(m, lights, P, kNormal);
    lights.points.push_back({{1e30f, 1e30f, 0.0f}, glm::vec3(1.0f), 1.0f, 1e-31f, 0.0f});
    const glm::vec3 with = shadePoint(m, lights, P, kNormal);
    EXPECT_TRUE(std::isfinite(with.x) && std::isfinite(with.y) && std::isfinite(with.z));
    expectVecNear(with, without);
}
