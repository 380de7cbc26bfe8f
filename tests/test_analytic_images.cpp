// Whole images whose every pixel is known by hand: planes under head-on
// lights (exact per pixel, perspective-correct interpolation included), the
// quick-look sphere's highlights where geometry puts them, and the 8-bit
// conversion round(clamp(c) 255).
#include "phongrast/image_io.h"
#include "reference_test_util.h"
#include "phongrast/procedural.h"
#include "scene/quick_look.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <unistd.h>

using namespace phongrast;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A square of half-size `half` in the plane through `centre` with unit
// normal `normal` (counter-clockwise seen from the side the normal points to).
Mesh planeQuad(const glm::vec3& centre, const glm::vec3& normal, float half)
{
    const glm::vec3 u = glm::normalize(glm::cross(std::abs(normal.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0), normal));
    const glm::vec3 v = glm::cross(normal, u);
    Mesh m;
    m.name = "plane";
    m.positions = {centre - half * u - half * v, centre + half * u - half * v, centre + half * u + half * v,
                   centre - half * u + half * v};
    m.normals.assign(4, normal);
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

Material coefficients(const glm::vec3& ka, const glm::vec3& kd, const glm::vec3& ks, float n)
{
    Material m;
    m.ke = glm::vec3(0.0f);
    m.ka = ka;
    m.kd = kd;
    m.ks = ks;
    m.n = n;
    return m;
}

// The eye-space point where the screenCamera ray through pixel (x, y) meets
// the plane n.(p - p0) = 0.
glm::dvec3 hitPlane(int x, int y, int w, int h, const glm::dvec3& p0, const glm::dvec3& n)
{
    const glm::dvec3 d = test::pixelRay(x, y, w, h);
    return d * (glm::dot(n, p0) / glm::dot(n, d));
}

// Where on a sphere (centre c, radius r, eye space) the mirror reflection of
// the light reaches the eye: the normal there halves the angle between L and
// V. Fixed-point iteration p = c + r normalize(L(p) + V(p)).
glm::dvec3 highlightPoint(const glm::dvec3& c, double r, const std::function<glm::dvec3(const glm::dvec3&)>& towardsLight)
{
    glm::dvec3 p = c + glm::dvec3(0.0, 0.0, r);
    for (int i = 0; i < 200; ++i) p = c + r * glm::normalize(towardsLight(p) + glm::normalize(-p));
    return p;
}

// Continuous pixel coordinates (y down) of eye-space point p for a camera with
// vertical field of view fovy (degrees) looking down -Z.
glm::dvec2 project(const glm::dvec3& p, double fovy, int w, int h)
{
    const double t = std::tan(fovy / 2.0 * kPi / 180.0), aspect = double(w) / double(h);
    return {(p.x / -p.z / (aspect * t) + 1.0) * 0.5 * w, (1.0 - p.y / -p.z / t) * 0.5 * h};
}

// Centre of the brightest pixel (sum of the float channels).
glm::dvec2 brightestPixel(const Framebuffer& fb)
{
    float best = -1.0f;
    glm::dvec2 at(0.0);
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x) {
            const glm::vec3 c = fb.colorAt(x, y);
            if (c.x + c.y + c.z > best) best = c.x + c.y + c.z, at = {x + 0.5, y + 0.5};
        }
    return at;
}

} // namespace

// PHONG_SPEC.md's plane facing a directional light head-on with ks = 0:
// N.L = 1 everywhere, so I = ka Ia + kd Ip exactly, in every shading.
TEST(AnalyticImages, PlaneUnderAHeadOnDirectionalLightIsKaIaPlusKdIp)
{
    constexpr int w = 64, h = 48;
    Mesh plane = planeQuad({0.0f, 0.0f, -2.0f}, {0.0f, 0.0f, 1.0f}, 10.0f);
    plane.material = coefficients({0.1f, 0.2f, 0.3f}, {0.6f, 0.5f, 0.4f}, glm::vec3(0.0f), 8.0f);
    Scene scene = test::screenScene({plane});
    scene.lighting->ambient = {0.5f, 0.4f, 0.3f};
    scene.lighting->directionals.push_back({{0.0f, 0.0f, 1.0f}, {0.9f, 0.8f, 1.0f}, Space::Eye});
    const glm::vec3 want = plane.material.ka * scene.lighting->ambient + plane.material.kd * glm::vec3(0.9f, 0.8f, 1.0f);
    for (const Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        SCOPED_TRACE("shading " + std::to_string(int(shading)));
        const Framebuffer fb = test::render(scene, test::smallOptions(w, h, shading));
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const glm::vec3 c = fb.colorAt(x, y);
                ASSERT_NEAR(c.x, want.x, 1e-6f) << x << "," << y;
                ASSERT_NEAR(c.y, want.y, 1e-6f) << x << "," << y;
                ASSERT_NEAR(c.z, want.z, 1e-6f) << x << "," << y;
            }
    }
}

