// The illumination equation's one discontinuity, and the reference's probe
// that finds it (src/reference/reference_probe.h). The specular term is gated
// by [N.L > 0] and need not vanish at N.L = 0: there R = -L, so for a light
// grazing the surface R.V = -L.V, as large as the viewer makes it. Two correct
// renderers whose N.L differ by one rounding can differ there by the whole
// specular term; the fuzz harness (tests/fuzz/fuzz_soup.cpp) asks the probe
// for |N.L| before it calls a colour difference a finding.
#include "framebuffer_compare.h"
#include "reference/reference_probe.h"
#include "reference_test_util.h"

#include "phongrast/renderer.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace phongrast;

namespace {

constexpr int kW = 64, kH = 48;
constexpr float kPlaneDepth = 2.0f;
const glm::vec3 kKa{0.2f, 0.3f, 0.4f}, kKd{0.5f, 0.5f, 0.5f}, kKs{0.9f, 0.8f, 0.7f};
const glm::vec3 kAmbient{0.5f, 0.5f, 0.5f}, kIp{1.0f, 1.0f, 1.0f};
constexpr float kExponent = 2.0f;

// A plane facing the camera (N = +Z) under an eye-space directional light
// that grazes it, tilted by `tilt` towards the normal: L = normalize(1, 0, tilt).
Scene grazingLightScene(float tilt, Shading shading)
{
    Mesh plane;
    plane.name = "plane";
    const float h = 10.0f;
    plane.positions = {{-h, -h, -kPlaneDepth}, {h, -h, -kPlaneDepth}, {h, h, -kPlaneDepth}, {-h, h, -kPlaneDepth}};
    plane.normals.assign(4, glm::vec3(0.0f, 0.0f, 1.0f));
    plane.triangles = {{0, 1, 2}, {0, 2, 3}};
    plane.material.ke = glm::vec3(0.0f);
    plane.material.ka = kKa;
    plane.material.kd = kKd;
    plane.material.ks = kKs;
    plane.material.n = kExponent;
    plane.shading = shading;
    Scene s = test::screenScene({plane});
    s.lighting->ambient = kAmbient;
    s.lighting->directionals.push_back({glm::normalize(glm::vec3(1.0f, 0.0f, tilt)), kIp, Space::Eye});
    return s;
}

RenderOptions options() { return test::smallOptions(kW, kH); }

// A pixel on the right, where V points left and R = -L + 2 (N.L) N points
// left too: R.V = -V.x is large.
constexpr int kX = 60, kY = 24;

// What PHONG_SPEC.md gives at pixel (kX, kY) just on the lit side of the
// step (N.L = tilt, tiny): ka Ia + Ip (kd tilt + ks (R.V)^n).
glm::dvec3 justLit(double tilt)
{
    const glm::dvec3 ray = test::pixelRay(kX, kY, kW, kH);
    const glm::dvec3 P = ray * double(kPlaneDepth);
    const glm::dvec3 V = -glm::normalize(P), L = glm::normalize(glm::dvec3(1.0, 0.0, tilt)), N(0.0, 0.0, 1.0);
    const glm::dvec3 R = 2.0 * glm::dot(N, L) * N - L;
    return glm::dvec3(kKa * kAmbient) +
           glm::dvec3(kIp) * (glm::dvec3(kKd) * glm::dot(N, L) + glm::dvec3(kKs) * std::pow(glm::dot(R, V), kExponent));
}

} // namespace

// One millionth either side of N.L = 0 and the reference's colour jumps by
// the whole specular term: the model's step, which no renderer can smooth.
// Phong lights the pixel itself, exactly as computed here; Gouraud lights the
// vertices, whose colours jump alike and take the pixel with them.
TEST(SpecularStep, TheModelJumpsByTheSpecularTermAtNDotLZero)
{
    for (const Shading shading : {Shading::Phong, Shading::Gouraud}) {
        SCOPED_TRACE("shading " + std::to_string(int(shading)));
        const Framebuffer lit = test::render(grazingLightScene(1e-6f, shading), options());
        const Framebuffer dark = test::render(grazingLightScene(-1e-6f, shading), options());
        const glm::vec3 a = lit.colorAt(kX, kY), b = dark.colorAt(kX, kY);
        EXPECT_NEAR(b.x, kKa.x * kAmbient.x, 1e-6);
        EXPECT_NEAR(b.y, kKa.y * kAmbient.y, 1e-6);
        EXPECT_NEAR(b.z, kKa.z * kAmbient.z, 1e-6);
        EXPECT_GT(a.x - b.x, 0.25f) << "the step is a large one here";
        if (shading == Shading::Phong) {
            const glm::dvec3 want = justLit(1e-6);
            EXPECT_NEAR(a.x, want.x, 1e-5);
            EXPECT_NEAR(a.y, want.y, 1e-5);
            EXPECT_NEAR(a.z, want.z, 1e-5);
        }
    }
}

