// Scene and option validation (frame/validate_scene.cpp): bad input is an
// Error whose message names the mesh and the element, before anything is
// drawn — through validateScene and through renderReference alike.
#include "phongrast/error.h"
#include "phongrast/pick.h"
#include "phongrast/renderer.h"
#include "reference_test_util.h"
#include "scene/quick_look.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <random>

using namespace phongrast;

namespace {

Scene goodScene()
{
    Mesh m = test::screenMesh({{4, 4}, {28, 4}, {16, 28}}, {{0, 1, 2}}, 32, 32);
    m.name = "tri";
    Scene s = test::screenScene({m});
    s.lighting->ambient = glm::vec3(0.1f);
    s.lighting->points.push_back({{1, 1, 0}, glm::vec3(1.0f), 1.0f, 0.1f, 0.01f, Space::Eye});
    s.lighting->directionals.push_back({{0, 0, 1}, glm::vec3(0.5f), Space::World});
    return s;
}

// goodScene with its camera spoilt.
Scene withCamera(const std::function<void(Camera&)>& spoil)
{
    Scene s = goodScene();
    spoil(*s.camera);
    return s;
}

// Both entry points throw Error, and the message contains every fragment.
void expectError(const Scene& scene, const RenderOptions& options, const std::vector<std::string>& fragments)
{
    for (int path = 0; path < 2; ++path) {
        try {
            if (path == 0) validateScene(scene, options);
            else test::render(scene, options);
            ADD_FAILURE() << (path == 0 ? "validateScene" : "renderReference") << " accepted it; expected: " << fragments[0];
        } catch (const Error& e) {
            const std::string what = e.what();
            for (const std::string& f : fragments) EXPECT_NE(what.find(f), std::string::npos) << "'" << what << "' lacks '" << f << "'";
        }
    }
}

void expectMeshError(const std::function<void(Mesh&)>& spoil, const std::vector<std::string>& fragments)
{
    Scene s = goodScene();
    spoil(s.meshes[0]);
    std::vector<std::string> all = {"mesh 0 'tri'"};
    all.insert(all.end(), fragments.begin(), fragments.end());
    expectError(s, test::smallOptions(32, 32), all);
}

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

} // namespace

TEST(Validation, AGoodSceneIsAccepted)
{
    EXPECT_NO_THROW(validateScene(goodScene(), test::smallOptions(32, 32)));
    EXPECT_NO_THROW(test::render(goodScene(), test::smallOptions(1, 1)));
    EXPECT_NO_THROW(validateScene(goodScene(), test::smallOptions(kMaxImageSide, 1)));
    EXPECT_NO_THROW(validateScene(Scene{}, test::smallOptions(8, 8))); // nothing to draw is fine
}

TEST(Validation, BadImageSizes)
{
    for (const auto& [w, h] : {std::pair{0, 32}, {32, 0}, {-1, 32}, {32, -5}, {kMaxImageSide + 1, 32}, {32, 100000}}) {
        SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
        expectError(goodScene(), test::smallOptions(w, h), {"image size", std::to_string(w) + "x" + std::to_string(h)});
    }
}

TEST(Validation, BadTileSizesAndThreadCounts)
{
    RenderOptions o = test::smallOptions(32, 32);
    o.tileWidth = 12;
    o.tileHeight = 64;
    expectError(goodScene(), o, {"tile size 12x64"});
    o.tileWidth = 0; // 0x0 is chosen per frame; half of it is not
    expectError(goodScene(), o, {"tile size 0x64", "0x0 (chosen per frame)"});
    o = test::smallOptions(32, 32);
    o.threads = -2;
    expectError(goodScene(), o, {"thread count -2"});
}

TEST(Validation, IndicesOutOfRange)
{
    expectMeshError([](Mesh& m) { m.triangles.push_back({0, 1, 3}); }, {"triangle 1", "vertex 3 of 3"});
    expectMeshError([](Mesh& m) { m.triangles[0].x = 0xffffffffu; }, {"triangle 0", "vertex 4294967295"});
}

