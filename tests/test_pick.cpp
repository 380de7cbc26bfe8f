// Picking (src/pick) against the reference renderer's id buffers: a pick at a
// pixel centre must name the triangle the rasterizer drew there wherever the
// pixel's 3x3 neighbourhood shows one triangle (on a shared edge the
// rasterizer's top-left rule and Embree's watertight test may pick different
// neighbours), and nothing where the neighbourhood is all background.
#include "phongrast/error.h"
#include "phongrast/pick.h"
#include "phongrast/render.h"
#include "pick/embree_device.h"
#include "phongrast/load_scene.h"
#include "phongrast/procedural.h"
#include "scene/quick_look.h"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <sys/wait.h>

namespace phongrast {
namespace {

constexpr int kW = 160, kH = 120;

Scene procedural(const std::string& name, int w = kW, int h = kH)
{
    std::optional<Scene> s = makeProceduralScene(name, w, h);
    if (!s) throw Error("not a procedural scene: " + name);
    return *s;
}

PickOptions options(int w = kW, int h = kH, int threads = 0)
{
    PickOptions o;
    o.width = w;
    o.height = h;
    o.threads = threads;
    return o;
}

Framebuffer reference(const Scene& scene, int w = kW, int h = kH)
{
    RenderOptions o;
    o.width = w;
    o.height = h;
    Framebuffer fb;
    renderReference(scene, o, fb);
    return fb;
}

struct Agreement {
    int onMesh = 0;      // uniform neighbourhoods of one triangle, compared
    int background = 0;  // uniform background neighbourhoods, compared
};

// Picks every pixel and compares with the id buffer where the 3x3
// neighbourhood is uniform. Records failures with the pixel named.
Agreement expectPicksMatchIdBuffer(const Picker& picker, const Framebuffer& fb)
{
    const RectPick all = picker.pickRect(0, 0, fb.width, fb.height);
    Agreement a;
    int failures = 0;
    for (int y = 1; y + 1 < fb.height; ++y)
        for (int x = 1; x + 1 < fb.width; ++x) {
            const std::size_t p = fb.index(x, y);
            bool uniform = true;
            for (int dy = -1; dy <= 1 && uniform; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const std::size_t q = fb.index(x + dx, y + dy);
                    if (fb.triangleId[q] != fb.triangleId[p] || fb.objectId[q] != fb.objectId[p]) {
                        uniform = false;
                        break;
                    }
                }
            if (!uniform) continue;
            const std::optional<PickHit>& hit = all.hits[p];
            if (fb.triangleId[p] == 0) {
                ++a.background;
                if (hit && ++failures <= 10)
                    ADD_FAILURE() << "pixel (" << x << ", " << y << ") is background but the pick hit object "
                                  << hit->objectId << " triangle " << hit->triangleId;
                continue;
            }
            ++a.onMesh;
            if (!hit) {
                if (++failures <= 10)
                    ADD_FAILURE() << "pixel (" << x << ", " << y << ") shows triangle " << fb.triangleId[p] - 1
                                  << " but the pick hit nothing";
            } else if (hit->triangleId != fb.triangleId[p] - 1 || hit->objectId != fb.objectId[p] - 1) {
                if (++failures <= 10)
                    ADD_FAILURE() << "pixel (" << x << ", " << y << "): id buffer object " << fb.objectId[p] - 1
                                  << " triangle " << fb.triangleId[p] - 1 << ", pick object " << hit->objectId
                                  << " triangle " << hit->triangleId;
            }
        }
    EXPECT_EQ(failures, 0);
    return a;
}

void expectAgreementOn(const Scene& scene, int w, int h, int minOnMesh, int minBackground)
{
    Picker picker(scene, options(w, h));
    const Agreement a = expectPicksMatchIdBuffer(picker, reference(scene, w, h));
    // Guard against a vacuous comparison.
    EXPECT_GE(a.onMesh, minOnMesh);
    EXPECT_GE(a.background, minBackground);
}

TEST(Pick, MatchesIdBufferOnSphere) { expectAgreementOn(procedural("sphere:200"), kW, kH, 2000, 2000); }
TEST(Pick, MatchesIdBufferOnDenseSphere) { expectAgreementOn(procedural("sphere:2000"), kW, kH, 500, 2000); }
TEST(Pick, MatchesIdBufferOnTorus) { expectAgreementOn(procedural("torus:300"), kW, kH, 1000, 2000); }
// quads:K: K layers of overdraw, so the pick must find the nearest of K hits.
TEST(Pick, MatchesIdBufferOnOverlappingQuads) { expectAgreementOn(procedural("quads:6"), kW, kH, 5000, 0); }

TEST(Pick, MatchesIdBufferOnRealMesh)
{
    const std::string path = "/usr/share/assimp/models/PLY/Wuson.ply";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is not installed (Debian package assimp-testmodels)";
    Scene scene;
    scene.meshes = loadMeshFile(path);
    // 3732 small triangles: a larger image leaves enough uniform 3x3 blocks.
    expectAgreementOn(scene, 640, 480, 1000, 10000);
}

TEST(Pick, MatchesIdBufferOnMeshWithoutNormals)
{
    // The renderer averages normals (splitting vertices at creases); the
    // triangle ids must not change.
    Scene scene = procedural("torus:300");
    scene.meshes[0].normals.clear();
    scene.meshes[0].creaseDegrees = 20.0f;
    expectAgreementOn(scene, kW, kH, 1000, 2000);
}

TEST(Pick, HitsOnlyBetweenNearAndFar)
{
    // The near plane through the sphere's centre: the rasterizer clips away the
    // front half and draws the inside of the back half; so must the pick.
    Scene scene = procedural("sphere:200");
    Camera camera = quickLookCamera(boundingSphere(scene));
    camera.near = glm::length(camera.eye);
    scene.camera = camera;
    Picker picker(scene, options());
    expectPicksMatchIdBuffer(picker, reference(scene));
    const std::optional<PickHit> centre = picker.pick(kW / 2, kH / 2);
    ASSERT_TRUE(centre);
    EXPECT_LT(centre->worldPosition.z, -0.9f); // the back of the sphere
    EXPECT_GE(centre->depth, camera.near);

    // Far plane in front of the sphere: nothing at all.
    scene.camera->near = 0.1f;
    scene.camera->far = glm::length(camera.eye) - 1.01f;
    picker.update(scene);
    EXPECT_FALSE(picker.pick(kW / 2, kH / 2));
    EXPECT_TRUE(picker.pickRect(0, 0, kW, kH).objects.empty());
}

// Projects a world point to continuous image coordinates with the camera.
glm::vec2 project(const Camera& c, int w, int h, const glm::vec3& world)
{
    const glm::mat4 eyeFromWorld = glm::lookAtRH(c.eye, c.target, c.up);
    const glm::mat4 clipFromEye = glm::perspectiveRH_ZO(glm::radians(c.fovyDegrees), float(w) / float(h), c.near, c.far);
    const glm::vec4 clip = clipFromEye * eyeFromWorld * glm::vec4(world, 1.0f);
    return {(clip.x / clip.w * 0.5f + 0.5f) * float(w), (0.5f - clip.y / clip.w * 0.5f) * float(h)};
}

TEST(Pick, HitLiesOnTheRayThroughThePixelCentre)
{
    Scene scene = procedural("sphere:200");
    const Camera camera = quickLookCamera(boundingSphere(scene));
    Picker picker(scene, options());
    // Integer and fractional coordinates: (x, y) samples image point (x + 1/2, y + 1/2).
    const std::array<glm::vec2, 5> points = {glm::vec2(80, 60), glm::vec2(80.25f, 60.75f), glm::vec2(63, 41),
                                            glm::vec2(99.5f, 77.125f), glm::vec2(70, 55)};
    for (const glm::vec2& p : points) {
        const std::optional<PickHit> hit = picker.pick(p.x, p.y);
        ASSERT_TRUE(hit) << p.x << ", " << p.y;
        const glm::vec2 s = project(camera, kW, kH, hit->worldPosition);
        EXPECT_NEAR(s.x, p.x + 0.5f, 2e-3f);
        EXPECT_NEAR(s.y, p.y + 0.5f, 2e-3f);
        // The unit sphere: on the surface up to faceting (sphere:200 has 8
        // rings of 16 slices: a face centre lies about 1 - cos^2(pi/16) = 0.038
        // inside), with the interpolated normal close to the position.
        EXPECT_NEAR(glm::length(hit->worldPosition), 1.0f, 0.04f);
        EXPECT_GT(glm::dot(hit->worldNormal, glm::normalize(hit->worldPosition)), 0.999f);
        EXPECT_NEAR(glm::length(hit->worldNormal), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::length(hit->eyeNormal), 1.0f, 1e-5f);
        EXPECT_NEAR(hit->distance, glm::length(hit->worldPosition - camera.eye), 1e-4f);
        EXPECT_NEAR(hit->depth, camera.eye.z - hit->worldPosition.z, 1e-4f); // looking down -Z
        EXPECT_NEAR(hit->eyePosition.z, -hit->depth, 1e-6f);
        EXPECT_NEAR(hit->barycentric.x + hit->barycentric.y + hit->barycentric.z, 1.0f, 1e-6f);
        EXPECT_GE(glm::min(hit->barycentric.x, glm::min(hit->barycentric.y, hit->barycentric.z)), -1e-6f);
        // The eye normal is the world normal seen from the camera.
        const glm::mat3 eyeFromWorld(glm::lookAtRH(camera.eye, camera.target, camera.up));
        EXPECT_GT(glm::dot(hit->eyeNormal, eyeFromWorld * hit->worldNormal), 0.99999f);
    }
    // Off the mesh: the image corner.
    EXPECT_FALSE(picker.pick(0, 0));
    EXPECT_FALSE(picker.pick(kW - 1, kH - 1));
}

TEST(Pick, BarycentricsInterpolateTheTriangle)
{
    Scene scene = procedural("torus:300");
    Picker picker(scene, options());
    const Mesh& mesh = scene.meshes[0];
    const std::optional<PickHit> hit = picker.pick(40, 60);
    ASSERT_TRUE(hit);
    const glm::uvec3 t = mesh.triangles[hit->triangleId];
    const glm::vec3 b = hit->barycentric;
    const glm::vec3 p = b.x * mesh.positions[t.x] + b.y * mesh.positions[t.y] + b.z * mesh.positions[t.z];
    EXPECT_NEAR(glm::distance(p, hit->worldPosition), 0.0f, 1e-5f);
    const glm::vec3 n = glm::normalize(b.x * mesh.normals[t.x] + b.y * mesh.normals[t.y] + b.z * mesh.normals[t.z]);
    EXPECT_GT(glm::dot(n, hit->worldNormal), 0.99999f);
}

void expectSameHit(const std::optional<PickHit>& a, const std::optional<PickHit>& b, const std::string& where)
{
    ASSERT_EQ(a.has_value(), b.has_value()) << where;
    if (!a) return;
    EXPECT_EQ(a->objectId, b->objectId) << where;
    EXPECT_EQ(a->triangleId, b->triangleId) << where;
    EXPECT_NEAR(glm::distance(a->barycentric, b->barycentric), 0.0f, 1e-4f) << where;
    EXPECT_NEAR(glm::distance(a->worldPosition, b->worldPosition), 0.0f, 1e-4f) << where;
    EXPECT_NEAR(a->distance, b->distance, 1e-4f) << where;
}

TEST(Pick, PacketsAndRectanglesEqualSinglePicks)
{
    // Two objects, so instance ids are exercised too.
    Scene scene = procedural("sphere:2000");
    Mesh torus = makeTorus(300);
    torus.model = glm::translate(glm::mat4(1.0f), glm::vec3(0.6f, -0.3f, 0.5f)) * glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));
    scene.meshes.push_back(torus);
    const int w = 64, h = 48;
    Picker picker(scene, options(w, h));
    std::vector<glm::vec2> points;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) points.emplace_back(float(x), float(y));
    std::vector<std::optional<PickHit>> single;
    for (const glm::vec2& p : points) single.push_back(picker.pick(p.x, p.y));
    // Tally the objects from single picks inside a sub-rectangle.
    const int x0 = 5, y0 = 7, x1 = 59, y1 = 40; // odd sizes: partial packets on two sides
    std::map<std::uint32_t, std::uint64_t> expectedObjects;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            if (single[std::size_t(y * w + x)]) ++expectedObjects[single[std::size_t(y * w + x)]->objectId];
    ASSERT_EQ(expectedObjects.size(), 2u);

    for (int width : {1, 4, 8, 16}) {
        picker.setPacketWidth(width);
        // An odd-sized list: the last packet is partial.
        const std::span<const glm::vec2> list(points.data() + 3, points.size() - 3 - 2);
        const std::vector<std::optional<PickHit>> many = picker.pickMany(list);
        ASSERT_EQ(many.size(), list.size());
        for (std::size_t i = 0; i < many.size(); ++i)
            expectSameHit(many[i], single[i + 3], "packet " + std::to_string(width) + " point " + std::to_string(i + 3));
        const RectPick rect = picker.pickRect(x0, y0, x1, y1);
        ASSERT_EQ(rect.hits.size(), std::size_t((x1 - x0) * (y1 - y0)));
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x)
                expectSameHit(rect.hits[std::size_t((y - y0) * (x1 - x0) + (x - x0))], single[std::size_t(y * w + x)],
                              "rect, packet " + std::to_string(width) + " pixel " + std::to_string(x) + "," +
                                  std::to_string(y));
        ASSERT_EQ(rect.objects.size(), expectedObjects.size());
        std::size_t k = 0;
        for (const auto& [id, pixels] : expectedObjects) {
            EXPECT_EQ(rect.objects[k], id);
            EXPECT_EQ(rect.objectPixels[k], pixels);
            ++k;
        }
    }
}

