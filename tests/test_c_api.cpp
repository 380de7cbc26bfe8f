// The C API (phongrast/phongrast_c.h) against the C++ API it wraps: the same
// scene built or loaded through C renders the same bytes and picks the same
// hits as through C++, edits follow PreparedScene's, and every kind of
// misuse comes back as its code and a message naming what was wrong, never
// as an exception.
#include "phongrast/phongrast_c.h"

#include "phongrast/camera_fit.h"
#include "phongrast/load_scene.h"
#include "phongrast/pick.h"
#include "phongrast/prepared_scene.h"
#include "phongrast/procedural.h"
#include "phongrast/renderer.h"
#include "phongrast/target.h"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace phongrast {
namespace {

constexpr int kW = 96, kH = 72;

// The handles, freed at the end of a test whatever it asserted.
struct SceneDeleter {
    void operator()(phongrast_scene* s) const { phongrast_scene_destroy(s); }
};
struct RendererDeleter {
    void operator()(phongrast_renderer* r) const { phongrast_renderer_destroy(r); }
};
struct PickerDeleter {
    void operator()(phongrast_picker* p) const { phongrast_picker_destroy(p); }
};
using CScene = std::unique_ptr<phongrast_scene, SceneDeleter>;
using CRenderer = std::unique_ptr<phongrast_renderer, RendererDeleter>;
using CPicker = std::unique_ptr<phongrast_picker, PickerDeleter>;

// A call that must succeed; the failure shows the library's message.
#define EXPECT_C_OK(call) EXPECT_EQ((call), PHONGRAST_OK) << phongrast_last_error_message()
#define ASSERT_C_OK(call) ASSERT_EQ((call), PHONGRAST_OK) << phongrast_last_error_message()

// Success when the call fails with code and a message that starts with the
// function's name and contains every one of parts.
::testing::AssertionResult failsWith(phongrast_error got, phongrast_error code, const char* function,
                                     std::initializer_list<std::string> parts)
{
    if (got != code)
        return ::testing::AssertionFailure() << "returned " << phongrast_error_name(got) << ", not "
                                             << phongrast_error_name(code) << " (message \""
                                             << phongrast_last_error_message() << "\")";
    const std::string message = phongrast_last_error_message();
    if (message.rfind(std::string(function) + ": ", 0) != 0)
        return ::testing::AssertionFailure() << "message \"" << message << "\" does not start with " << function;
    for (const std::string& p : parts)
        if (message.find(p) == std::string::npos)
            return ::testing::AssertionFailure() << "message \"" << message << "\" lacks \"" << p << "\"";
    return ::testing::AssertionSuccess();
}

// A two-mesh scene with everything the C structs carry: a sphere with its own
// normals, a torus without (averaged normals, crease), Gouraud and flat
// shading, a model matrix, a material of its own, a look-at camera, point and
// directional lights in both spaces, a background.
Scene richScene()
{
    Scene scene;
    Mesh sphere = makeSphere(400);
    sphere.name = "sphere";
    sphere.model = glm::translate(glm::mat4(1.0f), glm::vec3(-0.6f, 0.1f, 0.0f)) *
                   glm::scale(glm::mat4(1.0f), glm::vec3(0.7f));
    sphere.material.kd = {0.8f, 0.3f, 0.2f};
    sphere.material.ks = {0.4f, 0.4f, 0.6f};
    sphere.material.n = 20.0f;
    scene.meshes.push_back(sphere);
    Mesh torus = makeTorus(600);
    torus.name = "torus";
    torus.normals.clear();
    torus.creaseDegrees = 30.0f;
    torus.shading = Shading::Gouraud;
    torus.model = glm::translate(glm::mat4(1.0f), glm::vec3(0.7f, -0.1f, -0.3f)) *
                  glm::rotate(glm::mat4(1.0f), 1.0f, glm::vec3(1.0f, 0.0f, 0.0f)) *
                  glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));
    torus.material.ke = {0.05f, 0.0f, 0.1f};
    scene.meshes.push_back(torus);
    Camera camera;
    camera.eye = {0.3f, 0.8f, 3.2f};
    camera.target = {0.0f, 0.0f, 0.0f};
    camera.fovyDegrees = 50.0f;
    camera.near = 0.5f;
    camera.far = 20.0f;
    scene.camera = camera;
    Lighting lighting;
    lighting.ambient = {0.2f, 0.2f, 0.25f};
    PointLight point;
    point.position = {2.0f, 2.0f, 3.0f};
    point.intensity = {0.9f, 0.8f, 0.7f};
    point.c1 = 1.0f;
    point.c2 = 0.05f;
    point.c3 = 0.01f;
    lighting.points.push_back(point);
    DirectionalLight directional;
    directional.towardsLight = {-1.0f, 0.5f, 1.0f};
    directional.intensity = {0.3f, 0.3f, 0.4f};
    directional.space = Space::Eye;
    lighting.directionals.push_back(directional);
    scene.lighting = lighting;
    scene.background = {0.05f, 0.1f, 0.15f};
    return scene;
}

// What a test hands the C functions for a mesh: the desc and the arrays it
// points into.
struct CMesh {
    std::vector<float> positions, normals, colors;
    std::vector<std::uint32_t> indices;
    phongrast_mesh_desc desc;
};

void copyVec3(float* out, const glm::vec3& v) { std::memcpy(out, glm::value_ptr(v), sizeof(float) * 3); }

CMesh toDesc(const Mesh& m)
{
    CMesh c;
    phongrast_mesh_desc_init(&c.desc);
    for (const glm::vec3& p : m.positions) c.positions.insert(c.positions.end(), {p.x, p.y, p.z});
    for (const glm::vec3& n : m.normals) c.normals.insert(c.normals.end(), {n.x, n.y, n.z});
    for (const glm::vec3& k : m.colors) c.colors.insert(c.colors.end(), {k.x, k.y, k.z});
    for (const glm::uvec3& t : m.triangles) c.indices.insert(c.indices.end(), {t.x, t.y, t.z});
    c.desc.name = m.name.c_str();
    c.desc.positions = c.positions.data();
    c.desc.normals = m.normals.empty() ? nullptr : c.normals.data();
    c.desc.colors = m.colors.empty() ? nullptr : c.colors.data();
    c.desc.vertex_count = m.positions.size();
    c.desc.indices = c.indices.data();
    c.desc.triangle_count = m.triangles.size();
    std::memcpy(c.desc.model, glm::value_ptr(m.model), sizeof c.desc.model);
    copyVec3(c.desc.material.ke, m.material.ke);
    copyVec3(c.desc.material.ka, m.material.ka);
    copyVec3(c.desc.material.kd, m.material.kd);
    copyVec3(c.desc.material.ks, m.material.ks);
    c.desc.material.n = m.material.n;
    c.desc.shading = static_cast<phongrast_shading>(m.shading);
    c.desc.crease_degrees = m.creaseDegrees;
    return c;
}

phongrast_camera toCCamera(const Camera& c)
{
    phongrast_camera out;
    phongrast_camera_init(&out);
    copyVec3(out.eye, c.eye);
    copyVec3(out.target, c.target);
    copyVec3(out.up, c.up);
    out.fovy_degrees = c.fovyDegrees;
    out.near_plane = c.near;
    out.far_plane = c.far;
    out.projection = static_cast<phongrast_projection>(c.projection);
    out.ortho_height = c.orthoHeight;
    if (c.matrices) {
        out.use_matrices = 1;
        std::memcpy(out.eye_from_world, glm::value_ptr(c.matrices->eyeFromWorld), sizeof out.eye_from_world);
        std::memcpy(out.clip_from_eye, glm::value_ptr(c.matrices->clipFromEye), sizeof out.clip_from_eye);
    }
    return out;
}

