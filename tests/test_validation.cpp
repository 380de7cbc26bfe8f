// Scene and option validation (frame/validate_scene.cpp): bad input is an
// Error whose message names the mesh and the element, before anything is
// drawn — through validateScene and through renderReference alike.
#include "phongrast/error.h"
#include "reference_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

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
    expectError(goodScene(), o, {"tile size 12x64"});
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
    const auto withCamera = [](const std::function<void(Camera&)>& spoil) {
        Scene s = goodScene();
        spoil(*s.camera);
        return s;
    };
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
    s.background.z = kNaN;
    expectError(s, o, {"background"});
}
