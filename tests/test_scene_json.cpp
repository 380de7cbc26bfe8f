// JSON scene files (docs/SCENE_FORMAT.md): the examples and a test scene load
// with the values written in them; malformed scenes throw phongrast::Error
// naming the file and the byte offset (syntax) or the JSON path (content).
#include "error_matchers.h"

#include "phongrast/error.h"
#include "phongrast/load_scene.h"
#include "phongrast/render.h"
#include "scene/quick_look.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <sys/stat.h> // mkfifo

#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>

using namespace phongrast;
using phongrast::testing::errorOf;
using phongrast::testing::mentions;

namespace {

std::string sourcePath(const std::string& name) { return std::string(PHONGRAST_SOURCE_DIR) + "/" + name; }

// Scene files written next to tests/data's meshes would touch the source
// tree; these go to the temporary directory and name meshes by absolute path,
// which needs LoadOptions::allowAnyPath (the path rules have tests of their
// own, in test_load_paths.cpp).
std::string writeTemp(const std::string& name, const std::string& text)
{
    const std::string path = ::testing::TempDir() + "phongrast_scene_" + name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

const LoadOptions kAnyPath{.allowAnyPath = true};

void expectNear(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f)
{
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

} // namespace

TEST(SceneJson, ExampleWithSeveralMeshesAndLights)
{
    const Scene s = loadSceneJson(sourcePath("examples/three_objects.json"), 320, 240);
    ASSERT_EQ(s.meshes.size(), 4u);
    ASSERT_TRUE(s.camera.has_value());
    EXPECT_EQ(s.camera->eye, glm::vec3(0, 1.6f, 5.5f));
    EXPECT_EQ(s.camera->fovyDegrees, 40.0f);
    EXPECT_EQ(s.background, glm::vec3(0.02f, 0.02f, 0.04f));

    ASSERT_TRUE(s.lighting.has_value());
    const Lighting& l = *s.lighting;
    EXPECT_EQ(l.ambient, glm::vec3(0.15f));
    ASSERT_EQ(l.points.size(), 2u);
    EXPECT_EQ(l.points[0].position, glm::vec3(3, 4, 3));
    EXPECT_EQ(l.points[0].c2, 0.02f);
    EXPECT_EQ(l.points[0].space, Space::World);
    EXPECT_EQ(l.points[1].intensity, glm::vec3(0.35f));
    EXPECT_EQ(l.points[1].space, Space::Eye);
    EXPECT_EQ(l.points[1].c1, 1.0f); // defaults
    EXPECT_EQ(l.points[1].c3, 0.0f);
    ASSERT_EQ(l.directionals.size(), 2u);
    expectNear(l.directionals[0].towardsLight, glm::normalize(glm::vec3(-1, 0.5f, 0.2f)));
    EXPECT_EQ(l.directionals[1].space, Space::Eye);

    const Mesh& red = s.meshes[0];
    EXPECT_EQ(red.name, "red sphere");
    EXPECT_EQ(red.shading, Shading::Phong);
    EXPECT_EQ(red.material.kd, glm::vec3(0.8f, 0.1f, 0.1f));
    EXPECT_EQ(red.material.ks, glm::vec3(0.6f));
    EXPECT_EQ(red.material.ke, glm::vec3(0.0f)); // not given: the quick-look value
    EXPECT_EQ(red.material.n, 64.0f);
    expectNear(glm::vec3(red.model * glm::vec4(1, 0, 0, 1)), {-1.6f + 0.8f, 0, 0});

    const Mesh& torus = s.meshes[1]; // 30 degrees about +Z after scaling by 0.7
    EXPECT_EQ(torus.shading, Shading::Gouraud);
    expectNear(glm::vec3(torus.model * glm::vec4(1, 0, 0, 0)),
               0.7f * glm::vec3(std::cos(glm::radians(30.0f)), std::sin(glm::radians(30.0f)), 0));

    const Mesh& faceted = s.meshes[2]; // euler [0, 45, 0]: +X turns towards -Z
    EXPECT_EQ(faceted.shading, Shading::Flat);
    const float h = std::sqrt(0.5f);
    expectNear(glm::vec3(faceted.model * glm::vec4(1, 0, 0, 0)), 0.5f * glm::vec3(h, 0, -h));

    const Mesh& floor = s.meshes[3]; // matrix, column-major
    EXPECT_EQ(floor.name, "floor");
    EXPECT_EQ(floor.model[3], glm::vec4(0, -0.9f, 0, 1));
    EXPECT_EQ(floor.model[0], glm::vec4(4, 0, 0, 0));
    EXPECT_EQ(floor.triangles.size(), 2u);
    EXPECT_EQ(floor.normals.size(), 4u);
}

TEST(SceneJson, WusonExample)
{
    if (!std::filesystem::exists("/usr/share/assimp/models/PLY/Wuson.ply"))
        GTEST_SKIP() << "Wuson.ply is absent (Debian package assimp-testmodels)";
    // The example names Debian's Wuson.ply by its absolute path.
    EXPECT_TRUE(mentions(errorOf([&] { loadScene(sourcePath("examples/wuson.json"), 64, 48); }),
                         {"wuson.json: meshes[0].source: \"/usr/share/assimp/models/PLY/Wuson.ply\" is an absolute path"}));
    const Scene s = loadScene(sourcePath("examples/wuson.json"), 64, 48, kAnyPath);
    ASSERT_EQ(s.meshes.size(), 2u);
    EXPECT_EQ(s.meshes[0].triangles.size(), 3732u);
    EXPECT_EQ(s.meshes[1].name, "ground");
}

TEST(SceneJson, FileSourcesRelativeToTheSceneAndDefaults)
{
    const Scene s = loadSceneJson(sourcePath("tests/data/scene_with_files.json"), 64, 48);
    ASSERT_EQ(s.meshes.size(), 5u); // obj, 3 glTF primitives, ply
    EXPECT_FALSE(s.camera.has_value());
    ASSERT_TRUE(s.lighting.has_value()); // "lights": {} means no lights at all
    EXPECT_TRUE(s.lighting->points.empty());
    EXPECT_TRUE(s.lighting->directionals.empty());
    EXPECT_EQ(s.lighting->ambient, glm::vec3(0.0f));
    EXPECT_EQ(s.background, glm::vec3(0.0f));

    EXPECT_EQ(s.meshes[0].name, "quad_and_triangle.obj");
    EXPECT_EQ(s.meshes[0].shading, Shading::Flat);
    EXPECT_EQ(s.meshes[0].creaseDegrees, 10.0f);
    EXPECT_EQ(s.meshes[1].name, "tree#0");
    EXPECT_EQ(s.meshes[3].name, "tree#2");
    // The scene's transform sits above the glTF node matrices.
    const glm::mat4 expected = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -10)) *
                               glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)) * glm::scale(glm::mat4(1.0f), glm::vec3(2));
    EXPECT_EQ(s.meshes[1].model, expected);
    // Material keys replace the source's coefficients one by one.
    EXPECT_EQ(s.meshes[1].material.kd, glm::vec3(0.5f, 0.25f, 1.0f));
    EXPECT_EQ(s.meshes[1].material.ks, glm::vec3(0.25f, 0.5f, 0.75f));
    EXPECT_EQ(s.meshes[2].material.ks, glm::vec3(0.25f, 0.5f, 0.75f));
    EXPECT_EQ(s.meshes[4].name, "tetra_be.ply");
    EXPECT_EQ(s.meshes[4].shading, Shading::Gouraud);
    EXPECT_EQ(s.meshes[4].triangles.size(), 4u);
}