// The scene through the C functions only.
CScene toCScene(const Scene& scene)
{
    phongrast_scene* raw = nullptr;
    EXPECT_C_OK(phongrast_scene_create(&raw));
    CScene s(raw);
    for (const Mesh& m : scene.meshes) {
        const CMesh c = toDesc(m);
        EXPECT_C_OK(phongrast_scene_add_mesh(s.get(), &c.desc, nullptr));
    }
    if (scene.camera) {
        const phongrast_camera camera = toCCamera(*scene.camera);
        EXPECT_C_OK(phongrast_scene_set_camera(s.get(), &camera));
    }
    if (scene.lighting) {
        std::vector<phongrast_point_light> points;
        for (const PointLight& p : scene.lighting->points) {
            phongrast_point_light l;
            phongrast_point_light_init(&l);
            copyVec3(l.position, p.position);
            copyVec3(l.intensity, p.intensity);
            l.c1 = p.c1;
            l.c2 = p.c2;
            l.c3 = p.c3;
            l.space = static_cast<phongrast_space>(p.space);
            points.push_back(l);
        }
        std::vector<phongrast_directional_light> directionals;
        for (const DirectionalLight& d : scene.lighting->directionals) {
            phongrast_directional_light l;
            phongrast_directional_light_init(&l);
            copyVec3(l.towards_light, d.towardsLight);
            copyVec3(l.intensity, d.intensity);
            l.space = static_cast<phongrast_space>(d.space);
            directionals.push_back(l);
        }
        phongrast_lighting lighting;
        phongrast_lighting_init(&lighting);
        copyVec3(lighting.ambient, scene.lighting->ambient);
        lighting.points = points.data();
        lighting.point_count = points.size();
        lighting.directionals = directionals.data();
        lighting.directional_count = directionals.size();
        EXPECT_C_OK(phongrast_scene_set_lighting(s.get(), &lighting));
    }
    EXPECT_C_OK(phongrast_scene_set_background(s.get(), scene.background.r, scene.background.g, scene.background.b));
    return s;
}

phongrast_render_options cOptions(int w = kW, int h = kH)
{
    phongrast_render_options o;
    phongrast_render_options_init(&o);
    o.width = w;
    o.height = h;
    return o;
}

CRenderer cRenderer(const phongrast_render_options& o)
{
    phongrast_renderer* raw = nullptr;
    EXPECT_C_OK(phongrast_renderer_create(&o, &raw));
    return CRenderer(raw);
}

RenderOptions cppOptions(int w = kW, int h = kH)
{
    RenderOptions o;
    o.width = w;
    o.height = h;
    return o;
}

std::vector<std::uint32_t> renderC(phongrast_renderer* r, const phongrast_scene* s, int w = kW, int h = kH)
{
    std::vector<std::uint32_t> pixels(std::size_t(w) * std::size_t(h), 0xdeadbeef);
    phongrast_target target;
    EXPECT_C_OK(phongrast_color_target(pixels.data(), w, h, PHONGRAST_PIXEL_FORMAT_RGBA8, &target));
    EXPECT_C_OK(phongrast_renderer_render(r, s, &target, nullptr));
    return pixels;
}

std::vector<std::uint32_t> renderCpp(const PreparedScene& scene, const RenderOptions& o)
{
    std::vector<std::uint32_t> pixels(std::size_t(o.width) * std::size_t(o.height), 0xdeadbeef);
    Renderer renderer(o);
    renderer.render(scene, colorTarget(pixels.data(), o.width, o.height));
    return pixels;
}

// Pixels that differ from the background (0 when the image is all background,
// which would make a comparison meaningless).
std::size_t covered(const std::vector<std::uint32_t>& pixels)
{
    std::size_t n = 0;
    for (std::uint32_t p : pixels) n += p != pixels.front();
    return n;
}

// scene drawn through the C functions and through C++: the same bytes, of
// a frame that is not mostly background. Returns the C++ frame.
std::vector<std::uint32_t> expectSameBytesThroughC(const Scene& scene)
{
    const CScene c = toCScene(scene);
    const CRenderer renderer = cRenderer(cOptions());
    const std::vector<std::uint32_t> viaC = renderC(renderer.get(), c.get());
    const std::vector<std::uint32_t> viaCpp = renderCpp(PreparedScene(scene), cppOptions());
    EXPECT_GT(covered(viaCpp), std::size_t(kW * kH / 10));
    EXPECT_EQ(viaC, viaCpp);
    return viaCpp;
}

TEST(CApi, RendersTheSameBytesAsTheCppApi) { expectSameBytesThroughC(richScene()); }

// The quick-look camera through the C API (bounding sphere, camera, near and
// far planes) is the C++ one, so a C program that starts from it and moves
// the camera draws what the library itself would.
TEST(CApi, QuickLookCameraAndNearFarAreTheCppOnes)
{
    Scene scene = richScene();
    scene.camera.reset();
    const CScene c = toCScene(scene);
    const PreparedScene prepared(scene);
    float sphere[4];
    ASSERT_C_OK(phongrast_scene_bounding_sphere(c.get(), sphere));
    const glm::vec4 cppSphere = prepared.boundingSphere();
    for (int i = 0; i < 4; ++i) EXPECT_EQ(sphere[i], cppSphere[i]) << i;

    phongrast_camera quick;
    ASSERT_C_OK(phongrast_quick_look_camera(sphere, &quick));
    const phongrast_camera cppQuick = toCCamera(quickLookCamera(cppSphere));
    EXPECT_EQ(std::memcmp(&quick, &cppQuick, sizeof quick), 0);
    // Set explicitly, it draws the same bytes as no camera at all.
    const CRenderer renderer = cRenderer(cOptions());
    const std::vector<std::uint32_t> implicit = renderC(renderer.get(), c.get());
    ASSERT_C_OK(phongrast_scene_set_camera(c.get(), &quick));
    EXPECT_GT(covered(implicit), std::size_t(kW * kH / 10));
    EXPECT_EQ(renderC(renderer.get(), c.get()), implicit);

    // An eye moved off the axis gets the C++ rule's planes.
    phongrast_camera moved = quick;
    moved.eye[0] += 2.5f * sphere[3];
    moved.eye[1] -= 0.5f * sphere[3];
    ASSERT_C_OK(phongrast_camera_fit_near_far(&moved, sphere));
    Camera cppMoved = quickLookCamera(cppSphere);
    cppMoved.eye += glm::vec3(2.5f * cppSphere.w, -0.5f * cppSphere.w, 0.0f);
    fitNearFar(cppMoved, cppSphere);
    EXPECT_EQ(moved.near_plane, cppMoved.near);
    EXPECT_EQ(moved.far_plane, cppMoved.far);
    EXPECT_NE(moved.far_plane, quick.far_plane);
}