// The same plane with a highlight, Phong shading: R = N = L, so R.V = V.z =
// 2 / |P| at the point P seen through each pixel centre, and
// I = ka Ia + Ip (kd + ks (2 / |P|)^n) — exact per pixel only if the eye
// position is interpolated right.
TEST(AnalyticImages, HeadOnHighlightOnAPlaneFollowsTheViewDirection)
{
    constexpr int w = 64, h = 48;
    Mesh plane = planeQuad({0.0f, 0.0f, -2.0f}, {0.0f, 0.0f, 1.0f}, 10.0f);
    plane.material = coefficients(glm::vec3(0.1f), glm::vec3(0.3f), glm::vec3(0.6f), 20.0f);
    Scene scene = test::screenScene({plane});
    scene.lighting->ambient = glm::vec3(0.5f);
    scene.lighting->directionals.push_back({{0.0f, 0.0f, 1.0f}, glm::vec3(1.0f), Space::Eye});
    const Framebuffer fb = test::render(scene, test::smallOptions(w, h, Shading::Phong));
    double lo = 1e9, hi = -1e9;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::dvec3 p = hitPlane(x, y, w, h, {0, 0, -2}, {0, 0, 1});
            const double want = 0.05 + 0.3 + 0.6 * std::pow(2.0 / glm::length(p), 20.0);
            const glm::vec3 c = fb.colorAt(x, y);
            ASSERT_NEAR(c.x, want, 1e-5) << x << "," << y;
            ASSERT_EQ(c.x, c.y);
            lo = std::min(lo, want), hi = std::max(hi, want);
        }
    EXPECT_GT(hi - lo, 0.3); // the image does vary: the test can see a misplaced P
}

// A tilted plane lit by a point light at the eye: L = V = -P / |P|, so with
// c = N.V, N.L = c and R.V = 2 c^2 - 1, and
// I = ka Ia + fatt(|P|) Ip (kd c + ks (2 c^2 - 1)^n). Every term depends on
// the interpolated eye position; the linear (not perspective-correct)
// interpolation is visibly wrong on the same plane.
TEST(AnalyticImages, PointLightAtTheEyeOnATiltedPlane)
{
    constexpr int w = 80, h = 60;
    const glm::dvec3 p0(0.0, 0.0, -3.0), n = glm::normalize(glm::dvec3(0.3, 0.4, 1.0));
    Mesh plane = planeQuad(glm::vec3(p0), glm::vec3(n), 40.0f);
    plane.material = coefficients(glm::vec3(0.2f), glm::vec3(0.5f), glm::vec3(0.4f), 10.0f);
    Scene scene = test::screenScene({plane}, 0.5f, 30.0f);
    scene.lighting->ambient = glm::vec3(0.25f);
    const float c1 = 1.0f, c2 = 0.05f, c3 = 0.01f;
    scene.lighting->points.push_back({{0.0f, 0.0f, 0.0f}, glm::vec3(1.0f), c1, c2, c3, Space::Eye});
    RenderOptions options = test::smallOptions(w, h, Shading::Phong);
    const Framebuffer fb = test::render(scene, options);
    options.interpolation = Interpolation::Linear;
    const Framebuffer linear = test::render(scene, options);
    double worst = 0.0, worstLinear = 0.0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::dvec3 p = hitPlane(x, y, w, h, p0, n);
            const double d = glm::length(p), c = glm::dot(n, -p) / d;
            const double fatt = std::min(1.0 / (c1 + c2 * d + c3 * d * d), 1.0);
            const double spec = 2 * c * c - 1 > 0 ? std::pow(2 * c * c - 1, 10.0) : 0.0;
            const double want = 0.2 * 0.25 + fatt * (0.5 * c + 0.4 * spec);
            worst = std::max(worst, std::abs(double(fb.colorAt(x, y).x) - want));
            worstLinear = std::max(worstLinear, std::abs(double(linear.colorAt(x, y).x) - want));
        }
    // Float eye positions interpolated across an 80-unit quad are good to
    // about 1e-6 relative; d/dc of ks (2 c^2 - 1)^10 is about 16 near c = 1.
    // Measured: 2.4e-5 worst (linear interpolation: 0.74).
    EXPECT_LT(worst, 1e-4);
    EXPECT_GT(worstLinear, 1e-1);
}

