// PreparedScene: every kind of change gives exactly the image of a fresh
// render of the equivalent plain Scene; a failed change leaves the scene as
// it was; ids stay with their meshes; the picker follows the changes and
// rebuilds only what changed.
#include "framebuffer_compare.h"
#include "reference_test_util.h"

#include "phongrast/demo_scene.h"
#include "phongrast/error.h"
#include "phongrast/pick.h"
#include "phongrast/prepared_scene.h"
#include "phongrast/procedural.h"
#include "phongrast/renderer.h"
#include "phongrast/camera_fit.h"
#include "scene/quick_look.h" // boundingSphere(Scene)

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace phongrast;
using phongrast::testing::identicalImage;

namespace {

constexpr int kW = 160, kH = 100;

RenderOptions options() { return phongrast::test::smallOptions(kW, kH); }

Framebuffer renderFresh(const Scene& scene)
{
    Renderer r(options());
    Framebuffer fb;
    r.render(scene, fb);
    return fb;
}

// Three meshes: one with normals, one without (averaged, split at creases),
// one off to the side.
Scene threeMeshes()
{
    Scene s;
    Mesh sphere = makeSphere(800);
    sphere.name = "sphere";
    sphere.model = glm::translate(glm::mat4(1.0f), glm::vec3(-0.8f, 0.0f, 0.0f)) * glm::scale(glm::mat4(1.0f), glm::vec3(0.6f));
    s.meshes.push_back(sphere);
    Mesh cylinder = makeCylinderWithoutNormals(24);
    cylinder.name = "cylinder";
    cylinder.model = glm::translate(glm::mat4(1.0f), glm::vec3(0.7f, 0.0f, 0.0f)) * glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));
    cylinder.shading = Shading::Gouraud;
    s.meshes.push_back(cylinder);
    Mesh torus = makeTorus(300);
    torus.name = "torus";
    torus.model = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.8f, -0.5f)) * glm::scale(glm::mat4(1.0f), glm::vec3(0.4f));
    torus.shading = Shading::Flat;
    s.meshes.push_back(torus);
    return s;
}

// A scene kept both ways: every change is made to the prepared scene and to
// the plain copy, and the two are rendered and compared.
struct Twin {
    Scene plain = threeMeshes();
    PreparedScene prepared{threeMeshes()};
    Renderer renderer{options()}; // kept across the changes, as an interactive program keeps it

    ::testing::AssertionResult same()
    {
        Framebuffer fb;
        renderer.render(prepared, fb);
        return identicalImage(renderFresh(plain), fb);
    }
};

} // namespace