TEST(CApiErrors, ASphereMustBeFiniteWithAPositiveRadius)
{
    phongrast_camera camera;
    phongrast_camera_init(&camera);
    const phongrast_camera before = camera;
    const float bad[][4] = {{0, 0, 0, 0}, {0, 0, 0, -1}, {NAN, 0, 0, 1}, {0, INFINITY, 0, 1}, {0, 0, 0, NAN}};
    for (const auto& sphere : bad) {
        EXPECT_EQ(phongrast_quick_look_camera(sphere, &camera), PHONGRAST_ERROR_INVALID_ARGUMENT);
        EXPECT_NE(std::string(phongrast_last_error_message()).find("positive radius"), std::string::npos)
            << phongrast_last_error_message();
        EXPECT_EQ(phongrast_camera_fit_near_far(&camera, sphere), PHONGRAST_ERROR_INVALID_ARGUMENT);
        EXPECT_EQ(std::memcmp(&camera, &before, sizeof camera), 0);
    }
    const float unit[4] = {0, 0, 0, 1};
    EXPECT_EQ(phongrast_quick_look_camera(nullptr, &camera), PHONGRAST_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(phongrast_quick_look_camera(unit, nullptr), PHONGRAST_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(phongrast_camera_fit_near_far(nullptr, unit), PHONGRAST_ERROR_INVALID_ARGUMENT);
    float out[4];
    EXPECT_EQ(phongrast_scene_bounding_sphere(nullptr, out), PHONGRAST_ERROR_INVALID_ARGUMENT);
    // A scene without vertices: the unit sphere, as the C++ scene's.
    phongrast_scene* empty = nullptr;
    ASSERT_C_OK(phongrast_scene_create(&empty));
    EXPECT_EQ(phongrast_scene_bounding_sphere(empty, nullptr), PHONGRAST_ERROR_INVALID_ARGUMENT);
    ASSERT_C_OK(phongrast_scene_bounding_sphere(empty, out));
    EXPECT_EQ(glm::vec4(out[0], out[1], out[2], out[3]), glm::vec4(0, 0, 0, 1));
    phongrast_scene_destroy(empty);
}

// A mesh's vertex colours (phongrast_mesh_desc::colors) reach the renderer:
// the same bytes as C++, and not the image without them.
TEST(CApi, VertexColorsRenderAsInTheCppApi)
{
    Scene scene = richScene();
    for (Mesh& m : scene.meshes) {
        m.colors.resize(m.positions.size());
        for (std::size_t i = 0; i < m.colors.size(); ++i)
            m.colors[i] = {float(i % 7) / 6.0f, float(i % 5) / 4.0f, float(i % 3) / 2.0f};
    }
    EXPECT_NE(expectSameBytesThroughC(scene), renderCpp(PreparedScene(richScene()), cppOptions()));
}

TEST(CApi, EveryPlaneOfATargetAndTheStatsMatchTheCppApi)
{
    const Scene scene = richScene();
    const CScene c = toCScene(scene);
    const std::size_t n = std::size_t(kW) * kH;
    // Rows padded by 8 pixels, to check row_bytes reaches the C++ target.
    const std::size_t stride = kW + 8;
    std::vector<float> color(stride * 3 * kH), depth(stride * kH);
    std::vector<std::uint32_t> triangles(stride * kH), objects(stride * kH);
    phongrast_target target;
    phongrast_target_init(&target);
    target.color = {color.data(), stride * 12, color.size() * sizeof(float)};
    target.color_format = PHONGRAST_PIXEL_FORMAT_RGB_FLOAT;
    target.depth = {depth.data(), stride * 4, depth.size() * sizeof(float)};
    target.triangle_ids = {triangles.data(), stride * 4, triangles.size() * 4};
    target.object_ids = {objects.data(), stride * 4, objects.size() * 4};
    phongrast_render_options o = cOptions();
    o.threads = 2;
    o.tile_width = 32;
    o.tile_height = 16;
    const CRenderer renderer = cRenderer(o);
    phongrast_frame_stats stats;
    ASSERT_C_OK(phongrast_renderer_render(renderer.get(), c.get(), &target, &stats));

    RenderOptions cpp = cppOptions();
    cpp.threads = 2;
    cpp.tileWidth = 32;
    cpp.tileHeight = 16;
    Renderer cppRenderer(cpp);
    Framebuffer fb;
    FrameStats cppStats;
    cppRenderer.render(PreparedScene(scene), fb, &cppStats);
    std::size_t objectPixels[2] = {0, 0};
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const std::size_t i = std::size_t(y) * stride + std::size_t(x), j = fb.index(x, y);
            ASSERT_EQ(triangles[i], fb.triangleId[j]) << "pixel " << x << ", " << y;
            ASSERT_EQ(objects[i], fb.objectId[j]) << "pixel " << x << ", " << y;
            ASSERT_EQ(depth[i], fb.depth[j]) << "pixel " << x << ", " << y;
            for (int k = 0; k < 3; ++k) ASSERT_EQ(color[3 * i + k], fb.color[3 * j + k]) << "pixel " << x << ", " << y;
            if (objects[i] > 0) ++objectPixels[objects[i] - 1];
        }
    EXPECT_GT(objectPixels[0], n / 20) << "the sphere is in view";
    EXPECT_GT(objectPixels[1], n / 50) << "the torus is in view";
    EXPECT_EQ(stats.triangles_in, cppStats.trianglesIn);
    EXPECT_EQ(stats.triangles_culled, cppStats.trianglesCulled);
    EXPECT_EQ(stats.triangles_rasterized, cppStats.trianglesRasterized);
    EXPECT_EQ(stats.pixels_shaded, cppStats.pixelsShaded);
    EXPECT_EQ(stats.threads, 2);
    EXPECT_EQ(stats.tile_width, 32);
    EXPECT_EQ(stats.tile_height, 16);
    EXPECT_STREQ(phongrast_isa_name(stats.isa), cppStats.isa.c_str());
    phongrast_isa isa;
    ASSERT_C_OK(phongrast_renderer_isa(renderer.get(), &isa));
    EXPECT_EQ(int(isa), int(cppRenderer.isa()));
    int threads = 0;
    ASSERT_C_OK(phongrast_renderer_threads(renderer.get(), &threads));
    EXPECT_EQ(threads, 2);
}

TEST(CApi, LoadedSceneAndEveryOptionMatchTheCppApi)
{
    phongrast_scene* raw = nullptr;
    ASSERT_C_OK(phongrast_scene_load("torus:2000", kW, kH, &raw));
    const CScene c(raw);
    const PreparedScene cpp(loadScene("torus:2000", kW, kH));
    std::size_t count = 0;
    ASSERT_C_OK(phongrast_scene_mesh_count(c.get(), &count));
    ASSERT_EQ(count, cpp.meshCount());
    // A loaded mesh has its handle from the start: the same one every time.
    phongrast_mesh* first = nullptr;
    phongrast_mesh* again = nullptr;
    ASSERT_C_OK(phongrast_scene_get_mesh(c.get(), 0, &first));
    ASSERT_C_OK(phongrast_scene_get_mesh(c.get(), 0, &again));
    EXPECT_EQ(first, again);
    std::size_t vertices = 0;
    ASSERT_C_OK(phongrast_mesh_vertex_count(first, &vertices));
    EXPECT_EQ(vertices, cpp.mesh(cpp.meshId(0)).positions.size());

    phongrast_render_options o = cOptions();
    o.override_shading = 1;
    o.shading = PHONGRAST_SHADING_FLAT;
    o.cull = PHONGRAST_CULL_BACK;
    o.interpolation = PHONGRAST_INTERPOLATION_LINEAR;
    o.isa = PHONGRAST_ISA_SCALAR;
    o.threads = 1;
    RenderOptions cppO = cppOptions();
    cppO.shading = Shading::Flat;
    cppO.cull = Cull::Back;
    cppO.interpolation = Interpolation::Linear;
    cppO.isa = Isa::Scalar;
    cppO.threads = 1;
    const CRenderer renderer = cRenderer(o);
    const std::vector<std::uint32_t> viaCpp = renderCpp(cpp, cppO);
    EXPECT_GT(covered(viaCpp), std::size_t(kW * kH / 10));
    EXPECT_EQ(renderC(renderer.get(), c.get()), viaCpp);

    // set_options: front culling in Gouraud at another size.
    o.width = 64;
    o.height = 80;
    o.shading = PHONGRAST_SHADING_GOURAUD;
    o.cull = PHONGRAST_CULL_FRONT;
    cppO.width = 64;
    cppO.height = 80;
    cppO.shading = Shading::Gouraud;
    cppO.cull = Cull::Front;
    ASSERT_C_OK(phongrast_renderer_set_options(renderer.get(), &o));
    EXPECT_EQ(renderC(renderer.get(), c.get(), 64, 80), renderCpp(cpp, cppO));
}

TEST(CApi, EditsMatchThePreparedScenesEdits)
{
    Scene scene = richScene();
    const CScene c = toCScene(scene);
    PreparedScene cpp(scene);
    const CRenderer renderer = cRenderer(cOptions());
    const auto same = [&](const char* step) {
        const std::vector<std::uint32_t> viaCpp = renderCpp(cpp, cppOptions());
        EXPECT_GT(covered(viaCpp), std::size_t(kW * kH / 20)) << step;
        EXPECT_EQ(renderC(renderer.get(), c.get()), viaCpp) << step;
    };
    phongrast_mesh* sphere = nullptr;
    phongrast_mesh* torus = nullptr;
    ASSERT_C_OK(phongrast_scene_get_mesh(c.get(), 0, &sphere));
    ASSERT_C_OK(phongrast_scene_get_mesh(c.get(), 1, &torus));
    phongrast_mesh* again = nullptr;
    ASSERT_C_OK(phongrast_scene_get_mesh(c.get(), 1, &again));
    EXPECT_EQ(again, torus) << "one handle per mesh";
    std::size_t vertices = 0, triangles = 0, index = 9;
    ASSERT_C_OK(phongrast_mesh_vertex_count(torus, &vertices));
    ASSERT_C_OK(phongrast_mesh_triangle_count(torus, &triangles));
    ASSERT_C_OK(phongrast_mesh_index(torus, &index));
    EXPECT_EQ(vertices, scene.meshes[1].positions.size());
    EXPECT_EQ(triangles, scene.meshes[1].triangles.size());
    EXPECT_EQ(index, 1u);
    const MeshId cppSphere = cpp.meshId(0), cppTorus = cpp.meshId(1);

    const glm::mat4 model = glm::translate(glm::mat4(1.0f), glm::vec3(0.2f, 0.3f, 0.1f)) *
                            glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0.0f, 1.0f, 0.0f));
    ASSERT_C_OK(phongrast_mesh_set_model(torus, glm::value_ptr(model)));
    cpp.setModel(cppTorus, model);
    same("set_model");

    phongrast_material material;
    phongrast_material_init(&material);
    material.kd[1] = 0.9f;
    material.n = 64.0f;
    ASSERT_C_OK(phongrast_mesh_set_material(sphere, &material));
    Material m;
    m.kd.g = 0.9f;
    m.n = 64.0f;
    cpp.setMaterial(cppSphere, m);
    same("set_material");

    ASSERT_C_OK(phongrast_mesh_set_shading(sphere, PHONGRAST_SHADING_FLAT));
    cpp.setShading(cppSphere, Shading::Flat);
    ASSERT_C_OK(phongrast_mesh_set_crease(torus, 90.0f));
    cpp.setCrease(cppTorus, 90.0f);
    same("set_shading, set_crease");

    // Squash the first 50 vertices of the torus (it has averaged normals) and
    // turn the first 30 normals of the sphere (it has its own).
    std::vector<glm::vec3> moved(scene.meshes[1].positions.begin(), scene.meshes[1].positions.begin() + 50);
    for (glm::vec3& p : moved) p *= 0.8f;
    ASSERT_C_OK(phongrast_mesh_set_positions(torus, 10, moved.size(), glm::value_ptr(moved[0])));
    cpp.setPositions(cppTorus, 10, moved);
    std::vector<glm::vec3> turned(30, glm::normalize(glm::vec3(0.3f, 1.0f, 0.2f)));
    ASSERT_C_OK(phongrast_mesh_set_normals(sphere, 5, turned.size(), glm::value_ptr(turned[0])));
    cpp.setNormals(cppSphere, 5, turned);
    same("set_positions, set_normals");

    Camera ortho;
    ortho.eye = {0.0f, 0.5f, 4.0f};
    ortho.projection = Projection::Orthographic;
    ortho.orthoHeight = 3.0f;
    phongrast_camera cOrtho = toCCamera(ortho);
    ASSERT_C_OK(phongrast_scene_set_camera(c.get(), &cOrtho));
    cpp.setCamera(ortho);
    same("orthographic camera");

    Camera matrices;
    matrices.matrices = CameraMatrices{glm::lookAt(glm::vec3(1.0f, 1.0f, 3.0f), glm::vec3(0.0f), glm::vec3(0, 1, 0)),
                                       glm::perspectiveRH_ZO(0.9f, float(kW) / kH, 0.3f, 30.0f)};
    phongrast_camera cMatrices = toCCamera(matrices);
    ASSERT_C_OK(phongrast_scene_set_camera(c.get(), &cMatrices));
    cpp.setCamera(matrices);
    same("camera matrices");

    ASSERT_C_OK(phongrast_scene_set_camera(c.get(), nullptr));
    ASSERT_C_OK(phongrast_scene_set_lighting(c.get(), nullptr));
    cpp.setCamera(std::nullopt);
    cpp.setLighting(std::nullopt);
    same("quick-look camera and lights");

    const float sphereOverride[4] = {0.3f, 0.0f, 0.0f, 2.5f};
    ASSERT_C_OK(phongrast_scene_set_quick_look_sphere(c.get(), sphereOverride));
    cpp.setQuickLookSphere(glm::vec4(0.3f, 0.0f, 0.0f, 2.5f));
    same("quick-look sphere");
    ASSERT_C_OK(phongrast_scene_set_quick_look_sphere(c.get(), nullptr));
    cpp.setQuickLookSphere(std::nullopt);
    same("the vertices' sphere again");

    ASSERT_C_OK(phongrast_scene_remove_mesh(c.get(), sphere));
    cpp.removeMesh(cppSphere);
    ASSERT_C_OK(phongrast_mesh_index(torus, &index));
    EXPECT_EQ(index, 0u) << "the torus moved up when the sphere went";
    std::size_t count = 9;
    ASSERT_C_OK(phongrast_scene_mesh_count(c.get(), &count));
    EXPECT_EQ(count, 1u);
    same("remove_mesh");
}