// The probe reports the pixel's lit point, its normal and |N.L| as the
// reference computed them, for each shading's own shading points.
TEST(SpecularStep, ProbeReportsTheShadingPointsAndTheirSmallestLightCosine)
{
    const float tilt = 1e-6f;
    const double nDotL = glm::normalize(glm::dvec3(1.0, 0.0, double(tilt))).z;

    const ReferencePixel phong = probeReferencePixel(grazingLightScene(tilt, Shading::Phong), options(), kX, kY);
    ASSERT_TRUE(phong.covered);
    EXPECT_EQ(phong.shading, Shading::Phong);
    ASSERT_EQ(phong.points, 1);
    const glm::dvec3 P = test::pixelRay(kX, kY, kW, kH) * double(kPlaneDepth);
    EXPECT_NEAR(phong.eyePosition[0].x, P.x, 1e-5);
    EXPECT_NEAR(phong.eyePosition[0].y, P.y, 1e-5);
    EXPECT_NEAR(phong.eyePosition[0].z, P.z, 1e-5);
    EXPECT_EQ(phong.eyeNormal[0], glm::vec3(0.0f, 0.0f, 1.0f));
    EXPECT_NEAR(phong.smallestLightCosine, nDotL, 1e-9);

    const ReferencePixel gouraud = probeReferencePixel(grazingLightScene(tilt, Shading::Gouraud), options(), kX, kY);
    ASSERT_TRUE(gouraud.covered);
    ASSERT_EQ(gouraud.points, 3); // the vertices of the triangle that won the pixel
    for (int i = 0; i < 3; ++i) EXPECT_FLOAT_EQ(gouraud.eyePosition[i].z, -kPlaneDepth);
    EXPECT_NEAR(gouraud.smallestLightCosine, nDotL, 1e-9);

    const ReferencePixel flat = probeReferencePixel(grazingLightScene(tilt, Shading::Flat), options(), kX, kY);
    ASSERT_TRUE(flat.covered);
    ASSERT_EQ(flat.points, 1); // the centroid, under the face normal
    EXPECT_FLOAT_EQ(flat.eyePosition[0].z, -kPlaneDepth);
    EXPECT_NEAR(flat.smallestLightCosine, nDotL, 1e-9);

    Scene outside = grazingLightScene(tilt, Shading::Phong);
    outside.meshes[0].positions = {{-1, -1, -2}, {-0.9f, -1, -2}, {-0.9f, -0.9f, -2}, {-1, -0.9f, -2}};
    EXPECT_FALSE(probeReferencePixel(outside, options(), kX, kY).covered);
}

// Away from the step the promise holds as everywhere: with N.L = +-1e-2 the
// fast path matches the reference within one unit at every instruction set
// the machine has, light just on and just off.
TEST(SpecularStep, FastPathMatchesTheReferenceBesideTheStep)
{
    for (const float tilt : {1e-2f, -1e-2f})
        for (const Shading shading : {Shading::Phong, Shading::Gouraud, Shading::Flat})
            for (const Isa isa : {Isa::Scalar, Isa::Sse4, Isa::Avx2, Isa::Avx512}) {
                RenderOptions o = options();
                o.isa = isa;
                Renderer renderer(o);
                SCOPED_TRACE(std::string("tilt ") + std::to_string(tilt) + ", shading " + std::to_string(int(shading)) +
                             ", " + isaName(renderer.isa()));
                const Scene scene = grazingLightScene(tilt, shading);
                Framebuffer fast;
                renderer.render(scene, fast);
                EXPECT_TRUE(phongrast::testing::sameImage(test::render(scene, o), fast, 1));
            }
}
