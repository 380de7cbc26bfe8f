// Homogeneous clipping (geometry/clip_triangle.h) on its own and through the
// reference renderer: triangles crossing near and far keep their depth in
// [0, 1] and where it belongs, triangles far beyond the guard band are drawn
// as the same triangle inside it would be, and clipped meshes stay watertight
// (a camera inside a sphere, the near plane cutting a sphere).
#include "geometry/clip_triangle.h"
#include "reference_test_util.h"
#include "phongrast/procedural.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstring>

using namespace phongrast;

namespace {

ClipVertex clipVertex(float x, float y, float z, float w)
{
    ClipVertex v;
    v.clip = {x, y, z, w};
    v.eyePos = {x, y, -w};
    v.eyeNormal = {0.0f, 0.0f, 1.0f};
    v.color = {x, y, z};
    return v;
}

bool sameBits(const ClipVertex& a, const ClipVertex& b) { return std::memcmp(&a, &b, sizeof(ClipVertex)) == 0; }

int countInside(const std::vector<int>& mask)
{
    int n = 0;
    for (int v : mask) n += v;
    return n;
}

} // namespace

TEST(Clipping, TriangleInsideIsKeptAsItIs)
{
    const ClipPlanes planes = makeClipPlanes(64, 64);
    const ClipVertex a = clipVertex(-0.5f, -0.5f, 0.5f, 1.0f), b = clipVertex(0.5f, -0.5f, 0.5f, 1.0f),
                     c = clipVertex(0.0f, 0.5f, 0.7f, 1.0f);
    ClipVertex out[kMaxClippedVertices];
    ASSERT_EQ(clipTriangle(a, b, c, planes, out), 3);
    EXPECT_TRUE(sameBits(out[0], a) && sameBits(out[1], b) && sameBits(out[2], c));
    EXPECT_EQ(outcode(a.clip, planes) | outcode(b.clip, planes) | outcode(c.clip, planes), 0u);
}

TEST(Clipping, TriangleOutsideOnePlaneVanishes)
{
    const ClipPlanes planes = makeClipPlanes(64, 64);
    ClipVertex out[kMaxClippedVertices];
    // All behind the near plane (z < 0, w < 0 for one of them).
    EXPECT_EQ(clipTriangle(clipVertex(0, 0, -0.5f, 0.2f), clipVertex(1, 0, -1, -1), clipVertex(0, 1, -0.1f, 0.5f), planes, out), 0);
    // All beyond far (z > w).
    EXPECT_EQ(clipTriangle(clipVertex(0, 0, 2, 1), clipVertex(1, 0, 3, 2), clipVertex(0, 1, 1.5f, 1), planes, out), 0);
    EXPECT_NE(outcode(clipVertex(0, 0, 2, 1).clip, planes) & outcode(clipVertex(1, 0, 3, 2).clip, planes), 0u);
}

TEST(Clipping, NearAndFarCrossingsLandOnThePlanes)
{
    const ClipPlanes planes = makeClipPlanes(64, 64);
    ClipVertex out[kMaxClippedVertices];
    // One vertex behind the eye (w < 0), one beyond far, one inside.
    const int n = clipTriangle(clipVertex(0.0f, 0.0f, -3.0f, -2.0f), clipVertex(0.5f, 0.2f, 0.5f, 1.0f),
                               clipVertex(0.1f, 0.9f, 7.0f, 5.0f), planes, out);
    ASSERT_GE(n, 3);
    ASSERT_LE(n, kMaxClippedVertices);
    int onNear = 0, onFar = 0;
    for (int i = 0; i < n; ++i) {
        const glm::vec4& c = out[i].clip;
        EXPECT_EQ(outcode(c, planes), 0u) << "vertex " << i;
        EXPECT_GT(c.w, 0.0f);
        EXPECT_GE(c.z, 0.0f);
        EXPECT_LE(c.z, c.w);
        onNear += c.z == 0.0f;
        onFar += c.z == c.w;
    }
    EXPECT_EQ(onNear, 2);
    EXPECT_EQ(onFar, 2);
}