TEST(CApi, MeshDescDefaultsAreTheCppDefaults)
{
    phongrast_mesh_desc desc;
    std::memset(&desc, 0xff, sizeof desc);
    phongrast_mesh_desc_init(&desc);
    const Mesh m;
    EXPECT_EQ(desc.name, nullptr);
    EXPECT_EQ(desc.positions, nullptr);
    EXPECT_EQ(desc.normals, nullptr);
    EXPECT_EQ(desc.colors, nullptr);
    EXPECT_EQ(desc.indices, nullptr);
    EXPECT_EQ(desc.vertex_count, 0u);
    EXPECT_EQ(desc.triangle_count, 0u);
    EXPECT_EQ(std::memcmp(desc.model, glm::value_ptr(m.model), sizeof desc.model), 0);
    EXPECT_EQ(desc.material.ka[0], m.material.ka.r);
    EXPECT_EQ(desc.material.kd[2], m.material.kd.b);
    EXPECT_EQ(desc.material.ks[1], m.material.ks.g);
    EXPECT_EQ(desc.material.ke[0], 0.0f);
    EXPECT_EQ(desc.material.n, m.material.n);
    EXPECT_EQ(desc.shading, PHONGRAST_SHADING_PHONG);
    EXPECT_EQ(desc.crease_degrees, m.creaseDegrees);

    phongrast_render_options o;
    phongrast_render_options_init(&o);
    const RenderOptions r;
    EXPECT_EQ(o.width, r.width);
    EXPECT_EQ(o.height, r.height);
    EXPECT_EQ(o.override_shading, 0);
    EXPECT_EQ(o.tile_width, r.tileWidth);
    EXPECT_EQ(o.tile_height, r.tileHeight);
    EXPECT_EQ(o.tile_width, 0); // chosen per frame
    EXPECT_EQ(o.isa, PHONGRAST_ISA_AUTO);
    EXPECT_EQ(o.threads, 0);

    phongrast_camera camera;
    phongrast_camera_init(&camera);
    EXPECT_EQ(camera.eye[2], Camera().eye.z);
    EXPECT_EQ(camera.near_plane, Camera().near);
    EXPECT_EQ(camera.use_matrices, 0);
}

// An empty scene with one triangle mesh added, the handle out.
CScene oneTriangle(phongrast_mesh** mesh)
{
    phongrast_scene* raw = nullptr;
    EXPECT_C_OK(phongrast_scene_create(&raw));
    CScene s(raw);
    const float positions[] = {-1, -1, 0, 1, -1, 0, 0, 1, 0};
    const std::uint32_t indices[] = {0, 1, 2};
    phongrast_mesh_desc desc;
    phongrast_mesh_desc_init(&desc);
    desc.name = "tri";
    desc.positions = positions;
    desc.vertex_count = 3;
    desc.indices = indices;
    desc.triangle_count = 1;
    EXPECT_C_OK(phongrast_scene_add_mesh(s.get(), &desc, mesh));
    return s;
}