TEST(PreparedScene, ChangesGiveTheImageOfAFreshRender)
{
    Twin t;
    ASSERT_TRUE(t.same()) << "as built";
    const MeshId sphere = t.prepared.meshId(0), cylinder = t.prepared.meshId(1), torus = t.prepared.meshId(2);

    // Camera and lights: a scene without them uses the quick-look ones.
    Camera camera;
    camera.eye = {0.3f, 0.5f, 4.0f};
    t.plain.camera = camera;
    t.prepared.setCamera(camera);
    EXPECT_TRUE(t.same()) << "camera";
    Lighting lights;
    lights.ambient = glm::vec3(0.1f);
    lights.points.push_back({{2, 2, 2}, {1, 0.8f, 0.6f}, 1, 0, 0.05f, Space::World});
    t.plain.lighting = lights;
    t.prepared.setLighting(lights);
    EXPECT_TRUE(t.same()) << "lights";

    // Model matrix and material: O(1) changes.
    const glm::mat4 moved = glm::rotate(t.plain.meshes[2].model, 0.7f, glm::vec3(1, 0, 0));
    t.plain.meshes[2].model = moved;
    t.prepared.setModel(torus, moved);
    EXPECT_TRUE(t.same()) << "model";
    Material red;
    red.kd = {0.8f, 0.1f, 0.1f};
    t.plain.meshes[1].material = red;
    t.prepared.setMaterial(cylinder, red);
    EXPECT_TRUE(t.same()) << "material of a mesh with averaged normals";
    t.plain.meshes[0].shading = Shading::Flat;
    t.prepared.setShading(sphere, Shading::Flat);
    EXPECT_TRUE(t.same()) << "shading";

    // Edited vertices, with the mesh's own normals and with averaged ones.
    const std::vector<glm::vec3> bump = {{0.0f, 1.3f, 0.0f}, {0.1f, 1.2f, 0.1f}};
    std::copy(bump.begin(), bump.end(), t.plain.meshes[0].positions.begin() + 1);
    t.prepared.setPositions(sphere, 1, bump);
    EXPECT_TRUE(t.same()) << "positions with normals";
    const std::vector<glm::vec3> lifted = {{0.0f, 1.6f, 0.0f}};
    t.plain.meshes[1].positions[3] = lifted[0];
    t.prepared.setPositions(cylinder, 3, lifted);
    EXPECT_TRUE(t.same()) << "positions of a mesh with averaged normals";
    const std::vector<glm::vec3> tilted = {glm::normalize(glm::vec3(1, 1, 0))};
    t.plain.meshes[0].normals[40] = tilted[0];
    t.prepared.setNormals(sphere, 40, tilted);
    EXPECT_TRUE(t.same()) << "normals";
    t.plain.meshes[1].creaseDegrees = 10.0f;
    t.prepared.setCrease(cylinder, 10.0f);
    EXPECT_TRUE(t.same()) << "crease";

    // New, replaced and removed meshes: object ids follow the order.
    Mesh quad = phongrast::test::screenMesh({{10, 10}, {60, 10}, {60, 50}, {10, 50}}, {{0, 1, 2}, {0, 2, 3}}, kW, kH);
    quad.model = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 1.0f));
    t.plain.meshes.push_back(quad);
    const MeshId quadId = t.prepared.addMesh(quad);
    EXPECT_TRUE(t.same()) << "added";
    t.plain.meshes[0] = makeSphere(200);
    t.prepared.replaceMesh(sphere, makeSphere(200));
    EXPECT_TRUE(t.same()) << "replaced";
    t.plain.meshes.erase(t.plain.meshes.begin() + 1);
    t.prepared.removeMesh(cylinder);
    EXPECT_TRUE(t.same()) << "removed";
    EXPECT_EQ(t.prepared.meshIndex(quadId), 2u);
    EXPECT_EQ(t.prepared.meshIndex(torus), 1u);
    EXPECT_FALSE(t.prepared.contains(cylinder));

    // Back to the quick-look camera, whose sphere must follow the edits.
    t.plain.camera.reset();
    t.prepared.setCamera(std::nullopt);
    EXPECT_TRUE(t.same()) << "quick-look camera after edits";
    const glm::mat4 far = glm::translate(glm::mat4(1.0f), glm::vec3(3.0f, 0.0f, 0.0f));
    t.plain.meshes[1].model = far;
    t.prepared.setModel(torus, far);
    EXPECT_TRUE(t.same()) << "quick-look camera refitted after a move";

    // toScene is the plain twin.
    const Scene copy = t.prepared.toScene();
    EXPECT_TRUE(identicalImage(renderFresh(copy), renderFresh(t.plain)));
}

