// Analytic checks of what the reference renderer shares with the fast path:
// the frame set-up (camera and lights to eye space, the normal matrix),
// clipping, triangle set-up and the flat colour. A bug there moves both
// renderers alike, so no equivalence test can see it; these tests compute
// the expected colour of each pixel by hand instead (independent_math.h:
// the camera's frame from Camera's definition, ray-plane hits, PHONG_SPEC.md's
// equation, all in double and in world space), render with the reference and
// with the tiled Renderer, and compare every pixel whose expected value is
// well defined (inside the surface by a margin, in front of the near plane).
//
// Each test also shows that its scene can tell the rule from a plausible
// mistake (a light in the wrong space, normals by the model matrix, the flat
// colour lit at a vertex, ...): a test that any renderer passes checks nothing.
#include "framebuffer_compare.h"
#include "independent_math.h"

#include "phongrast/render.h"
#include "phongrast/renderer.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

using namespace phongrast;
using phongrast::test::HandCamera;
using phongrast::test::HandLight;

namespace {

constexpr int kWidth = 96, kHeight = 72;

Material material(const glm::vec3& ke, const glm::vec3& ka, const glm::vec3& kd, const glm::vec3& ks, float n)
{
    Material m;
    m.ke = ke, m.ka = ka, m.kd = kd, m.ks = ks, m.n = n;
    return m;
}

Camera camera(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up, float fovy, float near, float far)
{
    Camera c;
    c.eye = eye, c.target = target, c.up = up;
    c.fovyDegrees = fovy, c.near = near, c.far = far;
    return c;
}

RenderOptions options(Shading shading)
{
    RenderOptions o;
    o.width = kWidth, o.height = kHeight;
    o.shading = shading;
    // Small tiles: the frame is binned into 6 x 5 tiles, so triangles
    // crossing tiles go through every stage of the tiled path.
    o.tileWidth = o.tileHeight = 16;
    return o;
}

// The scene drawn by the reference and by the Renderer (this machine's
// kernels, every CPU), which must agree as the project promises.
struct Rendered {
    Framebuffer reference, fast;
};

Rendered renderBoth(const Scene& scene, const RenderOptions& o)
{
    Rendered r;
    renderReference(scene, o, r.reference);
    Renderer renderer(o);
    renderer.render(scene, r.fast);
    EXPECT_TRUE(phongrast::testing::sameImage(r.reference, r.fast, 1));
    return r;
}

// The worst difference over the checked pixels, and where.
struct Worst {
    double error = 0.0;
    int x = -1, y = -1;
    void add(double e, int px, int py)
    {
        if (e > error) error = e, x = px, y = py;
    }
    std::string where() const
    {
        char text[64];
        std::snprintf(text, sizeof text, "worst %.3g at (%d,%d)", error, x, y);
        return text;
    }
};

// Each path's worst error against one colour over the pixels the reference
// covered, and how many those were.
struct ErrorsAgainstOneColour {
    Worst reference, fast;
    int covered = 0;
};

ErrorsAgainstOneColour errorsAgainst(const Rendered& r, const glm::dvec3& want)
{
    ErrorsAgainstOneColour e;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            if (r.reference.triangleId[r.reference.index(x, y)] == 0) continue;
            ++e.covered;
            e.reference.add(test::channelError(r.reference.colorAt(x, y), want), x, y);
            e.fast.add(test::channelError(r.fast.colorAt(x, y), want), x, y);
        }
    return e;
}

// A square of half-size `half` about `centre` in the plane with unit normal
// n (counter-clockwise seen from the side n points to), in world space,
// with the normal as every vertex normal; u and v are its in-plane axes.
struct PlaneQuad {
    glm::dvec3 centre, n, u, v;
    double half;
    Mesh mesh() const
    {
        Mesh m;
        m.name = "plane";
        for (const glm::dvec2 corner : {glm::dvec2(-1, -1), glm::dvec2(1, -1), glm::dvec2(1, 1), glm::dvec2(-1, 1)})
            m.positions.push_back(glm::vec3(centre + half * (corner.x * u + corner.y * v)));
        m.normals.assign(4, glm::vec3(n));
        m.triangles = {{0, 1, 2}, {0, 2, 3}};
        return m;
    }
    // Whether a point of the plane lies inside the square, `margin` (a
    // fraction of the half-size) away from its edges.
    bool inside(const glm::dvec3& p, double margin) const
    {
        const double limit = half * (1.0 - margin);
        return std::abs(glm::dot(p - centre, u)) < limit && std::abs(glm::dot(p - centre, v)) < limit;
    }
};