TEST(SceneJson, CameraNearAndFarAreFittedWhenAbsent)
{
    // The unit sphere seen from distance 5: far = 5 + 1.01, near = 5 - 1.01.
    const std::string path = writeTemp("fit.json", R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
        "meshes": [{"source": "sphere:1000"}]})");
    const Scene s = loadSceneJson(path, 64, 48);
    ASSERT_TRUE(s.camera.has_value());
    EXPECT_NEAR(s.camera->far, 6.01f, 1e-4f);
    EXPECT_NEAR(s.camera->near, 3.99f, 1e-4f);
    EXPECT_EQ(s.camera->up, glm::vec3(0, 1, 0));
    EXPECT_EQ(s.camera->fovyDegrees, 45.0f);
    EXPECT_FALSE(s.lighting.has_value()); // quick-look lighting
    // The rule is the public fitNearFar, bit for bit (what --eye uses).
    Camera fitted = *s.camera;
    fitted.near = fitted.far = 0.0f;
    fitNearFar(fitted, boundingSphere(s));
    EXPECT_EQ(fitted.near, s.camera->near);
    EXPECT_EQ(fitted.far, s.camera->far);
}

// An orthographic camera and a camera given as matrices, as the format
// describes them; the matrices of the look-at camera give its very view.
TEST(SceneJson, OrthographicCamerasAndCamerasAsMatrices)
{
    const std::string ortho = writeTemp("ortho.json", R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0],
        "projection": "orthographic", "height": 3, "near": 0, "far": 10}, "meshes": [{"source": "sphere:1000"}]})");
    const Scene s = loadSceneJson(ortho, 64, 48);
    ASSERT_TRUE(s.camera.has_value());
    EXPECT_EQ(s.camera->projection, Projection::Orthographic);
    EXPECT_EQ(s.camera->orthoHeight, 3.0f);
    EXPECT_EQ(s.camera->near, 0.0f);
    RenderOptions o;
    o.width = 64;
    o.height = 48;
    const View view = validateScene(s, o);
    EXPECT_FALSE(view.perspective);

    const glm::mat4 lookAt = glm::lookAtRH(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
    const glm::mat4 projection = glm::perspectiveRH_ZO(glm::radians(45.0f), 64.0f / 48.0f, 1.0f, 10.0f);
    std::string eyeFromWorld, clipFromEye;
    for (int i = 0; i < 16; ++i) { // appends: GCC 12 warns (-Wrestrict, falsely) on "," + std::string&&
        if (i) eyeFromWorld += ", ", clipFromEye += ", ";
        eyeFromWorld += std::to_string(glm::value_ptr(lookAt)[i]);
        clipFromEye += std::to_string(glm::value_ptr(projection)[i]);
    }
    const std::string matrices = writeTemp("matrices.json", R"({"camera": {"eyeFromWorld": [)" + eyeFromWorld +
                                                                 R"(], "clipFromEye": [)" + clipFromEye +
                                                                 R"(]}, "meshes": [{"source": "sphere:1000"}]})");
    const Scene m = loadSceneJson(matrices, 64, 48);
    ASSERT_TRUE(m.camera && m.camera->matrices);
    const View given = validateScene(m, o);
    EXPECT_TRUE(given.perspective);
    EXPECT_NEAR(given.near, 1.0f, 1e-4f);
    EXPECT_NEAR(given.far, 10.0f, 1e-3f);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(given.eyeFromWorld[c][r], lookAt[c][r], 1e-6f);

    const auto refused = [&](const std::string& name, const std::string& camera, const std::string& message) {
        const std::string path = writeTemp(name, R"({"camera": )" + camera + R"(, "meshes": [{"source": "sphere:10"}]})");
        EXPECT_TRUE(mentions(errorOf([&] { loadSceneJson(path, 64, 48); }), {path, message})) << camera;
    };
    refused("bad1.json", R"({"eye": [0, 0, 5], "target": [0, 0, 0], "projection": "fisheye"})",
            R"(camera.projection: "fisheye" is neither "perspective" nor "orthographic")");
    refused("bad2.json", R"({"eye": [0, 0, 5], "target": [0, 0, 0], "height": 2})", "camera.height: is for");
    refused("bad3.json", R"({"eye": [0, 0, 5], "target": [0, 0, 0], "projection": "orthographic", "fovy": 30})",
            "camera.fovy: is for perspective cameras");
    refused("bad4.json", R"({"eyeFromWorld": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]})",
            R"(missing key "clipFromEye")");
    refused("bad5.json", R"({"eyeFromWorld": [1, 0, 0], "clipFromEye": [1, 0, 0]})", "camera.eyeFromWorld: expected 16 numbers");
    refused("bad6.json", R"({"eyeFromWorld": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], "clipFromEye": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], "eye": [0, 0, 1]})",
            "camera.eye: unknown key (expected one of: eyeFromWorld, clipFromEye)");
}