TEST(Pick, SingleThreadEqualsManyThreads)
{
    const Scene scene = procedural("torus:300");
    Picker one(scene, options(kW, kH, 1)), two(scene, options(kW, kH, 2));
    const RectPick a = one.pickRect(0, 0, kW, kH), b = two.pickRect(0, 0, kW, kH);
    for (std::size_t i = 0; i < a.hits.size(); ++i) expectSameHit(a.hits[i], b.hits[i], "pixel " + std::to_string(i));
    EXPECT_EQ(a.objects, b.objects);
    EXPECT_EQ(a.objectPixels, b.objectPixels);
}

TEST(Pick, PacketWidthIsNativeAndChecked)
{
    Picker picker(procedural("sphere:200"), options());
    EXPECT_TRUE(picker.packetWidth() == 1 || picker.packetWidth() == 4 || picker.packetWidth() == 8 ||
                picker.packetWidth() == 16);
    EXPECT_THROW(picker.setPacketWidth(3), Error);
    EXPECT_THROW(picker.setPacketWidth(32), Error);
    EXPECT_NO_THROW(picker.setPacketWidth(1));
}

TEST(Pick, FollowsTransformChanges)
{
    Scene scene = procedural("sphere:200");
    // Fix the camera: the quick-look camera would follow the moved sphere.
    scene.camera = quickLookCamera(boundingSphere(scene));
    Picker picker(scene, options());
    EXPECT_EQ(picker.lastRebuildCount(), 1u);
    // The sphere spans the image height: pixels 20 .. 139 of row 60.
    ASSERT_TRUE(picker.pick(25, 60));
    EXPECT_FALSE(picker.pick(150, 60));

    scene.meshes[0].model = glm::translate(glm::mat4(1.0f), glm::vec3(0.8f, 0.0f, 0.0f));
    picker.update(scene);
    EXPECT_EQ(picker.lastRebuildCount(), 0u); // only the instance moved
    // 0.8 units right is about 44 pixels at the sphere's centre depth.
    EXPECT_FALSE(picker.pick(25, 60));
    const std::optional<PickHit> moved = picker.pick(150, 60);
    ASSERT_TRUE(moved);
    // On the moved sphere (up to its faceting, see above).
    EXPECT_NEAR(glm::distance(moved->worldPosition, glm::vec3(0.8f, 0.0f, 0.0f)), 1.0f, 0.04f);
    expectPicksMatchIdBuffer(picker, reference(scene));

    // Rotation and non-uniform scale: normals go through the inverse transpose.
    scene.meshes[0].model = glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0, 0, 1)) * glm::scale(glm::mat4(1.0f), glm::vec3(1.2f, 0.5f, 0.8f));
    picker.update(scene);
    EXPECT_EQ(picker.lastRebuildCount(), 0u);
    expectPicksMatchIdBuffer(picker, reference(scene));
}