TEST(Validation, NonFinitePositionsAndNormals)
{
    expectMeshError([](Mesh& m) { m.positions[2].y = kNaN; }, {"position 2", "not finite"});
    expectMeshError([](Mesh& m) { m.positions[1].x = kInf; }, {"position 1", "not finite"});
    expectMeshError([](Mesh& m) { m.positions[0].z = -kInf; }, {"position 0"});
    expectMeshError([](Mesh& m) { m.normals[1] = glm::vec3(kNaN); }, {"normal 1"});
    expectMeshError([](Mesh& m) { m.normals[2] = glm::vec3(0.0f); }, {"normal 2", "non-zero"});
    expectMeshError([](Mesh& m) { m.normals.pop_back(); }, {"2 normals for 3 positions"});
}

TEST(Validation, BadModelMatrixAndCrease)
{
    expectMeshError([](Mesh& m) { m.model[3][1] = kNaN; }, {"model matrix", "not finite"});
    expectMeshError([](Mesh& m) { m.model[1] = glm::vec4(0.0f); }, {"model matrix", "singular"});
    expectMeshError([](Mesh& m) { m.creaseDegrees = -1.0f; }, {"crease"});
    expectMeshError([](Mesh& m) { m.creaseDegrees = 181.0f; }, {"crease"});
}

TEST(Validation, NegativeOrNonFiniteCoefficients)
{
    expectMeshError([](Mesh& m) { m.material.ka.y = -0.1f; }, {"material ka", "negative"});
    expectMeshError([](Mesh& m) { m.material.kd.x = -1e-6f; }, {"material kd", "negative"});
    expectMeshError([](Mesh& m) { m.material.ks.z = -2.0f; }, {"material ks", "negative"});
    expectMeshError([](Mesh& m) { m.material.ke.x = -0.5f; }, {"material ke", "negative"});
    expectMeshError([](Mesh& m) { m.material.kd.z = kNaN; }, {"material kd", "not finite"});
    expectMeshError([](Mesh& m) { m.material.n = 0.5f; }, {"exponent n"});
    expectMeshError([](Mesh& m) { m.material.n = kNaN; }, {"exponent n"});
}

TEST(Validation, TheSecondMeshIsNamedByIndex)
{
    Scene s = goodScene();
    Mesh second = s.meshes[0];
    second.name.clear();
    second.positions[0].x = kNaN;
    s.meshes.push_back(second);
    expectError(s, test::smallOptions(32, 32), {"mesh 1:", "position 0"});
}

TEST(Validation, BadCamera)
{
    const RenderOptions o = test::smallOptions(32, 32);
    expectError(withCamera([](Camera& c) { c.target = c.eye; }), o, {"camera eye and target"});
    expectError(withCamera([](Camera& c) { c.near = 2.0f, c.far = 2.0f; }), o, {"near < far"});
    expectError(withCamera([](Camera& c) { c.near = 3.0f, c.far = 2.0f; }), o, {"near < far"});
    expectError(withCamera([](Camera& c) { c.near = 0.0f; }), o, {"near"});
    expectError(withCamera([](Camera& c) { c.near = -1.0f; }), o, {"near"});
    expectError(withCamera([](Camera& c) { c.far = kInf; }), o, {"far"});
    expectError(withCamera([](Camera& c) { c.fovyDegrees = 0.0f; }), o, {"fovy"});
    expectError(withCamera([](Camera& c) { c.fovyDegrees = 180.0f; }), o, {"fovy"});
    expectError(withCamera([](Camera& c) { c.up = glm::vec3(0.0f); }), o, {"camera up"});
    expectError(withCamera([](Camera& c) { c.up = glm::vec3(0.0f, 0.0f, -2.0f); }), o, {"camera up", "parallel"});
    expectError(withCamera([](Camera& c) { c.eye.x = kNaN; }), o, {"camera eye", "not finite"});
}