// Two triangles sharing an edge that crosses a plane, traversing it in
// opposite directions: the new vertex on that edge must be bit-identical in
// both, or the mesh would crack along the clipped edge.
TEST(Clipping, SharedEdgeGivesTheSameNewVertexFromBothSides)
{
    const ClipPlanes planes = makeClipPlanes(64, 48);
    const float gx = planes.guardX, gy = planes.guardY;
    struct Edge {
        const char* plane;
        glm::vec4 in, out;
    };
    const Edge edges[] = {
        {"near", {0.1f, 0.2f, 0.3f, 1.0f}, {0.3f, -0.1f, -0.7f, -0.4f}},
        {"far", {0.1f, 0.2f, 0.3f, 1.0f}, {0.7f, 0.1f, 9.3f, 3.1f}},
        {"left", {0.1f, 0.2f, 0.3f, 1.0f}, {-3.7f * gx, 0.3f, 0.6f, 1.3f}},
        {"right", {0.1f, 0.2f, 0.3f, 1.0f}, {5.1f * gx, -0.3f, 0.5f, 1.1f}},
        {"bottom", {0.1f, 0.2f, 0.3f, 1.0f}, {0.2f, -2.9f * gy, 0.6f, 1.7f}},
        {"top", {0.1f, 0.2f, 0.3f, 1.0f}, {-0.4f, 7.3f * gy, 0.4f, 0.9f}},
    };
    for (const Edge& e : edges) {
        SCOPED_TRACE(e.plane);
        const ClipVertex p = clipVertex(e.in.x, e.in.y, e.in.z, e.in.w), q = clipVertex(e.out.x, e.out.y, e.out.z, e.out.w);
        const ClipVertex r = clipVertex(-0.3f, 0.6f, 0.5f, 1.0f), s = clipVertex(0.4f, -0.5f, 0.4f, 1.0f);
        ClipVertex a[kMaxClippedVertices], b[kMaxClippedVertices];
        const int na = clipTriangle(p, q, r, planes, a), nb = clipTriangle(q, p, s, planes, b);
        ASSERT_GE(na, 3);
        ASSERT_GE(nb, 3);
        int shared = 0;
        for (int i = 0; i < na; ++i)
            for (int j = 0; j < nb; ++j) shared += sameBits(a[i], b[j]);
        EXPECT_EQ(shared, 2); // p itself and the new vertex on p-q
    }
}

// A floor y = -h under the eye, reaching behind the eye (w <= 0) and beyond
// far. Seen by screenCamera (near 0.5, far 10, tan(fovy / 2) = 1), the ray
// through a pixel centre meets it at eye distance t = h / -y_ndc; the floor is
// drawn exactly where near <= t <= far, at window depth windowDepth(t) (up to
// the snapping of its vertices).
TEST(Clipping, FloorCrossingNearAndFarKeepsItsDepth)
{
    constexpr int w = 48, h = 64;
    constexpr double nearD = 0.5, farD = 10.0, height = 0.2;
    for (const float backZ : {5.0f, 0.0f, -0.25f, -0.5f}) {
        SCOPED_TRACE("back edge at z = " + std::to_string(backZ));
        Mesh floor = test::screenMesh({}, {}, w, h);
        floor.positions = {{-60.0f, -float(height), backZ}, {60.0f, -float(height), backZ}, {0.0f, -float(height), -60.0f}};
        floor.normals.assign(3, glm::vec3(0.0f, 1.0f, 0.0f));
        floor.triangles = {{0, 1, 2}};
        FrameStats stats;
        const Framebuffer fb = test::render(test::screenScene({floor}, float(nearD), float(farD)),
                                            test::smallOptions(w, h, Shading::Phong), &stats);
        EXPECT_EQ(stats.trianglesClipped, 1u);
        int covered = 0, checked = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const std::size_t p = fb.index(x, y);
                ASSERT_GE(fb.depth[p], 0.0f);
                ASSERT_LE(fb.depth[p], 1.0f);
                const double yRay = test::pixelRay(x, y, w, h).y;
                const double t = yRay < 0.0 ? height / -yRay : 1e30;
                const bool want = t >= nearD && t <= farD;
                if (std::abs(t - nearD) < 1e-3 || std::abs(t - farD) < 1e-2) continue; // on a plane
                ++checked;
                ASSERT_EQ(fb.triangleId[p] != 0, want) << "pixel " << x << "," << y << " t = " << t;
                if (!want) continue;
                ++covered;
                // Vertices snap to 1/256 pixel while keeping their depth, which
                // moves the depth plane by up to that much times its gradient.
                const double tNext = height / -test::pixelRay(x, y + 1, w, h).y;
                const double gradient = std::abs(test::windowDepth(tNext, nearD, farD) - test::windowDepth(t, nearD, farD));
                EXPECT_NEAR(fb.depth[p], test::windowDepth(t, nearD, farD), 2e-6 + gradient / 256.0) << x << "," << y;
            }
        EXPECT_EQ(checked, w * h);
        EXPECT_EQ(covered, 12 * w); // rows 33 .. 44: t from 4.27 down to 0.51
    }
}