TEST(Pick, RebuildsOnlyChangedMeshes)
{
    Scene scene = procedural("sphere:200");
    Mesh torus = makeTorus(300);
    torus.model = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 0.5f)) * glm::scale(glm::mat4(1.0f), glm::vec3(0.3f));
    scene.meshes.push_back(torus);
    scene.camera = quickLookCamera(boundingSphere(scene));
    Picker picker(scene, options());
    EXPECT_EQ(picker.lastRebuildCount(), 2u);
    picker.update(scene);
    EXPECT_EQ(picker.lastRebuildCount(), 0u);

    // An in-place edit of one mesh's vertices is seen and rebuilt.
    for (glm::vec3& p : scene.meshes[0].positions) p *= 0.5f;
    picker.update(scene);
    EXPECT_EQ(picker.lastRebuildCount(), 1u);
    expectPicksMatchIdBuffer(picker, reference(scene));

    // Removing a mesh: its object id is never returned again.
    scene.meshes.pop_back();
    picker.update(scene);
    EXPECT_EQ(picker.lastRebuildCount(), 0u);
    const RectPick rect = picker.pickRect(0, 0, kW, kH);
    EXPECT_EQ(rect.objects, std::vector<std::uint32_t>{0});
    expectPicksMatchIdBuffer(picker, reference(scene));

    // A mesh emptied and filled again.
    scene.meshes.push_back(torus);
    scene.meshes[0].triangles.clear();
    picker.update(scene);
    EXPECT_EQ(picker.lastRebuildCount(), 1u);
    EXPECT_EQ(picker.pickRect(0, 0, kW, kH).objects, std::vector<std::uint32_t>{1});
    expectPicksMatchIdBuffer(picker, reference(scene));
}