TEST(PreparedScene, AFailedChangeLeavesTheSceneAsItWas)
{
    Twin t;
    const MeshId sphere = t.prepared.meshId(0), cylinder = t.prepared.meshId(1);
    const auto expectError = [&](const std::string& fragment, auto&& change) {
        try {
            change();
            ADD_FAILURE() << "accepted; expected: " << fragment;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
        }
        EXPECT_TRUE(t.same()) << "after the refused change: " << fragment;
    };
    const std::vector<glm::vec3> bad = {{0, 0, 0}, {NAN, 0, 0}};
    expectError("mesh 0 'sphere': position 6 is not finite", [&] { t.prepared.setPositions(sphere, 5, bad); });
    expectError("mesh 1 'cylinder': positions 49 .. 51 (exclusive) are not all among the mesh's 50",
                [&] { t.prepared.setPositions(cylinder, 49, std::vector<glm::vec3>(2)); });
    expectError("mesh 1 'cylinder': has no normals of its own", [&] {
        t.prepared.setNormals(cylinder, 0, std::vector<glm::vec3>{{0, 0, 1}});
    });
    expectError("mesh 0 'sphere': normal 3 is not a finite non-zero vector",
                [&] { t.prepared.setNormals(sphere, 3, std::vector<glm::vec3>{{0, 0, 0}}); });
    glm::mat4 singular(1.0f);
    singular[1] = glm::vec4(0.0f);
    expectError("mesh 0 'sphere': model matrix is singular", [&] { t.prepared.setModel(sphere, singular); });
    Material negative;
    negative.kd.x = -1.0f;
    expectError("mesh 1 'cylinder': material kd is negative", [&] { t.prepared.setMaterial(cylinder, negative); });
    expectError("mesh 1 'cylinder': crease angle must be in [0, 180] degrees", [&] { t.prepared.setCrease(cylinder, 200.0f); });
    Mesh broken = makeSphere(100);
    broken.name = "broken";
    broken.triangles[7].y = 100000;
    expectError("mesh 3 'broken': triangle 7 uses vertex 100000 of", [&] { t.prepared.addMesh(broken); });
    expectError("mesh 1 'broken': triangle 7 uses vertex 100000", [&] { t.prepared.replaceMesh(cylinder, broken); });
    expectError("prepared scene: no mesh has id 12345", [&] { t.prepared.removeMesh(12345); });
    expectError("prepared scene: mesh index 3 is not below the mesh count 3", [&] { (void)t.prepared.meshId(3); });
    Camera camera;
    camera.target = camera.eye;
    expectError("camera eye and target are the same point", [&] { t.prepared.setCamera(camera); });
    Lighting lights;
    lights.ambient.y = NAN;
    expectError("ambient light is not finite", [&] { t.prepared.setLighting(lights); });
    expectError("background colour is not finite", [&] { t.prepared.setBackground({0, INFINITY, 0}); });
    EXPECT_THROW(PreparedScene{Scene{.meshes = {broken}}}, Error);
}

TEST(PreparedScene, IdsAreStableAndNeverReused)
{
    PreparedScene s;
    const MeshId a = s.addMesh(makeSphere(50)), b = s.addMesh(makeSphere(60)), c = s.addMesh(makeSphere(70));
    EXPECT_NE(a, b);
    s.removeMesh(b);
    const MeshId d = s.addMesh(makeSphere(80));
    EXPECT_NE(d, b);
    EXPECT_NE(d, a);
    EXPECT_EQ(s.meshCount(), 3u);
    EXPECT_EQ(s.meshIndex(a), 0u);
    EXPECT_EQ(s.meshIndex(c), 1u);
    EXPECT_EQ(s.meshIndex(d), 2u);
    EXPECT_EQ(s.mesh(c).positions.size(), makeSphere(70).positions.size());
    const std::uint64_t before = s.geometryRevision(c);
    s.setModel(c, glm::scale(glm::mat4(1.0f), glm::vec3(2.0f)));
    EXPECT_EQ(s.geometryRevision(c), before) << "a move is not a change of geometry";
    s.setPositions(c, 0, std::vector<glm::vec3>{{0, 2, 0}});
    EXPECT_GT(s.geometryRevision(c), before);
}