TEST(SceneJson, UpperCaseExtensionGoesThroughLoadScene)
{
    const std::string path = writeTemp("UPPER.JSON", R"({"meshes": [{"source": "torus:100"}]})");
    const Scene s = loadScene(path, 64, 48);
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].name, "torus:100");
}

TEST(SceneJson, SyntaxErrorsGiveTheByteOffset)
{
    const std::string path = writeTemp("syntax.json", "{\n  \"meshes\": [\n    {\"source\": \"sphere:10\",}\n  ]\n}\n");
    const std::string message = errorOf([&] { loadSceneJson(path, 64, 48); });
    // The stray '}' is at 0-based byte 43 (line 3, column 28).
    EXPECT_TRUE(mentions(message, {path + ": byte 43: ", "parse error at line 3, column 28"}));

    const std::string empty = writeTemp("empty.json", "");
    EXPECT_TRUE(mentions(errorOf([&] { loadSceneJson(empty, 64, 48); }), {empty + ": byte 0: "}));
    const std::string missing = sourcePath("tests/data/no_such_scene.json");
    EXPECT_TRUE(mentions(errorOf([&] { loadSceneJson(missing, 64, 48); }), {missing + ": cannot open"}));
}

TEST(SceneJson, ContentErrorsNameTheJsonPath)
{
    const std::string obj = sourcePath("tests/data/quad_and_triangle.obj");
    struct Case {
        const char* name;
        std::string text;
        std::string what;
    };
    const Case cases[] = {
        {"array.json", "[1, 2]", "scene: expected an object, got array"},
        {"no_meshes.json", "{}", "scene: missing key \"meshes\""},
        {"empty_meshes.json", R"({"meshes": []})", "meshes: expected a non-empty array"},
        {"top_key.json", R"({"mesh": [], "meshes": [{"source": "sphere:10"}]})",
         "mesh: unknown key (expected one of: camera, lights, background, meshes)"},
        {"material_key.json", R"({"meshes": [{"source": "sphere:10"}, {"source": "sphere:10", "material": {"kdd": 1}}]})",
         "meshes[1].material.kdd: unknown key"},
        {"kd_count.json", R"({"meshes": [{"source": "sphere:10"}, {"source": "sphere:10"},
            {"source": "sphere:10", "material": {"kd": [1, 2]}}]})",
         "meshes[2].material.kd: expected a number or 3 numbers"},
        {"kd_type.json", R"({"meshes": [{"source": "sphere:10", "material": {"kd": [1, "a", 2]}}]})",
         "meshes[0].material.kd[1]: expected a number, got string"},
        {"kd_negative.json", R"({"meshes": [{"source": "sphere:10", "material": {"kd": -1}}]})",
         "meshes[0].material.kd: must not be negative"},
        {"duplicate_top.json", R"({"meshes": [{"source": "sphere:10"}], "meshes": [{"source": "sphere:20"}]})",
         "meshes: duplicate key (each key may appear once per object)"},
        {"duplicate_kd.json", R"({"background": [0, 0.5, 1], "meshes": [{"source": "sphere:10", "material": {"n": 8}},
            {"source": "sphere:10", "material": {"kd": 1, "ks": [0, 0, 0], "kd": 0.5}}]})",
         "meshes[1].material.kd: duplicate key"},
        {"duplicate_light.json", R"({"lights": {"point": [{"position": [0, 0, 0]}, {"position": [1, 1, 1], "c1": 1, "c1": 2}]},
            "meshes": [{"source": "sphere:10"}]})",
         "lights.point[1].c1: duplicate key"},
        {"n.json", R"({"meshes": [{"source": "sphere:10", "material": {"n": 0.5}}]})", "meshes[0].material.n: must be in [1, 1e6]"},
        {"huge.json", R"({"meshes": [{"source": "sphere:10", "material": {"ks": 1e39}}]})",
         "meshes[0].material.ks: number is not finite in single precision"},
        {"shading.json", R"({"meshes": [{"source": "sphere:10", "shading": "smooth"}]})",
         "meshes[0].shading: expected \"flat\", \"gouraud\" or \"phong\", got \"smooth\""},
        {"shading_type.json", R"({"meshes": [{"source": "sphere:10", "shading": 2}]})",
         "meshes[0].shading: expected a string, got number"},
        {"crease.json", R"({"meshes": [{"source": "sphere:10", "crease": 200}]})", "meshes[0].crease: must be in [0, 180]"},
        {"no_source.json", R"({"meshes": [{"name": "x"}]})", "meshes[0]: missing key \"source\""},
        {"missing_file.json", R"({"meshes": [{"source": "no_such_mesh.ply"}]})",
         "meshes[0].source: " + ::testing::TempDir() + "no_such_mesh.ply: cannot open"},
        {"bad_mesh.json", R"({"meshes": [{"source": ")" + sourcePath("tests/data/bad_index.obj") + R"("}]})",
         "meshes[0].source: " + sourcePath("tests/data/bad_index.obj") + ":5: vertex index 4 is out of range"},
        {"kind.json", R"({"meshes": [{"source": "model.stl"}]})", "meshes[0].source: \"model.stl\" is neither"},
        {"procedural.json", R"({"meshes": [{"source": "sphere:-3"}]})", "meshes[0].source: "},
        {"both.json", R"({"meshes": [{"source": ")" + obj + R"(", "transform": {}, "matrix": []}]})",
         "meshes[0]: give either \"transform\" or \"matrix\""},
        {"matrix.json", R"({"meshes": [{"source": "sphere:10", "matrix": [1, 0, 0]}]})",
         "meshes[0].matrix: expected 16 numbers"},
        {"singular.json", R"({"meshes": [{"source": "sphere:10", "matrix": [1,0,0,0, 0,0,0,0, 0,0,1,0, 0,0,0,1]}]})",
         "meshes[0].matrix: matrix is singular"},
        {"scale.json", R"({"meshes": [{"source": "sphere:10", "transform": {"scale": [1, 0, 1]}}]})",
         "meshes[0].transform.scale: must not be zero"},
        {"rotate.json", R"({"meshes": [{"source": "sphere:10", "transform": {"rotate": {"axis": [0, 0, 0], "degrees": 5}}}]})",
         "meshes[0].transform.rotate.axis: must not be zero"},
        {"rotate_key.json", R"({"meshes": [{"source": "sphere:10", "transform": {"rotate": {"angle": 5}}}]})",
         "meshes[0].transform.rotate.angle: unknown key"},
        {"space.json", R"({"lights": {"point": [{"position": [0, 0, 0], "space": "world2"}]}, "meshes": [{"source": "sphere:10"}]})",
         "lights.point[0].space: expected \"world\" or \"eye\", got \"world2\""},
        {"position.json", R"({"lights": {"point": [{"intensity": 1}]}, "meshes": [{"source": "sphere:10"}]})",
         "lights.point[0]: missing key \"position\""},
        {"direction.json", R"({"lights": {"directional": [{"direction": [0, 0, 0]}]}, "meshes": [{"source": "sphere:10"}]})",
         "lights.directional[0].direction: must not be zero"},
        {"atten.json", R"({"lights": {"point": [{"position": [0, 0, 0], "c1": 0}]}, "meshes": [{"source": "sphere:10"}]})",
         "lights.point[0]: c1, c2 and c3 are all zero"},
        {"lights_type.json", R"({"lights": {"point": {}}, "meshes": [{"source": "sphere:10"}]})",
         "lights.point: expected an array of point lights"},
        {"camera.json", R"({"camera": {"eye": [0, 0, 1]}, "meshes": [{"source": "sphere:10"}]})",
         "camera: missing key \"target\""},
        {"camera_up.json", R"({"camera": {"eye": [0, 0, 1], "target": [0, 0, 0], "up": [0, 0, 2]}, "meshes": [{"source": "sphere:10"}]})",
         "camera.up: is zero or parallel to the view direction"},
        {"camera_far.json", R"({"camera": {"eye": [0, 0, 1], "target": [0, 0, 0], "near": 2, "far": 1}, "meshes": [{"source": "sphere:10"}]})",
         "camera: far (1.000000) must be greater than near (2.000000)"},
        {"fovy.json", R"({"camera": {"eye": [0, 0, 1], "target": [0, 0, 0], "fovy": 180}, "meshes": [{"source": "sphere:10"}]})",
         "camera.fovy: must be in (0, 180) degrees"},
        {"background.json", R"({"background": "black", "meshes": [{"source": "sphere:10"}]})",
         "background: expected a number or 3 numbers"},
    };
    for (const Case& c : cases) {
        const std::string path = writeTemp(c.name, c.text);
        EXPECT_TRUE(mentions(errorOf([&] { loadSceneJson(path, 64, 48, kAnyPath); }), {path + ": " + c.what})) << c.name;
    }
}