TEST(Pick, BadInputIsAnError)
{
    Picker picker(procedural("sphere:200"), options());
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    EXPECT_THROW(picker.pick(nan, 10), Error);
    EXPECT_THROW(picker.pick(10, inf), Error);
    EXPECT_THROW(picker.pick(-1, 10), Error);
    EXPECT_THROW(picker.pick(kW - 0.5f, 10), Error); // past the last pixel
    EXPECT_NO_THROW(picker.pick(-0.5f, -0.5f));      // the image's top-left corner
    const std::vector<glm::vec2> list = {{1, 1}, {nan, 2}};
    try {
        picker.pickMany(list);
        ADD_FAILURE() << "a NaN in a list was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("pick 1 of 2"), std::string::npos) << e.what();
    }
    EXPECT_THROW(picker.pickRect(0, 0, kW + 1, kH), Error);
    EXPECT_THROW(picker.pickRect(-1, 0, 10, 10), Error);
    EXPECT_THROW(picker.pickRect(10, 10, 10, 20), Error); // empty
    EXPECT_THROW(picker.pickRect(20, 10, 10, 20), Error); // reversed
    EXPECT_TRUE(picker.pickMany({}).empty());

    // Malformed scenes are rejected before Embree sees them, naming the problem.
    Scene bad = procedural("sphere:200");
    bad.meshes[0].triangles[5] = glm::uvec3(0, 1, 100000);
    try {
        Picker p(bad, options());
        ADD_FAILURE() << "an out-of-range index was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("triangle 5"), std::string::npos) << e.what();
    }
    // ... and an update with one keeps the previous state.
    EXPECT_THROW(picker.update(bad), Error);
    EXPECT_TRUE(picker.pick(kW / 2, kH / 2));
    EXPECT_THROW(Picker(procedural("sphere:200"), options(0, 10)), Error);
    EXPECT_THROW(Picker(procedural("sphere:200"), options(kW, kH, -3)), Error);
}