PlaneQuad planeQuad(const glm::dvec3& centre, const glm::dvec3& normal, double half)
{
    const glm::dvec3 n = glm::normalize(normal);
    const glm::dvec3 u = glm::normalize(glm::cross(std::abs(n.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0), n));
    return {centre, n, u, glm::cross(n, u), half};
}

} // namespace

// Lights given in world space, seen by a camera that is rotated about all
// three axes and translated: the set-up must carry a point light's position
// through the whole view matrix and a directional light's direction through
// its rotation, and leave an eye-space light where it is, relative to the
// camera. By hand, everything is lit in world space, the eye-space light
// placed in the world with the camera's own frame (right, up, -forward).
// Phong shading, so every pixel is lit at its own point of the plane.
TEST(IndependentChecks, WorldSpaceLightsUnderARotatedCamera)
{
    const Camera cam = camera({2.5f, 1.8f, 3.2f}, {0.2f, -0.3f, 0.1f}, {0.3f, 1.0f, -0.2f}, 50.0f, 0.5f, 20.0f);
    const HandCamera hand(cam, kWidth, kHeight);
    const PlaneQuad plane = planeQuad({0.2, -0.3, 0.1}, {0.25, 1.0, 0.35}, 5.0);
    Mesh mesh = plane.mesh();
    mesh.material = material({0.02f, 0.01f, 0.0f}, {0.2f, 0.25f, 0.3f}, {0.6f, 0.5f, 0.4f}, glm::vec3(0.5f), 12.0f);

    Scene scene;
    scene.meshes = {mesh};
    scene.camera = cam;
    Lighting lighting;
    lighting.ambient = {0.15f, 0.15f, 0.2f};
    const glm::vec3 worldPoint(1.0f, 1.5f, -0.8f), worldDirection(-0.4f, 1.0f, 0.6f), eyePoint(-0.8f, 0.6f, 0.0f);
    lighting.points.push_back({worldPoint, {1.0f, 0.9f, 0.8f}, 1.0f, 0.1f, 0.05f, Space::World});
    lighting.directionals.push_back({worldDirection, {0.3f, 0.35f, 0.4f}, Space::World});
    lighting.points.push_back({eyePoint, {0.35f, 0.3f, 0.25f}, 1.0f, 0.0f, 0.02f, Space::Eye});
    scene.lighting = lighting;

    const glm::dvec3 ambient(lighting.ambient);
    const std::vector<HandLight> lights = {
        {true, glm::dvec3(worldPoint), {1.0, 0.9, 0.8}, 1.0, 0.1, 0.05},
        {false, glm::dvec3(worldDirection), {0.3, 0.35, 0.4}},
        {true, hand.worldFromEye(glm::dvec3(eyePoint)), {0.35, 0.3, 0.25}, 1.0, 0.0, 0.02},
    };
    // The mistake to tell apart: every light taken as given in eye space.
    const std::vector<HandLight> allInEyeSpace = {
        {true, hand.worldFromEye(glm::dvec3(worldPoint)), {1.0, 0.9, 0.8}, 1.0, 0.1, 0.05},
        {false, hand.worldFromEye(glm::dvec3(worldDirection)) - hand.eye, {0.3, 0.35, 0.4}},
        lights[2],
    };

    const Rendered r = renderBoth(scene, options(Shading::Phong));
    Worst reference, fast;
    double mistake = 0.0;
    int checked = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const auto P = test::hitPlane(hand.eye, hand.ray(x, y), plane.centre, plane.n);
            if (!P || !plane.inside(*P, 0.02) || hand.viewDepth(*P) > cam.far * 0.99) continue;
            ++checked;
            const glm::dvec3 want = test::handPhong(mesh.material, ambient, lights, *P, plane.n, hand.eye);
            const std::size_t p = r.reference.index(x, y);
            ASSERT_NE(r.reference.triangleId[p], 0u) << x << "," << y;
            reference.add(test::channelError(r.reference.colorAt(x, y), want), x, y);
            fast.add(test::channelError(r.fast.colorAt(x, y), want), x, y);
            const glm::dvec3 wrong = test::handPhong(mesh.material, ambient, allInEyeSpace, *P, plane.n, hand.eye);
            mistake = std::max(mistake, test::channelError(glm::vec3(wrong), want));
        }
    EXPECT_GT(checked, kWidth * kHeight / 2);
    // Float positions, matrices and the pixel's interpolated depth against
    // double: measured 3.3e-6 (reference) and 4e-6 (fast path, its SIMD
    // lighting, at every instruction set). 1e-4 is 1/40 of an 8-bit step.
    EXPECT_LT(reference.error, 1e-4) << reference.where();
    EXPECT_LT(fast.error, 1e-4) << fast.where();
    EXPECT_GT(mistake, 0.1) << "the scene cannot tell world-space lights from eye-space ones";
}