TEST(Validation, BadLights)
{
    const RenderOptions o = test::smallOptions(32, 32);
    Scene s = goodScene();
    s.lighting->points[0].c2 = -0.1f;
    expectError(s, o, {"point light 0", "attenuation"});
    s = goodScene();
    s.lighting->points[0].position.z = kNaN;
    expectError(s, o, {"point light 0 position", "not finite"});
    s = goodScene();
    s.lighting->directionals[0].towardsLight = glm::vec3(0.0f);
    expectError(s, o, {"directional light 0", "zero"});
    s = goodScene();
    s.lighting->directionals[0].intensity.y = kInf;
    expectError(s, o, {"directional light 0 intensity"});
    s = goodScene();
    s.lighting->ambient.x = kNaN;
    expectError(s, o, {"ambient"});
    s = goodScene();
    s.lighting->ambient.y = -0.1f;
    expectError(s, o, {"ambient light", "negative"});
    s = goodScene();
    s.lighting->points[0].intensity.z = -1.0f;
    expectError(s, o, {"point light 0 intensity", "negative"});
    s = goodScene();
    s.lighting->directionals[0].intensity = glm::vec3(-0.5f);
    expectError(s, o, {"directional light 0 intensity", "negative"});
    s = goodScene();
    s.background.z = kNaN;
    expectError(s, o, {"background"});
}

// validateScene checks positions, normals and indices in blocks of 1024 with a
// quick pass first; these put the bad element past the first block, several
// in one block, and good values the quick pass cannot tell from bad ones.
namespace {

Scene bigScene(std::size_t vertices)
{
    Mesh m;
    m.name = "big";
    for (std::size_t i = 0; i < vertices; ++i) {
        const float a = float(i) * 0.01f;
        m.positions.push_back({std::cos(a), std::sin(a), float(i % 7) - 3.0f});
        m.normals.push_back(glm::vec3(0.0f, 0.0f, 1.0f)); // zero components: never sure in the quick pass
    }
    for (std::uint32_t i = 0; i + 2 < vertices; ++i) m.triangles.push_back({i, i + 1, std::uint32_t(vertices - 1)});
    Scene s;
    s.meshes.push_back(std::move(m));
    return s;
}

void expectBigError(const std::function<void(Mesh&)>& spoil, const std::vector<std::string>& fragments,
                    std::size_t vertices = 3000, int threads = 1)
{
    Scene s = bigScene(vertices);
    spoil(s.meshes[0]);
    try {
        tbb::task_arena(threads).execute([&] { validateScene(s, test::smallOptions(8, 8)); });
        ADD_FAILURE() << "accepted; expected: " << fragments[0];
    } catch (const Error& e) {
        const std::string what = e.what();
        for (const std::string& f : fragments) EXPECT_NE(what.find(f), std::string::npos) << "'" << what << "' lacks '" << f << "'";
    }
}

} // namespace

TEST(Validation, BigMeshesAreCheckedBlockByBlock)
{
    EXPECT_NO_THROW(validateScene(bigScene(3000), test::smallOptions(8, 8))); // indices up to n - 1
    EXPECT_NO_THROW(validateScene(bigScene(1024), test::smallOptions(8, 8)));
    expectBigError([](Mesh& m) { m.positions[2500].z = kNaN; }, {"mesh 0 'big': position 2500 is not finite"});
    expectBigError([](Mesh& m) { m.positions[1030].y = kInf, m.positions[1029].x = -kInf, m.positions[2000].x = kNaN; },
                   {"position 1029 is"});
    expectBigError([](Mesh& m) { m.normals[2999] = glm::vec3(0.0f); }, {"normal 2999 is not"});
    expectBigError([](Mesh& m) { m.normals[1500].z = kInf, m.normals[1700] = glm::vec3(0.0f); }, {"normal 1500 is not"});
    expectBigError([](Mesh& m) { m.triangles[2100].y = 3000; }, {"triangle 2100 uses vertex 3000 of 3000"});
    expectBigError([](Mesh& m) { m.triangles[1100].z = 0x80000000u, m.triangles[1200].x = 5000; },
                   {"triangle 1100 uses vertex 2147483648 of 3000"});
    expectBigError([](Mesh& m) { m.positions.resize(1024), m.normals.resize(1024); }, {"triangle 0 uses vertex 2999 of 1024"});
}