// Ids are found by a search over meshes kept in id order: after adds,
// removals at the front, middle and back, and replacements, every id still
// names its mesh, and removed or never-given ids name none.
TEST(PreparedScene, IdsNameTheirMeshesAfterManyEdits)
{
    PreparedScene s;
    std::vector<MeshId> live, gone;
    std::vector<std::size_t> positions; // of each live mesh, to tell them apart
    const auto add = [&](int n) {
        live.push_back(s.addMesh(makeSphere(n)));
        positions.push_back(makeSphere(n).positions.size());
    };
    for (int k = 0; k < 300; ++k) add(12 + k % 5);
    for (std::size_t k : {std::size_t(0), std::size_t(150), std::size_t(297)}) { // front, middle, back
        gone.push_back(live[k]);
        s.removeMesh(live[k]);
        live.erase(live.begin() + std::ptrdiff_t(k));
        positions.erase(positions.begin() + std::ptrdiff_t(k));
    }
    for (std::size_t k = 0; k < live.size(); k += 7) {
        s.replaceMesh(live[k], makeSphere(20));
        positions[k] = makeSphere(20).positions.size();
    }
    for (int k = 0; k < 40; ++k) add(10);
    ASSERT_EQ(s.meshCount(), live.size());
    for (std::size_t k = 0; k < live.size(); ++k) {
        EXPECT_TRUE(s.contains(live[k]));
        EXPECT_EQ(s.meshIndex(live[k]), k);
        EXPECT_EQ(s.meshId(k), live[k]);
        EXPECT_EQ(s.mesh(live[k]).positions.size(), positions[k]) << "mesh " << k;
    }
    for (MeshId id : gone) {
        EXPECT_FALSE(s.contains(id));
        EXPECT_THROW(s.meshIndex(id), Error);
    }
    EXPECT_FALSE(s.contains(0));
    EXPECT_FALSE(s.contains(live.back() + 1));
    EXPECT_THROW(s.meshIndex(live.back() + 1), Error);
}

// The drawn mesh of a mesh without normals has averaged ones, the given mesh
// stays as given.
TEST(PreparedScene, DrawnMeshHasAveragedNormals)
{
    PreparedScene s;
    const MeshId id = s.addMesh(makeCylinderWithoutNormals(12));
    EXPECT_TRUE(s.mesh(id).normals.empty());
    const Mesh& drawn = s.drawnMesh(id);
    EXPECT_EQ(drawn.normals.size(), drawn.positions.size());
    EXPECT_EQ(drawn.triangles.size(), s.mesh(id).triangles.size());
    // A mesh without triangles or normals is kept and draws nothing.
    Mesh points;
    points.positions = {{0, 0, 0}, {1, 0, 0}};
    const MeshId p = s.addMesh(points);
    EXPECT_TRUE(s.drawnMesh(p).normals.empty());
    Renderer r(options());
    Framebuffer fb;
    EXPECT_NO_THROW(r.render(s, fb));
}

TEST(PreparedScene, PickerFollowsTheChangesAndRebuildsOnlyWhatChanged)
{
    Twin t;
    Camera camera;
    camera.eye = {0.0f, 0.2f, 4.0f};
    t.prepared.setCamera(camera);
    t.plain.camera = camera;
    PickOptions po;
    po.width = kW;
    po.height = kH;
    Picker picker(t.prepared, po);
    EXPECT_EQ(picker.lastRebuildCount(), 3u);
    const auto agreesWithIds = [&](const char* when) {
        Framebuffer fb;
        t.renderer.render(t.prepared, fb);
        int agreed = 0, covered = 0;
        for (int y = 2; y < kH; y += 7)
            for (int x = 3; x < kW; x += 7) {
                const std::size_t i = fb.index(x, y);
                const std::optional<PickHit> hit = picker.pick(float(x), float(y));
                if (fb.objectId[i] == 0) continue;
                ++covered;
                agreed += hit && hit->objectId + 1 == fb.objectId[i] && hit->triangleId + 1 == fb.triangleId[i];
            }
        // Pixel centres near a triangle's edge may fall on either side for the
        // rasterizer's snapped vertices and the ray's exact ones.
        EXPECT_GT(covered, 40) << when;
        EXPECT_GE(agreed, covered * 95 / 100) << when;
    };
    agreesWithIds("built");
    const MeshId torus = t.prepared.meshId(2), cylinder = t.prepared.meshId(1);
    t.prepared.setModel(torus, glm::translate(glm::mat4(1.0f), glm::vec3(0.2f, -0.5f, 0.5f)));
    picker.update(t.prepared);
    EXPECT_EQ(picker.lastRebuildCount(), 0u) << "a move rebuilds no BVH";
    agreesWithIds("moved");
    t.prepared.setPositions(cylinder, 0, std::vector<glm::vec3>{{0, 1.4f, 0}});
    picker.update(t.prepared);
    EXPECT_EQ(picker.lastRebuildCount(), 1u);
    t.prepared.removeMesh(t.prepared.meshId(0));
    picker.update(t.prepared);
    EXPECT_EQ(picker.lastRebuildCount(), 0u) << "the meshes after a removed one keep their BVHs";
    agreesWithIds("after a removal");
}