// Normals under a model matrix with non-uniform scale go by the inverse
// transpose (PHONG_SPEC.md section 2). By hand without it: the plane's two
// tangents go by the model matrix like any direction in the surface, and
// the normal is their cross product. Lit by a directional light with ks = 0,
// N.L is one number over the plane, so every covered pixel is
// ka Ia + kd Ip (N.L), in each shading: flat from the triangle's own eye
// positions, Gouraud and Phong from the vertex normals through the normal
// matrix. The camera is rotated too, so the normal matrix is the view's
// rotation times the model's inverse transpose.
TEST(IndependentChecks, NormalMatrixUnderNonUniformScale)
{
    // Object space: a square in the plane with normal (1, 0, 1) / sqrt 2,
    // spanned by t2 (u) and t1 (v), counter-clockwise about n = t2 x t1.
    const glm::dvec3 t1(0.0, 1.0, 0.0), t2 = glm::normalize(glm::dvec3(1.0, 0.0, -1.0));
    const glm::dvec3 nObject = glm::cross(t2, t1);
    const double half = 0.5;
    Mesh mesh;
    mesh.name = "scaled plane";
    for (const glm::dvec2 corner : {glm::dvec2(-1, -1), glm::dvec2(1, -1), glm::dvec2(1, 1), glm::dvec2(-1, 1)})
        mesh.positions.push_back(glm::vec3(half * (corner.x * t2 + corner.y * t1)));
    mesh.normals.assign(4, glm::vec3(nObject));
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    mesh.model = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -5.0f)) *
                 glm::rotate(glm::mat4(1.0f), glm::radians(20.0f), glm::normalize(glm::vec3(1.0f, 0.5f, 0.0f))) *
                 glm::scale(glm::mat4(1.0f), glm::vec3(4.0f, 1.0f, 0.5f));
    mesh.material = material(glm::vec3(0.0f), glm::vec3(0.2f), {0.7f, 0.6f, 0.5f}, glm::vec3(0.0f), 8.0f);

    const glm::dmat3 linear(glm::dmat4(mesh.model)); // the model's linear part
    const glm::dvec3 n = glm::normalize(glm::cross(linear * t2, linear * t1));
    const glm::dvec3 byModel = glm::normalize(linear * nObject); // the mistake: normals as directions

    Scene scene;
    scene.meshes = {mesh};
    scene.camera = camera({1.2f, 0.9f, 0.5f}, {0.0f, 0.0f, -5.0f}, {0.0f, 1.0f, 0.0f}, 40.0f, 0.5f, 20.0f);
    Lighting lighting;
    lighting.ambient = glm::vec3(0.1f);
    const glm::vec3 towards(0.5f, 0.4f, 1.0f), intensity(0.9f, 0.8f, 0.7f);
    lighting.directionals.push_back({towards, intensity, Space::World});
    scene.lighting = lighting;
    const glm::dvec3 L = glm::normalize(glm::dvec3(towards));
    ASSERT_GT(glm::dot(n, glm::dvec3(scene.camera->eye) - glm::dvec3(mesh.model[3])), 0.0) << "faces the camera";
    const auto lit = [&](const glm::dvec3& N) {
        return glm::dvec3(mesh.material.ka) * 0.1 + glm::dvec3(mesh.material.kd) * glm::dvec3(intensity) *
                                                        std::max(glm::dot(N, L), 0.0);
    };
    const glm::dvec3 want = lit(n);
    EXPECT_GT(test::channelError(glm::vec3(lit(byModel)), want), 0.1)
        << "the scene cannot tell the inverse transpose from the model matrix";

    for (const Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        SCOPED_TRACE("shading " + std::to_string(int(shading)));
        const Rendered r = renderBoth(scene, options(shading));
        const auto [reference, fast, covered] = errorsAgainst(r, want);
        EXPECT_GT(covered, 500);
        // A constant from float matrices and one normalisation: measured
        // 8e-8 (reference) and 1e-7 (fast path).
        EXPECT_LT(reference.error, 1e-5) << reference.where();
        EXPECT_LT(fast.error, 1e-5) << fast.where();
    }
}