TEST(Pick, EmptySceneHitsNothing)
{
    Scene empty;
    Picker picker(empty, options());
    EXPECT_FALSE(picker.pick(kW / 2, kH / 2));
    const RectPick rect = picker.pickRect(0, 0, kW, kH);
    EXPECT_TRUE(rect.objects.empty());
    for (const auto& h : rect.hits) EXPECT_FALSE(h);
    // A mesh without triangles is empty too; then the scene fills up.
    Scene noTriangles = procedural("sphere:200");
    noTriangles.meshes[0].triangles.clear();
    picker.update(noTriangles);
    EXPECT_FALSE(picker.pick(kW / 2, kH / 2));
    picker.update(procedural("sphere:200"));
    EXPECT_TRUE(picker.pick(kW / 2, kH / 2));
}

TEST(Pick, EmbreeErrorsBecomeErrors)
{
    EmbreeDevice device;
    // An invalid geometry type: Embree reports RTC_ERROR_INVALID_ARGUMENT
    // through the callback; check() turns it into an Error naming it.
    RTCGeometry g = rtcNewGeometry(device.get(), RTCGeometryType(999));
    if (g) rtcReleaseGeometry(g);
    try {
        device.check("creating a geometry of type 999");
        ADD_FAILURE() << "no error reported";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("embree: creating a geometry of type 999: RTC_ERROR"), std::string::npos) << what;
    }
    EXPECT_NO_THROW(device.check("nothing")); // the error was cleared
}