// A camera given as matrices draws exactly what the same camera as eye,
// target and up draws; an orthographic camera draws a quad at the size its
// view volume gives, whatever its distance.
TEST(PreparedScene, CamerasAsMatricesAndOrthographic)
{
    Scene scene = threeMeshes();
    Camera lookAt;
    lookAt.eye = {1.0f, 1.0f, 4.0f};
    lookAt.fovyDegrees = 50.0f;
    scene.camera = lookAt;
    const Framebuffer expected = renderFresh(scene);
    Camera matrices;
    matrices.matrices = CameraMatrices{glm::lookAtRH(lookAt.eye, lookAt.target, lookAt.up),
                                       glm::perspectiveRH_ZO(glm::radians(50.0f), float(kW) / float(kH), lookAt.near,
                                                             lookAt.far)};
    scene.camera = matrices;
    EXPECT_TRUE(identicalImage(expected, renderFresh(scene)));
    EXPECT_TRUE(phongrast::testing::sameImage(phongrast::test::render(scene, options()), renderFresh(scene), 1));

    // A unit square at z = -d, seen by an orthographic camera 4 units high
    // and 6.4 wide (the image's aspect): it covers a quarter of the height
    // and 1/6.4 of the width, centred.
    for (float d : {2.0f, 20.0f}) {
        Mesh square;
        square.positions = {{-0.5f, -0.5f, -d}, {0.5f, -0.5f, -d}, {0.5f, 0.5f, -d}, {-0.5f, 0.5f, -d}};
        square.triangles = {{0, 1, 2}, {0, 2, 3}};
        square.normals.assign(4, glm::vec3(0, 0, 1));
        Scene ortho;
        ortho.meshes.push_back(square);
        Camera c;
        c.eye = {0, 0, 0};
        c.target = {0, 0, -1};
        c.projection = Projection::Orthographic;
        c.orthoHeight = 4.0f;
        c.near = 0.5f;
        c.far = 30.0f;
        ortho.camera = c;
        const Framebuffer fb = renderFresh(ortho);
        int covered = 0, minX = kW, maxX = -1, minY = kH, maxY = -1;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x)
                if (fb.triangleId[fb.index(x, y)] != 0) {
                    ++covered;
                    minX = std::min(minX, x), maxX = std::max(maxX, x), minY = std::min(minY, y), maxY = std::max(maxY, y);
                }
        // 160 / 6.4 = 25 columns, 100 / 4 = 25 rows: edges at x = 67.5 and
        // 92.5, y = 37.5 and 62.5, exactly on pixel centres, where the
        // top-left rule keeps the left and top edges' pixels.
        EXPECT_EQ(covered, 25 * 25) << "d = " << d;
        EXPECT_EQ(minX, 67);
        EXPECT_EQ(maxX, 91);
        EXPECT_EQ(minY, 37);
        EXPECT_EQ(maxY, 61);
        EXPECT_TRUE(phongrast::testing::sameImage(phongrast::test::render(ortho, options()), fb, 1)) << "d = " << d;
        // The picker's rays are parallel, from the near plane.
        PickOptions po;
        po.width = kW;
        po.height = kH;
        const Picker picker(ortho, po);
        const std::optional<PickHit> centre = picker.pick(80.0f, 50.0f);
        ASSERT_TRUE(centre);
        EXPECT_NEAR(centre->depth, d, 1e-4f * d);
        EXPECT_FALSE(picker.pick(60.0f, 50.0f)) << "left of the square";
        EXPECT_TRUE(picker.pick(90.0f, 60.0f));
    }
}