TEST(Validation, TinyNormalsAreZeroOnlyWhenTheirSquaredLengthIs)
{
    // 1e-20^2 = 1e-40 is a denormal (glm::length > 0); 1e-30^2 rounds to 0.
    Scene s = bigScene(2000);
    s.meshes[0].normals[1800] = {1e-20f, 0.0f, -0.0f};
    s.meshes[0].normals[1801] = {0.0f, -1e-30f, 1e-20f};
    EXPECT_NO_THROW(validateScene(s, test::smallOptions(8, 8)));
    s.meshes[0].normals[1802] = {1e-30f, -1e-30f, 0.0f};
    expectError(s, test::smallOptions(8, 8), {"normal 1802", "non-zero"});
}

// boundingSphere takes four vertices at a time in SIMD lanes and skips the
// multiply for an identity model matrix; its result must be the plain
// glm loop's, bit for bit (the quick-look camera comes from it).
namespace {

glm::vec4 plainBoundingSphere(const Scene& scene)
{
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const Mesh& mesh : scene.meshes)
        for (const glm::vec3& p : mesh.positions) {
            const glm::vec3 w = glm::vec3(mesh.model * glm::vec4(p, 1.0f));
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
        }
    if (lo.x > hi.x) return {0.0f, 0.0f, 0.0f, 1.0f};
    const glm::vec3 c = 0.5f * (lo + hi);
    float r2 = 0.0f;
    for (const Mesh& mesh : scene.meshes)
        for (const glm::vec3& p : mesh.positions) {
            const glm::vec3 d = glm::vec3(mesh.model * glm::vec4(p, 1.0f)) - c;
            r2 = std::max(r2, glm::dot(d, d));
        }
    const float r = std::sqrt(r2);
    return {c, r > 0.0f ? r : 1.0f};
}

} // namespace

TEST(QuickLook, BoundingSphereIsThePlainLoopsBitForBit)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> coordinate(-3.0f, 3.0f);
    const float odd[] = {0.0f, -0.0f, kInf, -kInf, kNaN, 1e30f, -1e30f, 1e-40f};
    for (int trial = 0; trial < 400; ++trial) {
        Scene s;
        const int kind = trial % 6; // plain, many zeros, odd values, an axis all zero with NaNs
        for (int mi = 0; mi < 1 + trial % 3; ++mi) {
            Mesh m;
            const int n = trial % 5 == 0 ? 1500 + int(rng() % 1000) : int(rng() % 40);
            for (int i = 0; i < n; ++i) {
                glm::vec3 p(coordinate(rng), coordinate(rng), coordinate(rng));
                for (int k = 0; k < 3; ++k) {
                    if (kind == 1 && rng() % 3 == 0) p[k] = rng() % 2 ? 0.0f : -0.0f;
                    if (kind == 2 && rng() % 40 == 0) p[k] = odd[rng() % 8];
                    if (kind >= 3 && k == 1) p[k] = rng() % 2 ? 0.0f : -0.0f;
                    if (kind == 4 && k == 1 && rng() % 4 == 0) p[k] = kNaN;
                }
                m.positions.push_back(p);
            }
            switch (rng() % 4) {
            case 0: break; // identity
            case 1:
                for (int c = 0; c < 4; ++c)
                    for (int r = 0; r < 4; ++r) m.model[c][r] = coordinate(rng);
                break;
            case 2: m.model[3] = glm::vec4(coordinate(rng), 0.0f, coordinate(rng), 1.0f); break;
            case 3: m.model[3][1] = -0.0f; break; // equal to the identity, but not bit for bit
            }
            s.meshes.push_back(std::move(m));
        }
        const glm::vec4 expected = plainBoundingSphere(s), got = boundingSphere(s);
        EXPECT_EQ(std::memcmp(&expected, &got, sizeof got), 0)
            << "trial " << trial << ": (" << expected.x << ", " << expected.y << ", " << expected.z << ", " << expected.w
            << ") vs (" << got.x << ", " << got.y << ", " << got.z << ", " << got.w << ")";
    }
}