TEST(SceneJson, NumberOverflowIsAnError)
{
    // JSON itself cannot say NaN; a literal beyond double range is refused by the parser.
    const std::string path = writeTemp("overflow.json", R"({"background": 1e400, "meshes": [{"source": "sphere:10"}]})");
    EXPECT_TRUE(mentions(errorOf([&] { loadSceneJson(path, 64, 48); }), {path + ": ", "1e400"}));
}

// nlohmann gives a number overflow no position; the message names the value's
// JSON path instead.
TEST(SceneJson, NumberOverflowNamesItsJsonPath)
{
    const std::string path = writeTemp("overflow_path.json",
                                       R"({"meshes": [{"source": "sphere:10"}, {"source": "torus:10", "crease": -1e400}]})");
    EXPECT_TRUE(mentions(errorOf([&] { loadSceneJson(path, 64, 48); }), {path + ": meshes[1].crease: ", "1e400"}));
    const std::string inArray = writeTemp("overflow_array.json", R"({"meshes": [{"source": "sphere:10"}], "background": [0, 1e999, 0]})");
    EXPECT_TRUE(mentions(errorOf([&] { loadSceneJson(inArray, 64, 48); }), {inArray + ": background[1]: "}));
}

// A scene file needs 6 levels of nesting; deeper JSON is refused with the
// byte offset of the bracket beyond 32 levels (the parser keeps a path per
// open level, so 200k levels took minutes).
TEST(SceneJson, DeepNestingIsAnErrorWithItsByteOffset)
{
    const std::string prefix = R"({"meshes": [{"source": "sphere:10"}], "camera": )";
    const std::string path =
        writeTemp("nested.json", prefix + std::string(200000, '[') + std::string(200000, ']') + "}");
    // The root object is level 1, so the 32nd '[' opens level 33.
    EXPECT_TRUE(mentions(errorOf([&] { loadSceneJson(path, 64, 48); }),
                         {path + ": byte " + std::to_string(prefix.size() + 31) + ": JSON nested deeper than 32 levels"}));
    // Brackets inside strings do not count.
    const std::string quoted = writeTemp("quoted.json", R"({"meshes": [{"source": "sphere:10", "name": ")" +
                                                            std::string(100, '[') + R"("}]})");
    EXPECT_EQ(loadSceneJson(quoted, 64, 48).meshes.at(0).name, std::string(100, '['));
}