TEST(PreparedScene, BadCameraMatricesAreRefused)
{
    Scene scene = threeMeshes();
    Camera c;
    c.matrices = CameraMatrices{glm::mat4(1.0f), glm::mat4(0.0f)};
    scene.camera = c;
    EXPECT_THROW(renderFresh(scene), Error);
    c.matrices->clipFromEye = glm::mat4(1.0f);
    c.matrices->eyeFromWorld[2][1] = NAN;
    scene.camera = c;
    EXPECT_THROW(renderFresh(scene), Error);
    // A perspective matrix with its near plane behind the eye.
    c.matrices->eyeFromWorld = glm::mat4(1.0f);
    c.matrices->clipFromEye = glm::perspectiveRH_ZO(1.0f, 1.6f, -1.0f, 10.0f);
    scene.camera = c;
    try {
        renderFresh(scene);
        ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("camera clipFromEye is a perspective projection without 0 < near < far"),
                  std::string::npos)
            << e.what();
    }
}

// The sphere the quick-look camera is fitted to, for a program that builds a
// camera of its own from it (the command line's --orbit): the quick-look
// camera of that sphere, given as the scene's camera, draws the very image of
// no camera; a quickLookSphere replaces the vertices' sphere; a geometry
// change refits it.
TEST(PreparedScene, BoundingSphereIsWhatTheQuickLookCameraIsFittedTo)
{
    PreparedScene scene(threeMeshes());
    Renderer renderer(options());
    Framebuffer withoutCamera, withQuickLook;
    renderer.render(scene, withoutCamera);
    const glm::vec4 sphere = scene.boundingSphere();
    EXPECT_EQ(sphere, boundingSphere(threeMeshes()));
    scene.setCamera(quickLookCamera(sphere));
    renderer.render(scene, withQuickLook);
    EXPECT_TRUE(identicalImage(withoutCamera, withQuickLook));

    scene.setQuickLookSphere(glm::vec4(1.0f, 2.0f, 3.0f, 4.0f));
    EXPECT_EQ(scene.boundingSphere(), glm::vec4(1.0f, 2.0f, 3.0f, 4.0f));
    scene.setQuickLookSphere(std::nullopt);
    EXPECT_EQ(scene.boundingSphere(), sphere);
    const MeshId first = scene.meshId(0);
    scene.setModel(first, glm::translate(glm::mat4(1.0f), glm::vec3(-5.0f, 0.0f, 0.0f)));
    EXPECT_LT(scene.boundingSphere().x, sphere.x);
}

// The reference renderer draws a PreparedScene into a target as it draws the
// equivalent plain Scene.
TEST(PreparedScene, ReferenceIntoATargetEqualsThePlainScene)
{
    const Scene plain = threeMeshes();
    const PreparedScene prepared(threeMeshes());
    std::vector<std::uint32_t> expected(kW * kH), actual(kW * kH, 0xdeadbeefu);
    renderReference(plain, options(), colorTarget(expected.data(), kW, kH));
    renderReference(prepared, options(), colorTarget(actual.data(), kW, kH));
    EXPECT_EQ(expected, actual);
}