TEST(CApiErrors, NullHandlesAndPointersAreInvalidArguments)
{
    phongrast_mesh* mesh = nullptr;
    const CScene s = oneTriangle(&mesh);
    const phongrast_render_options o = cOptions();
    const CRenderer r = cRenderer(o);
    phongrast_target target;
    phongrast_target_init(&target);
    const float v[16] = {};
    std::size_t n;
    phongrast_mesh_desc desc;
    phongrast_mesh_desc_init(&desc);
    phongrast_scene* sceneOut = reinterpret_cast<phongrast_scene*>(&n); // to see that a failed create clears it
    const auto invalid = [](phongrast_error e) { return e == PHONGRAST_ERROR_INVALID_ARGUMENT; };

    EXPECT_TRUE(failsWith(phongrast_scene_create(nullptr), PHONGRAST_ERROR_INVALID_ARGUMENT, "phongrast_scene_create",
                          {"out is NULL"}));
    EXPECT_TRUE(failsWith(phongrast_scene_load(nullptr, 8, 8, &sceneOut), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_scene_load", {"scene is NULL"}));
    EXPECT_EQ(sceneOut, nullptr);
    EXPECT_TRUE(failsWith(phongrast_scene_add_mesh(nullptr, &desc, nullptr), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_scene_add_mesh", {"scene is NULL"}));
    EXPECT_TRUE(failsWith(phongrast_scene_set_quick_look_sphere(nullptr, v), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_scene_set_quick_look_sphere", {"scene is NULL"}));
    EXPECT_TRUE(failsWith(phongrast_scene_add_mesh(s.get(), nullptr, nullptr), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_scene_add_mesh", {"desc is NULL"}));
    EXPECT_TRUE(failsWith(phongrast_scene_remove_mesh(s.get(), nullptr), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_scene_remove_mesh", {"mesh is NULL"}));
    EXPECT_TRUE(failsWith(phongrast_scene_mesh_count(s.get(), nullptr), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_scene_mesh_count", {"out is NULL"}));
    EXPECT_TRUE(failsWith(phongrast_mesh_set_model(mesh, nullptr), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_mesh_set_model", {"model is NULL"}));
    EXPECT_TRUE(failsWith(phongrast_mesh_set_model(nullptr, v), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_mesh_set_model", {"mesh is NULL"}));
    EXPECT_TRUE(failsWith(phongrast_mesh_set_material(mesh, nullptr), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_mesh_set_material", {"material is NULL"}));
    EXPECT_TRUE(failsWith(phongrast_mesh_set_positions(mesh, 0, 1, nullptr), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_mesh_set_positions", {"xyz is NULL for 1"}));
    EXPECT_TRUE(failsWith(phongrast_scene_set_background(nullptr, 0, 0, 0), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_scene_set_background", {"scene is NULL"}));
    EXPECT_TRUE(failsWith(phongrast_renderer_render(r.get(), nullptr, &target, nullptr),
                          PHONGRAST_ERROR_INVALID_ARGUMENT, "phongrast_renderer_render", {"scene is NULL"}));
    EXPECT_TRUE(failsWith(phongrast_renderer_render(r.get(), s.get(), nullptr, nullptr),
                          PHONGRAST_ERROR_INVALID_ARGUMENT, "phongrast_renderer_render", {"target is NULL"}));
    EXPECT_TRUE(failsWith(phongrast_renderer_render(nullptr, s.get(), &target, nullptr),
                          PHONGRAST_ERROR_INVALID_ARGUMENT, "phongrast_renderer_render", {"renderer is NULL"}));
    phongrast_renderer* rendererOut = reinterpret_cast<phongrast_renderer*>(&n);
    EXPECT_TRUE(failsWith(phongrast_renderer_create(nullptr, &rendererOut), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_renderer_create", {"options is NULL"}));
    EXPECT_EQ(rendererOut, nullptr);
    EXPECT_TRUE(failsWith(phongrast_color_target(nullptr, 4, 4, PHONGRAST_PIXEL_FORMAT_RGBA8, &target),
                          PHONGRAST_ERROR_INVALID_ARGUMENT, "phongrast_color_target", {"pixels is NULL"}));
    phongrast_picker* pickerOut = reinterpret_cast<phongrast_picker*>(&n);
    EXPECT_TRUE(failsWith(phongrast_picker_create(nullptr, 8, 8, 0, &pickerOut), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_picker_create", {"scene is NULL"}));
    EXPECT_EQ(pickerOut, nullptr);
    int isHit;
    phongrast_pick_hit hit;
    EXPECT_TRUE(failsWith(phongrast_picker_pick(nullptr, 0, 0, &hit, &isHit), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_picker_pick", {"picker is NULL"}));
    EXPECT_TRUE(invalid(phongrast_mesh_index(nullptr, &n)));
    EXPECT_TRUE(invalid(phongrast_mesh_vertex_count(mesh, nullptr)));
    EXPECT_TRUE(invalid(phongrast_mesh_triangle_count(nullptr, &n)));
    EXPECT_TRUE(invalid(phongrast_mesh_set_shading(nullptr, PHONGRAST_SHADING_FLAT)));
    EXPECT_TRUE(invalid(phongrast_mesh_set_crease(nullptr, 10.0f)));
    EXPECT_TRUE(invalid(phongrast_mesh_set_normals(mesh, 0, 1, nullptr)));
    EXPECT_TRUE(invalid(phongrast_scene_get_mesh(nullptr, 0, &mesh)));
    EXPECT_TRUE(invalid(phongrast_scene_get_mesh(s.get(), 0, nullptr)));
    EXPECT_TRUE(invalid(phongrast_scene_set_camera(nullptr, nullptr)));
    EXPECT_TRUE(invalid(phongrast_scene_set_lighting(nullptr, nullptr)));
    EXPECT_TRUE(invalid(phongrast_renderer_set_options(r.get(), nullptr)));
    EXPECT_TRUE(invalid(phongrast_renderer_set_options(nullptr, &o)));
    EXPECT_TRUE(invalid(phongrast_renderer_isa(r.get(), nullptr)));
    EXPECT_TRUE(invalid(phongrast_renderer_threads(nullptr, nullptr)));
    EXPECT_TRUE(invalid(phongrast_picker_update(nullptr, s.get())));
    EXPECT_TRUE(invalid(phongrast_picker_pick_many(nullptr, nullptr, 0, nullptr, nullptr)));
    EXPECT_TRUE(invalid(phongrast_color_target(&n, 1, 1, PHONGRAST_PIXEL_FORMAT_RGBA8, nullptr)));
    // The destroy functions take NULL, as free() does.
    phongrast_scene_destroy(nullptr);
    phongrast_renderer_destroy(nullptr);
    phongrast_picker_destroy(nullptr);
    phongrast_mesh_desc_init(nullptr);
    phongrast_render_options_init(nullptr);
}

TEST(CApiErrors, EnumValuesOutsideTheirTypeAreInvalidArguments)
{
    phongrast_mesh* mesh = nullptr;
    const CScene s = oneTriangle(&mesh);
    const float positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const std::uint32_t indices[] = {0, 1, 2};
    phongrast_mesh_desc desc;
    phongrast_mesh_desc_init(&desc);
    desc.positions = positions;
    desc.vertex_count = 3;
    desc.indices = indices;
    desc.triangle_count = 1;
    desc.shading = static_cast<phongrast_shading>(7);
    EXPECT_TRUE(failsWith(phongrast_scene_add_mesh(s.get(), &desc, nullptr), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_scene_add_mesh", {"desc->shading 7 is not a phongrast_shading"}));
    EXPECT_TRUE(failsWith(phongrast_mesh_set_shading(mesh, static_cast<phongrast_shading>(-1)),
                          PHONGRAST_ERROR_INVALID_ARGUMENT, "phongrast_mesh_set_shading",
                          {"shading -1 is not a phongrast_shading"}));

    const auto optionsFail = [&](phongrast_render_options o, const char* field) {
        phongrast_renderer* r = nullptr;
        EXPECT_TRUE(failsWith(phongrast_renderer_create(&o, &r), PHONGRAST_ERROR_INVALID_ARGUMENT,
                              "phongrast_renderer_create", {field}));
        EXPECT_EQ(r, nullptr);
    };
    phongrast_render_options o = cOptions();
    o.cull = static_cast<phongrast_cull>(3);
    optionsFail(o, "options->cull 3 is not a phongrast_cull");
    o = cOptions();
    o.interpolation = static_cast<phongrast_interpolation>(2);
    optionsFail(o, "options->interpolation 2 is not a phongrast_interpolation");
    o = cOptions();
    o.isa = static_cast<phongrast_isa>(5);
    optionsFail(o, "options->isa 5 is not a phongrast_isa");
    o = cOptions();
    o.override_shading = 1;
    o.shading = static_cast<phongrast_shading>(3);
    optionsFail(o, "options->shading 3 is not a phongrast_shading");
    o.override_shading = 0; // an unused shading is not looked at
    phongrast_renderer* unused = nullptr;
    EXPECT_C_OK(phongrast_renderer_create(&o, &unused));
    phongrast_renderer_destroy(unused);

    const CRenderer r = cRenderer(cOptions(8, 8));
    std::vector<std::uint32_t> pixels(64);
    phongrast_target target;
    ASSERT_C_OK(phongrast_color_target(pixels.data(), 8, 8, PHONGRAST_PIXEL_FORMAT_RGBA8, &target));
    target.color_format = static_cast<phongrast_pixel_format>(5);
    EXPECT_TRUE(failsWith(phongrast_renderer_render(r.get(), s.get(), &target, nullptr),
                          PHONGRAST_ERROR_INVALID_ARGUMENT, "phongrast_renderer_render",
                          {"target->color_format 5 is not a phongrast_pixel_format"}));
    EXPECT_TRUE(failsWith(phongrast_color_target(pixels.data(), 8, 8, static_cast<phongrast_pixel_format>(9), &target),
                          PHONGRAST_ERROR_INVALID_ARGUMENT, "phongrast_color_target", {"format 9"}));

    phongrast_camera camera;
    phongrast_camera_init(&camera);
    camera.projection = static_cast<phongrast_projection>(2);
    EXPECT_TRUE(failsWith(phongrast_scene_set_camera(s.get(), &camera), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_scene_set_camera", {"camera->projection 2 is not a phongrast_projection"}));
    phongrast_directional_light lights[2];
    phongrast_directional_light_init(&lights[0]);
    phongrast_directional_light_init(&lights[1]);
    lights[1].space = static_cast<phongrast_space>(2);
    phongrast_lighting lighting;
    phongrast_lighting_init(&lighting);
    lighting.directionals = lights;
    lighting.directional_count = 2;
    EXPECT_TRUE(failsWith(phongrast_scene_set_lighting(s.get(), &lighting), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_scene_set_lighting", {"lighting->directionals[1].space 2 is not a phongrast_space"}));

    EXPECT_EQ(phongrast_isa_name(static_cast<phongrast_isa>(9)), nullptr);
    EXPECT_STREQ(phongrast_isa_name(PHONGRAST_ISA_AVX2), "avx2");
    EXPECT_STREQ(phongrast_error_name(static_cast<phongrast_error>(42)), "(not a phongrast_error)");
    EXPECT_STREQ(phongrast_error_name(PHONGRAST_ERROR_OUT_OF_MEMORY), "PHONGRAST_ERROR_OUT_OF_MEMORY");
}

TEST(CApiErrors, ATooSmallTargetNamesThePlane)
{
    phongrast_mesh* mesh = nullptr;
    const CScene s = oneTriangle(&mesh);
    const CRenderer r = cRenderer(cOptions(16, 8));
    std::vector<std::uint32_t> pixels(16 * 8, 0x12345678);
    phongrast_target target;
    ASSERT_C_OK(phongrast_color_target(pixels.data(), 16, 7, PHONGRAST_PIXEL_FORMAT_RGBA8, &target));
    EXPECT_TRUE(failsWith(phongrast_renderer_render(r.get(), s.get(), &target, nullptr), PHONGRAST_ERROR_INVALID_INPUT,
                          "phongrast_renderer_render", {"color plane", "sizeBytes 448", "16x8"}));
    for (std::uint32_t p : pixels) ASSERT_EQ(p, 0x12345678u) << "nothing is written";

    ASSERT_C_OK(phongrast_color_target(pixels.data(), 16, 8, PHONGRAST_PIXEL_FORMAT_RGBA8, &target));
    std::vector<float> depth(16 * 8);
    target.depth = {depth.data(), 15 * sizeof(float), depth.size() * sizeof(float)};
    EXPECT_TRUE(failsWith(phongrast_renderer_render(r.get(), s.get(), &target, nullptr), PHONGRAST_ERROR_INVALID_INPUT,
                          "phongrast_renderer_render", {"depth plane", "rowBytes 60"}));
    target.depth.row_bytes = 16 * sizeof(float);
    EXPECT_C_OK(phongrast_renderer_render(r.get(), s.get(), &target, nullptr)) << "the renderer stays usable";

    EXPECT_TRUE(failsWith(phongrast_color_target(pixels.data(), 0, 8, PHONGRAST_PIXEL_FORMAT_RGBA8, &target),
                          PHONGRAST_ERROR_INVALID_INPUT, "phongrast_color_target", {"0x8", "empty"}));
    EXPECT_TRUE(failsWith(phongrast_color_target(pixels.data(), std::numeric_limits<int>::max(),
                                                 std::numeric_limits<int>::max(), PHONGRAST_PIXEL_FORMAT_RGB_FLOAT,
                                                 &target),
                          PHONGRAST_ERROR_INVALID_INPUT, "phongrast_color_target", {"more bytes than memory"}));
}

TEST(CApiErrors, MalformedMeshesAreInvalidInputAndChangeNothing)
{
    phongrast_mesh* mesh = nullptr;
    const CScene s = oneTriangle(&mesh);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    float positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::uint32_t indices[] = {0, 1, 2};
    phongrast_mesh_desc desc;
    phongrast_mesh_desc_init(&desc);
    desc.name = "wing";
    desc.positions = positions;
    desc.vertex_count = 3;
    desc.indices = indices;
    desc.triangle_count = 1;

    positions[4] = nan;
    phongrast_mesh* added = reinterpret_cast<phongrast_mesh*>(&desc);
    EXPECT_TRUE(failsWith(phongrast_scene_add_mesh(s.get(), &desc, &added), PHONGRAST_ERROR_INVALID_INPUT,
                          "phongrast_scene_add_mesh", {"wing", "position 1 is not finite"}));
    EXPECT_EQ(added, reinterpret_cast<phongrast_mesh*>(&desc)) << "out is left alone on failure";
    positions[4] = 0;
    indices[2] = 3;
    EXPECT_TRUE(failsWith(phongrast_scene_add_mesh(s.get(), &desc, nullptr), PHONGRAST_ERROR_INVALID_INPUT,
                          "phongrast_scene_add_mesh", {"wing", "triangle 0 uses vertex 3"}));
    indices[2] = 2;
    desc.positions = nullptr;
    EXPECT_TRUE(failsWith(phongrast_scene_add_mesh(s.get(), &desc, nullptr), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_scene_add_mesh", {"desc->positions is NULL for 3"}));
    desc.positions = positions;
    desc.vertex_count = std::numeric_limits<std::size_t>::max() / 4; // 3 * that many floats overflow
    EXPECT_TRUE(failsWith(phongrast_scene_add_mesh(s.get(), &desc, nullptr), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_scene_add_mesh", {"desc->positions", "more than memory can hold"}));
    desc.vertex_count = 3;
    desc.triangle_count = std::numeric_limits<std::size_t>::max() / 3 + 1;
    EXPECT_TRUE(failsWith(phongrast_scene_add_mesh(s.get(), &desc, nullptr), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_scene_add_mesh", {"desc->indices", "more than memory can hold"}));
    std::size_t count = 0;
    ASSERT_C_OK(phongrast_scene_mesh_count(s.get(), &count));
    EXPECT_EQ(count, 1u) << "no failed add left a mesh behind";

    const float bad[] = {0, nan, 0};
    EXPECT_TRUE(failsWith(phongrast_mesh_set_positions(mesh, 2, 1, bad), PHONGRAST_ERROR_INVALID_INPUT,
                          "phongrast_mesh_set_positions", {"tri", "position 2 is not finite"}));
    EXPECT_TRUE(failsWith(phongrast_mesh_set_positions(mesh, 3, 1, positions), PHONGRAST_ERROR_INVALID_INPUT,
                          "phongrast_mesh_set_positions", {"positions 3 .. 4", "mesh's 3"}));
    EXPECT_TRUE(failsWith(phongrast_mesh_set_normals(mesh, 0, 1, positions), PHONGRAST_ERROR_INVALID_INPUT,
                          "phongrast_mesh_set_normals", {"no normals of its own"}));
    EXPECT_TRUE(failsWith(phongrast_mesh_set_crease(mesh, 200.0f), PHONGRAST_ERROR_INVALID_INPUT,
                          "phongrast_mesh_set_crease", {"crease angle"}));
    const float singular[16] = {};
    EXPECT_TRUE(failsWith(phongrast_mesh_set_model(mesh, singular), PHONGRAST_ERROR_INVALID_INPUT,
                          "phongrast_mesh_set_model", {"model matrix is singular"}));
    phongrast_material material;
    phongrast_material_init(&material);
    material.n = 0.5f;
    EXPECT_TRUE(failsWith(phongrast_mesh_set_material(mesh, &material), PHONGRAST_ERROR_INVALID_INPUT,
                          "phongrast_mesh_set_material", {"exponent n"}));
    EXPECT_TRUE(failsWith(phongrast_scene_set_background(s.get(), nan, 0.0f, 0.0f), PHONGRAST_ERROR_INVALID_INPUT,
                          "phongrast_scene_set_background", {"background colour is not finite"}));
    phongrast_camera camera;
    phongrast_camera_init(&camera);
    camera.target[2] = camera.eye[2];
    EXPECT_TRUE(failsWith(phongrast_scene_set_camera(s.get(), &camera), PHONGRAST_ERROR_INVALID_INPUT,
                          "phongrast_scene_set_camera", {"eye and target are the same point"}));
    phongrast_lighting lighting;
    phongrast_lighting_init(&lighting);
    lighting.point_count = 1;
    EXPECT_TRUE(failsWith(phongrast_scene_set_lighting(s.get(), &lighting), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_scene_set_lighting", {"lighting->points is NULL for 1"}));
    phongrast_mesh* out = nullptr;
    EXPECT_TRUE(failsWith(phongrast_scene_get_mesh(s.get(), 1, &out), PHONGRAST_ERROR_INVALID_INPUT,
                          "phongrast_scene_get_mesh", {"mesh index 1", "count 1"}));
    phongrast_scene* loaded = nullptr;
    EXPECT_TRUE(failsWith(phongrast_scene_load("/nonexistent/dir/mesh.obj", 8, 8, &loaded),
                          PHONGRAST_ERROR_INVALID_INPUT, "phongrast_scene_load", {"/nonexistent/dir/mesh.obj"}));
    EXPECT_EQ(loaded, nullptr);
    phongrast_render_options o = cOptions(0, 8);
    phongrast_renderer* r = nullptr;
    EXPECT_TRUE(failsWith(phongrast_renderer_create(&o, &r), PHONGRAST_ERROR_INVALID_INPUT,
                          "phongrast_renderer_create", {"image size 0x8"}));
}

TEST(CApiErrors, ARemovedMeshsHandleAnswersErrorsOnly)
{
    phongrast_mesh* mesh = nullptr;
    const CScene s = oneTriangle(&mesh);
    phongrast_mesh* other = nullptr;
    const CScene t = oneTriangle(&other);
    EXPECT_TRUE(failsWith(phongrast_scene_remove_mesh(s.get(), other), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_scene_remove_mesh", {"belongs to another scene"}));
    ASSERT_C_OK(phongrast_scene_remove_mesh(s.get(), mesh));
    std::size_t n = 7;
    EXPECT_TRUE(failsWith(phongrast_mesh_index(mesh, &n), PHONGRAST_ERROR_INVALID_ARGUMENT, "phongrast_mesh_index",
                          {"mesh (id 1) was removed from its scene"}));
    EXPECT_EQ(n, 7u);
    EXPECT_TRUE(failsWith(phongrast_mesh_set_shading(mesh, PHONGRAST_SHADING_FLAT), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_mesh_set_shading", {"was removed"}));
    EXPECT_TRUE(failsWith(phongrast_scene_remove_mesh(s.get(), mesh), PHONGRAST_ERROR_INVALID_ARGUMENT,
                          "phongrast_scene_remove_mesh", {"was removed"}));
    // A new mesh gets a new id and a new handle: the old one stays dead.
    phongrast_mesh* fresh = nullptr;
    const float positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    phongrast_mesh_desc desc;
    phongrast_mesh_desc_init(&desc);
    desc.positions = positions;
    desc.vertex_count = 3;
    ASSERT_C_OK(phongrast_scene_add_mesh(s.get(), &desc, &fresh));
    EXPECT_NE(fresh, mesh);
    EXPECT_EQ(phongrast_mesh_index(mesh, &n), PHONGRAST_ERROR_INVALID_ARGUMENT);
    ASSERT_C_OK(phongrast_mesh_index(fresh, &n));
    EXPECT_EQ(n, 0u);
}

struct CallbackLog {
    int calls = 0;
    phongrast_error code = PHONGRAST_OK;
    std::string message;
    std::thread::id thread;
};

void logError(void* user, phongrast_error code, const char* message)
{
    auto* log = static_cast<CallbackLog*>(user);
    ++log->calls;
    log->code = code;
    log->message = message;
    log->thread = std::this_thread::get_id();
}

TEST(CApiErrors, TheCallbackAndTheLastMessage)
{
    phongrast_mesh* mesh = nullptr;
    const CScene s = oneTriangle(&mesh);
    CallbackLog log;
    phongrast_set_error_callback(logError, &log);
    ASSERT_EQ(phongrast_mesh_set_crease(mesh, -5.0f), PHONGRAST_ERROR_INVALID_INPUT);
    EXPECT_EQ(log.calls, 1);
    EXPECT_EQ(log.code, PHONGRAST_ERROR_INVALID_INPUT);
    EXPECT_EQ(log.message, phongrast_last_error_message());
    EXPECT_EQ(log.thread, std::this_thread::get_id());
    EXPECT_NE(log.message.find("phongrast_mesh_set_crease: mesh 0 'tri': crease angle"), std::string::npos)
        << log.message;

    // Success calls nothing and leaves the message (as errno).
    const std::string failed = phongrast_last_error_message();
    ASSERT_C_OK(phongrast_mesh_set_crease(mesh, 5.0f));
    EXPECT_EQ(log.calls, 1);
    EXPECT_EQ(failed, phongrast_last_error_message());

    ASSERT_EQ(phongrast_mesh_set_shading(nullptr, PHONGRAST_SHADING_FLAT), PHONGRAST_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(log.calls, 2);
    EXPECT_EQ(log.code, PHONGRAST_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(log.message, "phongrast_mesh_set_shading: mesh is NULL");

    // The message is the thread's own; the callback is the process's and
    // runs on the failing thread.
    std::string otherMessage;
    std::thread other([&] {
        otherMessage = phongrast_last_error_message();
        EXPECT_EQ(phongrast_scene_set_background(s.get(), 0.0f, std::numeric_limits<float>::infinity(), 0.0f),
                  PHONGRAST_ERROR_INVALID_INPUT);
    });
    const std::thread::id otherId = other.get_id();
    other.join();
    EXPECT_EQ(otherMessage, "") << "a new thread has no failure yet";
    EXPECT_EQ(log.calls, 3);
    EXPECT_EQ(log.thread, otherId);
    EXPECT_NE(log.message.find("phongrast_scene_set_background: "), std::string::npos) << log.message;
    EXPECT_EQ(std::string(phongrast_last_error_message()), "phongrast_mesh_set_shading: mesh is NULL");

    phongrast_set_error_callback(nullptr, nullptr);
    EXPECT_EQ(phongrast_mesh_set_crease(mesh, -5.0f), PHONGRAST_ERROR_INVALID_INPUT);
    EXPECT_EQ(log.calls, 3) << "a removed callback is not called";
}

// A callback that fails a call of its own: the message it was given must stay
// intact (the library hands it a copy).
struct Reentrant {
    phongrast_mesh* mesh = nullptr;
    std::string seen;
    int depth = 0;
};

void failAgain(void* user, phongrast_error, const char* message)
{
    auto* r = static_cast<Reentrant*>(user);
    if (r->depth++ > 0) return;
    EXPECT_EQ(phongrast_mesh_set_crease(r->mesh, 999.0f), PHONGRAST_ERROR_INVALID_INPUT);
    r->seen = message;
}

TEST(CApiErrors, ACallbackMayCallTheLibrary)
{
    Reentrant r;
    const CScene s = oneTriangle(&r.mesh);
    phongrast_set_error_callback(failAgain, &r);
    EXPECT_EQ(phongrast_scene_get_mesh(s.get(), 5, &r.mesh), PHONGRAST_ERROR_INVALID_INPUT);
    phongrast_set_error_callback(nullptr, nullptr);
    EXPECT_NE(r.seen.find("phongrast_scene_get_mesh: "), std::string::npos) << r.seen;
    EXPECT_NE(std::string(phongrast_last_error_message()).find("phongrast_mesh_set_crease"), std::string::npos);
}

void expectSameHit(const phongrast_pick_hit& c, const PickHit& h, float x, float y)
{
    SCOPED_TRACE("pick at " + std::to_string(x) + ", " + std::to_string(y));
    EXPECT_EQ(c.object_id, h.objectId);
    EXPECT_EQ(c.triangle_id, h.triangleId);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(c.barycentric[k], h.barycentric[k]);
        EXPECT_EQ(c.world_position[k], h.worldPosition[k]);
        EXPECT_EQ(c.eye_position[k], h.eyePosition[k]);
        EXPECT_EQ(c.world_normal[k], h.worldNormal[k]);
        EXPECT_EQ(c.eye_normal[k], h.eyeNormal[k]);
    }
    EXPECT_EQ(c.distance, h.distance);
    EXPECT_EQ(c.depth, h.depth);
}

// Every 5th pixel through C and C++; counts hits on each mesh and misses.
void expectSamePicks(const phongrast_picker* c, const Picker& cpp, int hitsOn[2])
{
    std::vector<float> xy;
    std::vector<std::optional<PickHit>> expected;
    int misses = 0;
    for (int y = 0; y < kH; y += 5)
        for (int x = 0; x < kW; x += 5) {
            phongrast_pick_hit hit;
            int isHit = -1;
            ASSERT_C_OK(phongrast_picker_pick(c, float(x), float(y), &hit, &isHit));
            const std::optional<PickHit> h = cpp.pick(float(x), float(y));
            ASSERT_EQ(isHit, h ? 1 : 0) << x << ", " << y;
            if (h) {
                expectSameHit(hit, *h, float(x), float(y));
                ++hitsOn[h->objectId];
            } else {
                ++misses;
            }
            xy.insert(xy.end(), {float(x) + 0.25f, float(y)});
            expected.push_back(cpp.pick(float(x) + 0.25f, float(y)));
        }
    EXPECT_GT(misses, 0);
    std::vector<phongrast_pick_hit> hits(expected.size());
    std::vector<int> isHit(expected.size(), -1);
    ASSERT_C_OK(phongrast_picker_pick_many(c, xy.data(), expected.size(), hits.data(), isHit.data()));
    for (std::size_t i = 0; i < expected.size(); ++i) {
        ASSERT_EQ(isHit[i], expected[i] ? 1 : 0) << "point " << i;
        if (expected[i]) expectSameHit(hits[i], *expected[i], xy[2 * i], xy[2 * i + 1]);
    }
}

TEST(CApiPicker, PicksAsTheCppPickerBeforeAndAfterAnUpdate)
{
    const Scene scene = richScene();
    const CScene c = toCScene(scene);
    PreparedScene cpp(scene);
    phongrast_picker* raw = nullptr;
    ASSERT_C_OK(phongrast_picker_create(c.get(), kW, kH, 2, &raw));
    const CPicker picker(raw);
    Picker cppPicker(cpp, PickOptions{kW, kH, 2});
    int hitsOn[2] = {0, 0};
    expectSamePicks(picker.get(), cppPicker, hitsOn);
    EXPECT_GT(hitsOn[0], 10);
    EXPECT_GT(hitsOn[1], 5);

    // Move the sphere aside and drop the torus: after update, the same again.
    phongrast_mesh* sphere = nullptr;
    phongrast_mesh* torus = nullptr;
    ASSERT_C_OK(phongrast_scene_get_mesh(c.get(), 0, &sphere));
    ASSERT_C_OK(phongrast_scene_get_mesh(c.get(), 1, &torus));
    const glm::mat4 model = glm::translate(glm::mat4(1.0f), glm::vec3(0.4f, -0.2f, 0.0f)) * scene.meshes[0].model;
    ASSERT_C_OK(phongrast_mesh_set_model(sphere, glm::value_ptr(model)));
    ASSERT_C_OK(phongrast_scene_remove_mesh(c.get(), torus));
    cpp.setModel(cpp.meshId(0), model);
    cpp.removeMesh(cpp.meshId(1));
    ASSERT_C_OK(phongrast_picker_update(picker.get(), c.get()));
    cppPicker.update(cpp);
    int after[2] = {0, 0};
    expectSamePicks(picker.get(), cppPicker, after);
    EXPECT_GT(after[0], 10);
    EXPECT_EQ(after[1], 0);

    phongrast_pick_hit hit;
    int isHit = 7;
    EXPECT_TRUE(failsWith(phongrast_picker_pick(picker.get(), float(kW), 0.0f, &hit, &isHit),
                          PHONGRAST_ERROR_INVALID_INPUT, "phongrast_picker_pick", {"outside the 96x72 image"}));
    EXPECT_EQ(isHit, 7);
    const float xy[] = {1.0f, 1.0f, std::nanf(""), 2.0f};
    int many[2] = {7, 7};
    phongrast_pick_hit hits[2];
    EXPECT_TRUE(failsWith(phongrast_picker_pick_many(picker.get(), xy, 2, hits, many), PHONGRAST_ERROR_INVALID_INPUT,
                          "phongrast_picker_pick_many", {"not a finite number"}));
    EXPECT_EQ(many[0], 7) << "nothing is written when a point fails";
    EXPECT_TRUE(failsWith(phongrast_picker_pick_many(picker.get(), xy, 2, nullptr, many),
                          PHONGRAST_ERROR_INVALID_ARGUMENT, "phongrast_picker_pick_many", {"hits is NULL for 2"}));
    phongrast_picker* bad = nullptr;
    EXPECT_TRUE(failsWith(phongrast_picker_create(c.get(), kW, kH, -1, &bad), PHONGRAST_ERROR_INVALID_INPUT,
                          "phongrast_picker_create", {"thread count -1"}));
    EXPECT_TRUE(failsWith(phongrast_picker_create(c.get(), 0, kH, 1, &bad), PHONGRAST_ERROR_INVALID_INPUT,
                          "phongrast_picker_create", {"0x72"}));
}

} // namespace
} // namespace phongrast