// A triangle whose vertices lie far beyond the guard band (so it is clipped
// against the band) covers exactly the pixel centres inside the triangle its
// float clip-space vertices describe, except within 0.01 pixel of an edge:
// the clipper must not move an edge that crosses the image, even when both
// ends of that edge are 1e12 pixels away.
TEST(Clipping, GuardBandCrossingDrawsTheTriangleItWasGiven)
{
    constexpr int w = 64, h = 48;
    constexpr float nearD = 0.5f, farD = 10.0f;
    // The vertex stage's own arithmetic (view = model = identity), so the
    // expected edges are those of the very float vertices the renderer sees;
    // only the projection to pixels runs in double.
    const glm::mat4 clipFromEye = glm::perspectiveRH_ZO(glm::radians(test::kScreenFovy), float(w) / float(h), nearD, farD);
    const auto toPixels = [&](const glm::vec3& eye) {
        const glm::vec4 c = clipFromEye * glm::vec4(eye, 1.0f);
        return glm::dvec2((double(c.x) / c.w * 0.5 + 0.5) * w, (0.5 - double(c.y) / c.w * 0.5) * h);
    };
    // Edges: the vertical line x = 20.5 (through centres) and a line of slope
    // 0.37 through (32.3, 24.1).
    const glm::dvec2 a(20.5, 24.1 + 0.37 * (20.5 - 32.3)), dir = glm::normalize(glm::dvec2(1.0, 0.37));
    const glm::dvec2 across(dir.y, -dir.x); // perpendicular to dir, pointing up-right
    for (const bool bothEndsFar : {false, true})
        for (const double scale : {400.0, 1e5, 1e7, 1e9, 1e12}) {
            SCOPED_TRACE("scale " + std::to_string(scale) + (bothEndsFar ? ", both ends of the sloped edge far" : ""));
            // From the corner a: one edge straight up, one along dir; or the
            // sloped edge alone crossing the image with both of its ends (and
            // the apex) `scale` pixels away.
            const std::vector<glm::dvec2> wanted =
                bothEndsFar ? std::vector<glm::dvec2>{a - scale * dir, a + scale * dir, a + scale * across}
                            : std::vector<glm::dvec2>{a, a + scale * dir, a + glm::dvec2(0.0, -scale)};
            const Mesh mesh = test::screenMesh(wanted, {{0, 1, 2}}, w, h);
            glm::dvec2 v[3];
            for (int i = 0; i < 3; ++i) v[i] = toPixels(mesh.positions[i]);
            const double orientation = (v[1] - v[0]).x * (v[2] - v[0]).y - (v[1] - v[0]).y * (v[2] - v[0]).x;
            FrameStats stats;
            const Framebuffer fb = test::render(test::screenScene({mesh}, nearD, farD), test::smallOptions(w, h), &stats);
            EXPECT_EQ(stats.trianglesClipped, scale > 1e4 ? 1u : 0u);
            int covered = 0, checked = 0;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const glm::dvec2 c(x + 0.5, y + 0.5);
                    double inside = 1e300;
                    for (int i = 0; i < 3; ++i) {
                        const glm::dvec2 p = v[i], q = v[(i + 1) % 3];
                        const double side = ((q - p).x * (c - p).y - (q - p).y * (c - p).x) / glm::length(q - p);
                        inside = std::min(inside, orientation > 0 ? side : -side);
                    }
                    if (std::abs(inside) < 0.01) continue;
                    ++checked;
                    const std::size_t p = fb.index(x, y);
                    ASSERT_EQ(fb.triangleId[p] != 0, inside > 0) << "pixel " << x << "," << y << ", " << inside << " from an edge";
                    if (fb.triangleId[p] != 0) {
                        ++covered;
                        ASSERT_NEAR(fb.depth[p], test::windowDepth(2.0, nearD, farD), 1e-6);
                    }
                }
            EXPECT_GT(checked, w * h - 2 * (w + h));
            EXPECT_GT(covered, 300);
        }
}

// From inside a closed convex mesh every ray meets the surface exactly once in
// front of the eye, so every pixel is covered by exactly one triangle — the
// triangles around the eye are clipped by near and the guard band, and any
// crack along a clipped edge would show as a background pixel.
TEST(Clipping, CameraInsideASphereSeesEveryPixelExactlyOnce)
{
    constexpr int w = 80, h = 60;
    Mesh sphere = makeSphere(2000);
    sphere.model = glm::scale(glm::mat4(1.0f), glm::vec3(3.0f));
    sphere.material = test::emissiveMaterial(glm::vec3(1.0f));
    const glm::vec3 targets[] = {{0, 0, -1}, {0, 1, 0.001f}, {1, -0.3f, 0.2f}, {-0.2f, -1, 0.5f}};
    for (const glm::vec3& target : targets) {
        SCOPED_TRACE("looking at " + std::to_string(target.x) + "," + std::to_string(target.y) + "," + std::to_string(target.z));
        Scene scene;
        scene.meshes = {sphere};
        scene.camera = test::screenCamera(0.1f, 10.0f);
        scene.camera->fovyDegrees = 70.0f;
        scene.camera->target = target;
        scene.lighting = Lighting{};
        FrameStats stats;
        const Framebuffer fb = test::render(scene, test::smallOptions(w, h), &stats);
        const std::vector<int> mask = test::coverageMask(fb);
        EXPECT_EQ(mask, std::vector<int>(mask.size(), 1)) << test::countMap(mask, w, h);
        EXPECT_EQ(stats.pixelsCovered, std::uint64_t(w) * h);
        EXPECT_GT(stats.trianglesClipped, 0u);
        // Seen from inside, the outward-facing triangles are back faces.
        EXPECT_EQ(countInside(test::coverageMask(test::render(scene, test::smallOptions(w, h, std::nullopt, Cull::Back)))), 0);
        EXPECT_EQ(countInside(test::coverageMask(test::render(scene, test::smallOptions(w, h, std::nullopt, Cull::Front)))), w * h);
    }
}