// The quick-look sphere (sphere:10000, quick-look camera, lights and
// material, Phong): the brightest pixel is the point light's highlight, where
// the normal halves L and V; computed on the unit sphere in eye space and
// projected with the quick-look camera. The diffuse term's slope moves the
// maximum by a fraction of a pixel.
TEST(AnalyticImages, QuickLookHighlightLandsWhereGeometryPutsIt)
{
    constexpr int w = 320, h = 240;
    const Scene scene = *makeProceduralScene("sphere:10000", w, h);
    const Framebuffer fb = test::render(scene, test::smallOptions(w, h, Shading::Phong));
    const double d = 1.0 / std::sin(22.5 * kPi / 180.0);
    const glm::dvec3 centre(0.0, 0.0, -d), light(1.0, 1.0, 0.0); // (r, r, 0) with r = 1
    const glm::dvec3 peak = highlightPoint(centre, 1.0, [&](const glm::dvec3& p) { return glm::normalize(light - p); });
    const glm::dvec2 want = project(peak, 45.0, w, h), got = brightestPixel(fb);
    EXPECT_LT(glm::length(got - want), 2.0) << "brightest pixel centre " << got.x << "," << got.y << ", expected near "
                                            << want.x << "," << want.y;
    // Up and to the right of the centre, as the light is.
    EXPECT_GT(want.x, w / 2.0 + 10);
    EXPECT_LT(want.y, h / 2.0 - 10);

    // Specular alone (kd = ka = 0) puts the maximum on the peak itself, for
    // the point light and for the directional light alone.
    Scene specular = scene;
    specular.meshes[0].material.kd = specular.meshes[0].material.ka = glm::vec3(0.0f);
    const Lighting quick = quickLookLighting(1.0f);
    specular.lighting = quick;
    specular.lighting->directionals.clear();
    EXPECT_LT(glm::length(brightestPixel(test::render(specular, test::smallOptions(w, h, Shading::Phong))) - want), 1.0);
    specular.lighting = quick;
    specular.lighting->points.clear();
    const glm::dvec3 toLight = glm::normalize(glm::dvec3(quick.directionals[0].towardsLight));
    const glm::dvec3 peakDir = highlightPoint(centre, 1.0, [&](const glm::dvec3&) { return toLight; });
    const glm::dvec2 wantDir = project(peakDir, 45.0, w, h);
    EXPECT_LT(glm::length(brightestPixel(test::render(specular, test::smallOptions(w, h, Shading::Phong))) - wantDir), 1.0);
    EXPECT_LT(wantDir.x, w / 2.0 - 10); // up and to the left
    EXPECT_LT(wantDir.y, h / 2.0 - 10);
}

TEST(AnalyticImages, EightBitIsRoundedClampedTimes255)
{
    EXPECT_EQ(toByte(0.0f), 0);
    EXPECT_EQ(toByte(1.0f), 255);
    EXPECT_EQ(toByte(-0.3f), 0);
    EXPECT_EQ(toByte(7.0f), 255);
    EXPECT_EQ(toByte(INFINITY), 255);
    EXPECT_EQ(toByte(-INFINITY), 0);
    EXPECT_EQ(toByte(NAN), 0);
    EXPECT_EQ(toByte(0.5f), 128);           // 127.5 rounds up
    EXPECT_EQ(toByte(1.0f / 255.0f), 1);
    EXPECT_EQ(toByte(0.49f / 255.0f), 0);
    EXPECT_EQ(toByte(0.51f / 255.0f), 1);
    EXPECT_EQ(toByte(100.49f / 255.0f), 100);
    EXPECT_EQ(toByte(100.51f / 255.0f), 101);
    for (int v = 0; v <= 255; ++v) ASSERT_EQ(toByte(float(v) / 255.0f), v);
}

// The same rule through an image file: a framebuffer of chosen values written
// as PNG and read back with OpenImageIO.
TEST(AnalyticImages, PngHoldsRoundedClampedValues)
{
    Framebuffer fb;
    fb.resize(4, 3);
    fb.clear(glm::vec3(0.0f));
    const float values[] = {-1.0f, 0.0f, 0.2f, 0.5f, 0.71f, 1.0f, 1.5f, 0.001f, 0.999f, 0.25f, 0.75f, 0.333f};
    for (std::size_t i = 0; i < 12; ++i) {
        fb.color[3 * i + 0] = values[i];
        fb.color[3 * i + 1] = values[(i + 5) % 12];
        fb.color[3 * i + 2] = values[(i + 7) % 12];
    }
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("phongrast_bytes_" + std::to_string(::getpid()) + ".png")).string();
    writeColorImage(fb, path);
    auto in = OIIO::ImageInput::open(path);
    ASSERT_TRUE(in) << OIIO::geterror();
    ASSERT_EQ(in->spec().width, 4);
    ASSERT_EQ(in->spec().height, 3);
    ASSERT_GE(in->spec().nchannels, 3);
    const int channels = in->spec().nchannels;
    std::vector<unsigned char> bytes(std::size_t(4 * 3 * channels));
    ASSERT_TRUE(in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, bytes.data()));
    in->close();
    std::filesystem::remove(path);
    for (std::size_t i = 0; i < 12; ++i)
        for (int c = 0; c < 3; ++c) {
            const float v = fb.color[3 * i + std::size_t(c)];
            const int want = int(std::lround(std::clamp(double(v), 0.0, 1.0) * 255.0));
            EXPECT_EQ(int(bytes[i * std::size_t(channels) + std::size_t(c)]), want) << "pixel " << i << " channel " << c << " value " << v;
        }
}