std::string runCli(const std::string& args, int& status)
{
    const std::string command = std::string(PHONGRAST_CLI_PATH) + " " + args + " 2>/dev/null";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) throw Error("cannot run " + command);
    std::string out;
    char buffer[4096];
    std::size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
    status = pclose(pipe);
    return out;
}

TEST(PickCli, PrintsTheLibrarysPicksAsJson)
{
    int status = 0;
    const std::string out = runCli("pick sphere:200 --size 160x120 --at 80,60 --at 0,0 --at 70.5,55.25 --rect 60,40,100,80", status);
    ASSERT_EQ(status, 0) << out;
    const nlohmann::json j = nlohmann::json::parse(out);
    Picker picker(procedural("sphere:200"), options());
    ASSERT_EQ(j.at("picks").size(), 3u);
    const std::optional<PickHit> centre = picker.pick(80, 60);
    ASSERT_TRUE(centre);
    const nlohmann::json& hit = j.at("picks")[0].at("hit");
    EXPECT_EQ(hit.at("object").get<std::uint32_t>(), centre->objectId);
    EXPECT_EQ(hit.at("triangle").get<std::uint32_t>(), centre->triangleId);
    EXPECT_NEAR(hit.at("distance").get<float>(), centre->distance, 1e-4f);
    EXPECT_TRUE(j.at("picks")[1].at("hit").is_null());
    const std::optional<PickHit> frac = picker.pick(70.5f, 55.25f);
    ASSERT_TRUE(frac);
    EXPECT_EQ(j.at("picks")[2].at("hit").at("triangle").get<std::uint32_t>(), frac->triangleId);
    const RectPick rect = picker.pickRect(60, 40, 100, 80);
    const nlohmann::json& r = j.at("rect");
    ASSERT_EQ(r.at("objects").size(), rect.objects.size());
    EXPECT_EQ(r.at("objects")[0].at("object").get<std::uint32_t>(), rect.objects[0]);
    EXPECT_EQ(r.at("objects")[0].at("pixels").get<std::uint64_t>(), rect.objectPixels[0]);
}

// Each run of the command line costs about a second of process start-up here
// (its shared libraries), so only the three kinds of failure are run: a usage
// error (exit 2), bad input found by the picker and a scene that cannot load
// (exit 1).
TEST(PickCli, BadArgumentsFail)
{
    int status = 0;
    EXPECT_TRUE(runCli("pick sphere:200 --at 80", status).empty());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << status;
    runCli("pick sphere:200 --size 160x120 --rect 0,0,500,10", status);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << status;
    runCli("pick /nonexistent/scene.obj --at 1,1", status);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << status;
}

// PHONGRAST_ISA caps the picker as it caps the kernels: Embree's device is
// limited to that instruction set, and so is the default packet width.
TEST(Pick, TheIsaCapLimitsThePacketWidth)
{
    const char* old = std::getenv("PHONGRAST_ISA");
    const std::string saved = old ? old : "";
    const Scene scene = procedural("sphere:200");
    for (const auto& [cap, widest] : {std::pair{"sse4", 4}, std::pair{"avx2", 8}, std::pair{"scalar", 4}}) {
        setenv("PHONGRAST_ISA", cap, 1);
        const Picker picker(scene, options(32, 24));
        EXPECT_LE(picker.packetWidth(), widest) << cap;
        const std::optional<PickHit> hit = picker.pick(16.0f, 12.0f);
        EXPECT_TRUE(hit) << cap;
    }
    if (old) setenv("PHONGRAST_ISA", saved.c_str(), 1);
    else unsetenv("PHONGRAST_ISA");
}

} // namespace
} // namespace phongrast