// Flat shading lights a triangle once, at the centroid of its eye-space
// vertices, with its unit geometric normal normalize((b - a) x (c - a))
// (BENCH_SCENES.md), never with its vertex normals. Under a point light
// close by, L, V and fatt change across the triangle, so the one colour
// depends on where it is lit: by hand at the centroid of the world-space
// vertices (the view is affine, so centroids correspond), and every covered
// pixel must have it. The model matrix rotates and moves the triangle, the
// camera is rotated, the vertex normals all point elsewhere.
TEST(IndependentChecks, FlatShadingLightsTheCentroidUnderAPointLight)
{
    Mesh mesh;
    mesh.name = "facet";
    mesh.positions = {{-1.4f, -0.9f, -0.2f}, {1.5f, -0.6f, -0.8f}, {0.0f, 1.3f, 0.0f}};
    mesh.normals.assign(3, glm::vec3(1.0f, 0.0f, 0.0f)); // not the facet's normal: flat must not read them
    mesh.triangles = {{0, 1, 2}};
    mesh.model = glm::translate(glm::mat4(1.0f), glm::vec3(0.2f, -0.1f, -3.0f)) *
                 glm::rotate(glm::mat4(1.0f), glm::radians(30.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    mesh.material = material(glm::vec3(0.0f), glm::vec3(0.1f), {0.8f, 0.6f, 0.4f}, glm::vec3(0.7f), 6.0f);
    mesh.shading = Shading::Flat;

    Scene scene;
    scene.meshes = {mesh};
    scene.camera = camera({-1.0f, 0.8f, 1.5f}, {0.1f, 0.0f, -3.0f}, {0.1f, 1.0f, 0.0f}, 45.0f, 0.5f, 20.0f);
    const glm::dvec3 eye(scene.camera->eye);
    const glm::dmat4 model(mesh.model);
    glm::dvec3 v[3];
    for (int i = 0; i < 3; ++i) v[i] = glm::dvec3(model * glm::dvec4(glm::dvec3(mesh.positions[i]), 1.0));
    const glm::dvec3 centroid = (v[0] + v[1] + v[2]) / 3.0;
    const glm::dvec3 n = glm::normalize(glm::cross(v[1] - v[0], v[2] - v[0]));
    ASSERT_GT(glm::dot(n, eye - centroid), 0.0) << "the facet faces the camera";

    const glm::vec3 lightAt = glm::vec3(centroid + 0.9 * n + glm::dvec3(0.4, 0.3, 0.0));
    Lighting lighting;
    lighting.ambient = glm::vec3(0.2f);
    lighting.points.push_back({lightAt, {1.0f, 0.95f, 0.9f}, 1.0f, 0.3f, 0.5f, Space::World});
    scene.lighting = lighting;
    const std::vector<HandLight> lights = {{true, glm::dvec3(lightAt), {1.0, 0.95, 0.9}, 1.0, 0.3, 0.5}};
    const glm::dvec3 ambient(0.2);
    const glm::dvec3 want = test::handPhong(mesh.material, ambient, lights, centroid, n, eye);
    // The mistakes to tell apart: lit at a vertex, or with the vertex normal.
    for (int i = 0; i < 3; ++i)
        EXPECT_GT(test::channelError(glm::vec3(test::handPhong(mesh.material, ambient, lights, v[i], n, eye)), want), 0.02)
            << "vertex " << i;
    const glm::dvec3 vertexNormal = glm::normalize(glm::dmat3(model) * glm::dvec3(1.0, 0.0, 0.0));
    EXPECT_GT(test::channelError(glm::vec3(test::handPhong(mesh.material, ambient, lights, centroid, vertexNormal, eye)), want),
              0.05);

    const Rendered r = renderBoth(scene, options(Shading::Flat));
    const auto [reference, fast, covered] = errorsAgainst(r, want);
    EXPECT_GT(covered, 500);
    // One float evaluation against double: measured 1.3e-8 (reference) and
    // 2.5e-8 (fast path, whose set-up lights flat triangles in SIMD lanes).
    EXPECT_LT(reference.error, 1e-5) << reference.where();
    EXPECT_LT(fast.error, 1e-5) << fast.where();
}

// A triangle with one vertex behind the eye is clipped at the near plane;
// the clipper's new vertices carry interpolated attributes (eye position,
// normal, Gouraud colour), and what is drawn must be the original
// triangle's attributes, perspective-correct: at the point P where a
// pixel's ray meets the triangle's plane, with P's barycentrics (l0, l1, l2)
// in the original world-space triangle, Gouraud gives sum l_i c_i (c_i lit
// by hand at vertex i with its normal) and Phong lights P with
// normalize(sum l_i n_i).
TEST(IndependentChecks, AttributesAcrossANearPlaneClip)
{
    const Camera cam = camera({0.3f, 0.2f, 0.6f}, {0.0f, -0.1f, -3.0f}, {0.0f, 1.0f, 0.0f}, 60.0f, 1.0f, 30.0f);
    const HandCamera hand(cam, kWidth, kHeight);
    // Eye space: vertex 0 behind the eye (view depth -0.4), 1 and 2 beyond near.
    const glm::dvec3 eyeSpace[3] = {{0.1, -0.6, 0.4}, {-2.5, -0.9, -6.0}, {2.2, 1.0, -5.0}};
    const glm::dvec3 normals[3] = {glm::normalize(glm::dvec3(0.2, 1.0, 0.5)), glm::normalize(glm::dvec3(-0.7, 0.4, 0.6)),
                                   glm::normalize(glm::dvec3(0.6, -0.2, 0.8))};
    Mesh mesh;
    mesh.name = "crossing near";
    for (int i = 0; i < 3; ++i) {
        mesh.positions.push_back(glm::vec3(hand.worldFromEye(eyeSpace[i])));
        mesh.normals.push_back(glm::vec3(normals[i]));
    }
    mesh.triangles = {{0, 1, 2}};
    mesh.material = material(glm::vec3(0.0f), glm::vec3(0.2f), {0.6f, 0.55f, 0.5f}, glm::vec3(0.4f), 10.0f);
    // The stored (float) positions and normals are the triangle drawn.
    glm::dvec3 v[3], vn[3];
    for (int i = 0; i < 3; ++i) v[i] = glm::dvec3(mesh.positions[i]), vn[i] = glm::normalize(glm::dvec3(mesh.normals[i]));
    ASSERT_LT(hand.viewDepth(v[0]), 0.0);
    ASSERT_GT(hand.viewDepth(v[1]), cam.near);
    ASSERT_GT(hand.viewDepth(v[2]), cam.near);

    Scene scene;
    scene.meshes = {mesh};
    scene.camera = cam;
    Lighting lighting;
    lighting.ambient = glm::vec3(0.1f);
    const glm::vec3 lightAt = glm::vec3(hand.worldFromEye({0.5, 1.0, -2.0}));
    lighting.points.push_back({lightAt, glm::vec3(1.0f), 1.0f, 0.05f, 0.01f, Space::World});
    lighting.directionals.push_back({{-0.3f, 0.5f, 1.0f}, glm::vec3(0.4f), Space::World});
    scene.lighting = lighting;
    const std::vector<HandLight> lights = {{true, glm::dvec3(lightAt), glm::dvec3(1.0), 1.0, 0.05, 0.01},
                                           {false, {-0.3, 0.5, 1.0}, glm::dvec3(0.4)}};
    const glm::dvec3 ambient(0.1);
    glm::dvec3 vertexColor[3];
    for (int i = 0; i < 3; ++i) vertexColor[i] = test::handPhong(mesh.material, ambient, lights, v[i], vn[i], hand.eye);
    const glm::dvec3 planeNormal = glm::normalize(glm::cross(v[1] - v[0], v[2] - v[0]));
    // The barycentrics, in the original world-space triangle, of the point a
    // pixel's ray meets its plane at.
    const auto barycentricAt = [&](int x, int y) -> std::optional<glm::dvec3> {
        const auto P = test::hitPlane(hand.eye, hand.ray(x, y), v[0], planeNormal);
        if (!P) return std::nullopt;
        return test::barycentric(*P, v[0], v[1], v[2]);
    };
    // The colour at barycentrics l of the original triangle.
    const auto expected = [&](Shading shading, const glm::dvec3& l) {
        if (shading == Shading::Gouraud) return l.x * vertexColor[0] + l.y * vertexColor[1] + l.z * vertexColor[2];
        const glm::dvec3 P = l.x * v[0] + l.y * v[1] + l.z * v[2];
        return test::handPhong(mesh.material, ambient, lights, P, glm::normalize(l.x * vn[0] + l.y * vn[1] + l.z * vn[2]),
                               hand.eye);
    };

    for (const Shading shading : {Shading::Gouraud, Shading::Phong}) {
        SCOPED_TRACE("shading " + std::to_string(int(shading)));
        const Rendered r = renderBoth(scene, options(shading));
        Worst reference, fast;
        glm::dvec3 lo(1e9), hi(-1e9);
        int checked = 0, beyond = 0;
        std::string firstBeyond;
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                const auto P = test::hitPlane(hand.eye, hand.ray(x, y), v[0], planeNormal);
                if (!P || hand.viewDepth(*P) < cam.near * 1.02) continue;
                const glm::dvec3 l = test::barycentric(*P, v[0], v[1], v[2]);
                if (l.x < 0.01 || l.y < 0.01 || l.z < 0.01) continue;
                ++checked;
                ASSERT_NE(r.reference.triangleId[r.reference.index(x, y)], 0u) << x << "," << y;
                const glm::dvec3 want = expected(shading, l);
                lo = glm::min(lo, want), hi = glm::max(hi, want);
                // Snapping (PHONG_SPEC.md section 4: vertices on a 1/256-pixel
                // grid) moves each drawn vertex by up to 1/512 pixel per axis,
                // and the barycentrics at the pixel with it, by about their
                // change over that distance: bounded by their change over
                // 1/128 pixel (from the next pixels'). The tolerance is what
                // such a change does to the hand colour, plus 2e-5 for float.
                double step = 0.0;
                for (const glm::ivec2 next : {glm::ivec2(x + 1, y), glm::ivec2(x, y + 1)})
                    if (const auto ln = barycentricAt(next.x, next.y))
                        step = std::max({step, std::abs(ln->x - l.x), std::abs(ln->y - l.y), std::abs(ln->z - l.z)});
                const double delta = step / 128.0;
                double slack = 0.0;
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j) {
                        if (i == j) continue;
                        glm::dvec3 moved = l;
                        moved[i] += delta, moved[j] -= delta;
                        slack = std::max(slack, test::channelError(glm::vec3(expected(shading, moved)), want));
                    }
                const double tolerance = 2e-5 + slack;
                const double e = std::max(test::channelError(r.reference.colorAt(x, y), want),
                                          test::channelError(r.fast.colorAt(x, y), want));
                reference.add(test::channelError(r.reference.colorAt(x, y), want), x, y);
                fast.add(test::channelError(r.fast.colorAt(x, y), want), x, y);
                if (e > tolerance && beyond++ == 0)
                    firstBeyond = "(" + std::to_string(x) + "," + std::to_string(y) + "): error " + std::to_string(e) +
                                  ", tolerance " + std::to_string(tolerance);
            }
        EXPECT_GT(checked, 1000);
        const glm::dvec3 range = hi - lo;
        EXPECT_GT(std::max({range.x, range.y, range.z}), 0.05)
            << "the attributes hardly vary: the test could not see them misplaced";
        EXPECT_EQ(beyond, 0) << "pixels beyond the tolerance, the first at " << firstBeyond;
        // And a bound of its own: measured worst 1.8e-5 Gouraud, 3.3e-4 Phong
        // (reference and fast path alike, and 3.0e-4 with vertex 0 moved in
        // front of the near plane: none of it is the clip's, it is the
        // snapping, on a highlight where the vertex normals differ by up to
        // 90 degrees). A clipper that misplaced attributes moves them by
        // percents.
        EXPECT_LT(reference.error, 1e-3) << reference.where();
        EXPECT_LT(fast.error, 1e-3) << fast.where();
    }
}