// The blocks' boxes and distances are found on several workers and combined
// in order: meshes of many tasks' worth of blocks, with an all-zero axis,
// NaNs and infinities (which send the identity shortcut back for the exact
// path), give the plain loop's bits at every thread count.
TEST(QuickLook, BoundingSphereIsThePlainLoopsAtAnyThreadCount)
{
    std::mt19937 rng(12);
    std::uniform_real_distribution<float> coordinate(-3.0f, 3.0f);
    for (int kind = 0; kind < 4; ++kind) {
        Scene s;
        for (int mi = 0; mi < 3; ++mi) {
            Mesh m;
            m.positions.resize(60000 + 17 * std::size_t(mi)); // ~4 tasks of 16 blocks each, and a partial block
            for (glm::vec3& p : m.positions) {
                p = {coordinate(rng), kind == 1 ? (rng() % 2 ? 0.0f : -0.0f) : coordinate(rng), coordinate(rng)};
                if (kind == 2 && rng() % 5000 == 0) p.x = rng() % 2 ? kNaN : kInf;
            }
            if (kind == 3 && mi == 1) m.positions[40000].z = kNaN; // the identity shortcut refuses it
            if (mi == 2) m.model[3] = glm::vec4(1.0f, -2.0f, 0.5f, 1.0f);
            s.meshes.push_back(std::move(m));
        }
        const glm::vec4 expected = plainBoundingSphere(s);
        for (const int threads : {1, 2, 4, 16}) {
            glm::vec4 got;
            tbb::task_arena(threads).execute([&] { got = boundingSphere(s); });
            EXPECT_EQ(std::memcmp(&expected, &got, sizeof got), 0)
                << "kind " << kind << ", " << threads << " threads: (" << expected.x << ", " << expected.y << ", "
                << expected.z << ", " << expected.w << ") vs (" << got.x << ", " << got.y << ", " << got.z << ", "
                << got.w << ")";
        }
    }
}

// Blocks are checked on all the workers (kBlocksPerTask blocks per task), the
// first bad element then searched for in order: a later bad element found
// first by another worker must not be the one named.
TEST(Validation, ParallelChecksNameTheFirstBadElement)
{
    constexpr std::size_t kVertices = 300000; // ~18 tasks of 16 blocks
    for (const int threads : {1, 4, 16}) {
        expectBigError([](Mesh& m) { m.positions[250000].x = kNaN, m.positions[40000].y = kInf; },
                       {"position 40000 is not finite"}, kVertices, threads);
        expectBigError([](Mesh& m) { m.normals[299999] = glm::vec3(0.0f), m.normals[170000].z = kNaN; },
                       {"normal 170000 is not"}, kVertices, threads);
        expectBigError([](Mesh& m) { m.triangles[290000].x = 400000, m.triangles[66000].z = 300000; },
                       {"triangle 66000 uses vertex 300000 of 300000"}, kVertices, threads);
    }
}

// Finite values that pass the range checks but make the camera's matrices
// overflow or underflow: named, not a blank image, and not an Embree
// assertion (abort) in the Picker, which inverts the projection.
TEST(Validation, CameraValuesWhoseMatricesOverflowOrUnderflow)
{
    const RenderOptions o = test::smallOptions(32, 32);
    expectError(withCamera([](Camera& c) { c.eye = {0.0f, 0.0f, 1e38f}; }), o, {"camera eye and target are too far apart"});
    expectError(withCamera([](Camera& c) { c.up = {3e38f, 3e38f, 0.0f}; }), o, {"camera up is too long"});
    const Scene tinyFovy = withCamera([](Camera& c) { c.fovyDegrees = 1e-40f; });
    expectError(tinyFovy, o, {"camera projection (fovy ", "is not finite"});
    const Scene tinyDepthRange = withCamera([](Camera& c) { c.near = 1e-38f, c.far = 2e-38f; });
    expectError(tinyDepthRange, o, {"camera projection", "near 1e-38, far 2e-38", "singular"});
    for (const Scene* s : {&tinyFovy, &tinyDepthRange}) {
        try {
            Picker picker(*s, PickOptions{32, 32, 1});
            ADD_FAILURE() << "the Picker accepted it";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("camera projection"), std::string::npos) << e.what();
        }
    }
}