// The near plane (z = 0.9) cuts the front cap off a unit sphere seen from z = 3. Front
// faces alone (back faces culled) then form a ring around a hole; back faces
// alone fill the whole disk, each pixel once. Pixel centres within about a
// pixel of the silhouette or the cut circle are left to the rules.
TEST(Clipping, NearPlaneCuttingASphereLeavesNoHoles)
{
    constexpr int w = 96, h = 96;
    constexpr double eyeZ = 3.0, nearD = 2.1, farD = 10.0, fovy = 50.0;
    Scene scene;
    scene.meshes = {makeSphere(20000)};
    scene.meshes[0].material = test::emissiveMaterial(glm::vec3(1.0f));
    Camera cam;
    cam.eye = {0.0f, 0.0f, float(eyeZ)};
    cam.target = {0.0f, 0.0f, 0.0f};
    cam.fovyDegrees = float(fovy);
    cam.near = float(nearD);
    cam.far = float(farD);
    scene.camera = cam;
    scene.lighting = Lighting{};
    const double tanHalf = std::tan(fovy / 2.0 * 3.14159265358979323846 / 180.0);
    const double pixelSize = 2.0 * eyeZ * tanHalf / h; // at the sphere's centre

    FrameStats backStats, frontStats;
    const Framebuffer frontFaces = test::render(scene, test::smallOptions(w, h, std::nullopt, Cull::Back), &backStats);
    const Framebuffer backFaces = test::render(scene, test::smallOptions(w, h, std::nullopt, Cull::Front), &frontStats);
    const Framebuffer both = test::render(scene, test::smallOptions(w, h));
    int ring = 0, disk = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            // Ray from the eye through the pixel centre, d.z = -1: eye distance = t.
            const glm::dvec3 d((2.0 * (x + 0.5) / w - 1.0) * tanHalf, (1.0 - 2.0 * (y + 0.5) / h) * tanHalf, -1.0);
            const glm::dvec3 e(0.0, 0.0, eyeZ);
            const double A = glm::dot(d, d), B = 2.0 * glm::dot(e, d), C = glm::dot(e, e) - 1.0;
            const double missBy = glm::length(glm::cross(-e, d)) / glm::length(d) - 1.0; // < 0: the ray hits
            if (std::abs(missBy) < 1.5 * pixelSize) continue;
            const std::size_t p = frontFaces.index(x, y);
            if (missBy > 0.0) {
                EXPECT_EQ(frontFaces.triangleId[p], 0u) << x << "," << y;
                EXPECT_EQ(backFaces.triangleId[p], 0u) << x << "," << y;
                EXPECT_EQ(both.triangleId[p], 0u) << x << "," << y;
                continue;
            }
            const double tFront = (-B - std::sqrt(B * B - 4 * A * C)) / (2 * A);
            ++disk;
            EXPECT_NE(backFaces.triangleId[p], 0u) << "hole in the back faces at " << x << "," << y;
            EXPECT_NE(both.triangleId[p], 0u) << "hole at " << x << "," << y;
            if (std::abs(tFront - nearD) < 0.03) continue; // at the cut
            const bool wantFront = tFront > nearD;
            ring += wantFront;
            EXPECT_EQ(frontFaces.triangleId[p] != 0, wantFront) << "front faces at " << x << "," << y << " t " << tFront;
            if (wantFront) {
                const double depth = test::windowDepth(tFront, nearD, farD);
                EXPECT_NEAR(frontFaces.depth[p], depth, 2e-3) << x << "," << y;
            }
        }
    EXPECT_GT(disk, 2000);
    EXPECT_GT(ring, 500);
    EXPECT_LT(ring, disk - 500);
    // Back faces alone: each covered pixel by exactly one triangle.
    EXPECT_EQ(frontStats.pixelsCovered, std::uint64_t(countInside(test::coverageMask(backFaces))));
    EXPECT_EQ(backStats.pixelsCovered, std::uint64_t(countInside(test::coverageMask(frontFaces))));
    EXPECT_GT(backStats.trianglesClipped, 0u);
}