// Duplicate keys are found with a set: an object with 200k keys (a 3 MB file)
// took minutes with the linear search. 20k keys keep the test fast.
TEST(SceneJson, AnObjectWithVeryManyKeysIsAnErrorQuickly)
{
    std::string text = R"({"meshes": [{"source": "sphere:10"}])";
    for (int i = 0; i < 20000; ++i) text += ", \"k" + std::to_string(i) + "\": 1";
    const std::string path = writeTemp("many_keys.json", text + "}");
    EXPECT_TRUE(mentions(errorOf([&] { loadSceneJson(path, 64, 48); }), {path + ": k0: unknown key"}));
}

// Only regular files are read: a FIFO would block forever.
TEST(SceneJson, MeshSourceThatIsAFifoIsAnError)
{
    const std::string fifo = ::testing::TempDir() + "phongrast_scene_fifo.obj";
    std::filesystem::remove(fifo);
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    const std::string path = writeTemp("fifo_source.json", R"({"meshes": [{"source": ")" + fifo + R"("}]})");
    EXPECT_TRUE(mentions(errorOf([&] { loadSceneJson(path, 64, 48, kAnyPath); }),
                         {path + ": meshes[0].source: " + fifo + ": is not a regular file"}));
    std::filesystem::remove(fifo);
}

// Directions are normalised in double: huge and tiny ones keep their
// direction instead of becoming zero (inf length) or being refused as zero.
TEST(SceneJson, HugeAndTinyDirectionsAreNormalised)
{
    const std::string path = writeTemp("extreme_directions.json", R"({"meshes": [{"source": "sphere:10",
      "transform": {"rotate": {"axis": [0, 0, 1e-30], "degrees": 90}}}],
      "lights": {"directional": [{"direction": [3e38, 3e38, 0]}, {"direction": [0, 1e-30, 0]}]}})");
    const Scene s = loadSceneJson(path, 64, 48);
    ASSERT_TRUE(s.lighting.has_value());
    ASSERT_EQ(s.lighting->directionals.size(), 2u);
    expectNear(s.lighting->directionals[0].towardsLight, glm::normalize(glm::vec3(1, 1, 0)));
    EXPECT_EQ(s.lighting->directionals[1].towardsLight, glm::vec3(0, 1, 0));
    expectNear(glm::vec3(s.meshes.at(0).model * glm::vec4(1, 0, 0, 0)), {0, 1, 0});
}