// A scene without a camera is drawn with the quick-look camera fitted to its
// bounding sphere; when that camera is unusable the error says so. Vertices
// 3e7 apart put the eye so far out that eye - (0, 0, 1) rounds back to the
// eye; 1e20 apart the sphere's radius overflows.
TEST(Validation, TheQuickLookCameraIsCheckedLikeAGivenOne)
{
    const auto scaled = [](float scale) {
        Scene s = goodScene();
        s.camera.reset();
        for (glm::vec3& p : s.meshes[0].positions) p *= scale;
        return s;
    };
    const RenderOptions o = test::smallOptions(32, 32);
    EXPECT_NO_THROW(validateScene(scaled(1e6f), o));
    expectError(scaled(3e7f), o,
                {"quick-look camera eye and target are the same point", "scene's bounding sphere (centre (",
                 "give the scene a camera"});
    expectError(scaled(1e20f), o, {"scene's bounding sphere", "radius inf) is not a finite sphere"});
    for (const float r : {0.0f, -1.0f, kNaN, kInf}) {
        Scene s = goodScene();
        s.camera.reset();
        s.quickLookSphere = glm::vec4(0.0f, 0.0f, 0.0f, r);
        SCOPED_TRACE(r);
        expectError(s, o, {"scene's quickLookSphere", "is not a finite sphere of positive radius"});
        // Once an Embree assertion (abort) on NaN rays.
        EXPECT_THROW(Picker(s, PickOptions{32, 32, 1}), Error);
    }
    // With a camera but no lights the quick-look lighting uses the override.
    Scene unlit = goodScene();
    unlit.lighting.reset();
    unlit.quickLookSphere = glm::vec4(0.0f, kNaN, 0.0f, 1.0f);
    expectError(unlit, o, {"the scene's quickLookSphere (centre (0, nan, 0), radius 1) is not a finite sphere"});
}

// The renderer multiplies by the whole model matrix, the Picker's Embree
// instances and the normal transform only by its affine part.
TEST(Validation, AProjectiveModelMatrixIsAnError)
{
    expectMeshError([](Mesh& m) { m.model[0][3] = 1.0f; }, {"model matrix is not affine", "last row must be 0 0 0 1"});
    expectMeshError([](Mesh& m) { m.model[3][3] = 0.5f; }, {"model matrix is not affine"});
}

// The checks run before any kernel: the same first error at any thread count
// and on every instruction set.
TEST(Validation, TheSameErrorAtAnyThreadCountAndOnEveryIsa)
{
    Scene s = goodScene();
    s.camera.reset();
    for (glm::vec3& p : s.meshes[0].positions) p *= 3e7f;
    s.meshes[0].triangles.push_back({0, 1, 7});
    std::string first;
    for (const Isa isa : {Isa::Scalar, Isa::Sse4, Isa::Avx2, Isa::Avx512, Isa::Auto})
        for (const int threads : {1, 2}) {
            RenderOptions o = test::smallOptions(32, 32);
            o.isa = isa;
            o.threads = threads;
            try {
                Renderer renderer(o);
                Framebuffer fb;
                renderer.render(s, fb);
                ADD_FAILURE() << isaName(isa) << ", " << threads << " threads: accepted";
            } catch (const Error& e) {
                if (first.empty()) first = e.what();
                EXPECT_EQ(e.what(), first) << isaName(isa) << ", " << threads << " threads";
            }
        }
    EXPECT_NE(first.find("mesh 0 'tri': triangle 1 uses vertex 7 of 3"), std::string::npos) << first;
}
