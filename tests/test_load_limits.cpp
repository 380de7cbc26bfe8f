// The scene-wide budget (LoadLimits) and the in-memory entry points: a scene
// is refused, with a message naming the budget and the source that broke it,
// before the geometry that would pass the budget is made, however it is
// assembled (procedural sources, a mesh file listed many times, glTF nodes
// sharing one mesh); bytes in memory load as the same file would.
#include "error_matchers.h"
#include "gltf_writer.h"

#include "phongrast/error.h"
#include "phongrast/load_scene.h"
#include "phongrast/procedural.h"
#include "scene/load_context.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

using namespace phongrast;
using phongrast::testing::errorOf;
using phongrast::testing::mentions;

namespace {

std::string dataPath(const std::string& name) { return std::string(PHONGRAST_SOURCE_DIR) + "/tests/data/" + name; }

std::string readBytes(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A directory of the test's own, emptied first.
std::filesystem::path testDir()
{
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                      ("phongrast_limits_" + std::string(info->test_suite_name()) + "_" + info->name());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

std::string write(const std::filesystem::path& path, const std::string& bytes)
{
    std::ofstream(path, std::ios::binary) << bytes;
    return path.string();
}

LoadOptions withTriangles(std::uint64_t n)
{
    LoadOptions o;
    o.limits.maxTriangles = n;
    return o;
}

double secondsOf(const std::function<void()>& f)
{
    const auto start = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

// The budget asks for a procedural mesh's counts before making it: they must
// be the mesh's own, to the vertex.
TEST(LoadLimits, ProceduralCountsAreThoseOfTheMeshes)
{
    for (long long n : {1LL, 2LL, 3LL, 7LL, 10LL, 99LL, 1000LL, 10000LL, 123457LL})
        for (const char* kind : {"sphere", "torus", "quads"}) {
            const std::string name = std::string(kind) + ":" + std::to_string(n);
            const std::optional<GeometryCount> count = proceduralCount(name);
            ASSERT_TRUE(count) << name;
            const Mesh m = makeProceduralScene(name, 64, 48)->meshes.at(0);
            EXPECT_EQ(count->vertices, m.positions.size()) << name;
            EXPECT_EQ(count->normals, m.normals.size()) << name;
            EXPECT_EQ(count->triangles, m.triangles.size()) << name;
        }
    EXPECT_FALSE(proceduralCount("model.obj"));
    EXPECT_TRUE(mentions(errorOf([] { proceduralCount("sphere:0"); }), {"procedural scene 'sphere:0'"}));
}

// Issue 17, item 4: a 244-byte scene of eight "sphere:20000000" needed ~4 GB.
// Each sphere has 20,007,728 triangles: the fifth passes the default budget
// of 100M, and the scene is refused before the first is made (the CLI test
// Cli.BudgetsRefuseBeforeAllocating checks that under a 1 GB ulimit).
TEST(LoadLimits, EightHugeProceduralSourcesAreRefusedBeforeAnyIsMade)
{
    const std::filesystem::path dir = testDir();
    std::string meshes;
    for (int i = 0; i < 8; ++i) meshes += std::string(i ? ", " : "") + R"({"source": "sphere:20000000"})";
    const std::string path = write(dir / "eight.json", R"({"meshes": [)" + meshes + "]}");
    std::string message;
    const double seconds = secondsOf([&] { message = errorOf([&] { loadSceneJson(path, 64, 48); }); });
    EXPECT_TRUE(mentions(message, {path + ": meshes[4].source: sphere:20000000: 20007728 triangles would bring the "
                                          "scene to 100038640, beyond its budget of 100000000 triangles "
                                          "(LoadLimits::maxTriangles, --max-triangles)"}));
    EXPECT_LT(seconds, 1.0) << "one sphere:20000000 takes seconds to make";

    // The same counting with a budget of 50000: sphere:10000 has 10200
    // triangles, the fifth passes it.
    std::string small;
    for (int i = 0; i < 8; ++i) small += std::string(i ? ", " : "") + R"({"source": "sphere:10000"})";
    const std::string smallPath = write(dir / "small.json", R"({"meshes": [)" + small + "]}");
    EXPECT_TRUE(mentions(errorOf([&] { loadSceneJson(smallPath, 64, 48, withTriangles(50000)); }),
                         {smallPath + ": meshes[4].source: sphere:10000: 10200 triangles would bring the scene to "
                                      "51000, beyond its budget of 50000 triangles"}));
    EXPECT_EQ(loadSceneJson(smallPath, 64, 48, withTriangles(8 * 10200)).meshes.size(), 8u);
    // And a procedural scene of its own.
    EXPECT_TRUE(mentions(errorOf([] { loadScene("torus:5000", 64, 48, withTriangles(4899)); }),
                         {"torus:5000: 4900 triangles", "beyond its budget of 4899 triangles"}));
}

// Issue 17, item 4: one mesh file listed many times. Each listing loads (the
// file is small); the budget is the scene's, so the listing that passes it
// is refused, by its JSON path, before its geometry is made.
TEST(LoadLimits, OneMeshFileListedManyTimesIsRefused)
{
    const std::filesystem::path dir = testDir();
    write(dir / "tetra.ply", readBytes(dataPath("tetra_le.ply"))); // 4 vertices, 4 triangles
    write(dir / "quads.obj", readBytes(dataPath("quad_and_triangle.obj"))); // 7 vertices, 3 triangles
    std::string meshes;
    for (int i = 0; i < 10; ++i) meshes += std::string(i ? ", " : "") + R"({"source": "tetra.ply"})";
    const std::string path = write(dir / "many.json", R"({"meshes": [)" + meshes + "]}");
    EXPECT_TRUE(mentions(errorOf([&] { loadSceneJson(path, 64, 48, withTriangles(30)); }),
                         {path + ": meshes[7].source: " + (dir / "tetra.ply").string() +
                              ":4 (the counts of the header): 3 triangles would bring the scene to 31, beyond its budget "
                              "of 30 triangles (LoadLimits::maxTriangles, --max-triangles)"}));
    EXPECT_EQ(loadSceneJson(path, 64, 48, withTriangles(40)).meshes.size(), 10u);

    // Vertices, in an OBJ (checked per statement, on the line that passes).
    std::string objs;
    for (int i = 0; i < 5; ++i) objs += std::string(i ? ", " : "") + R"({"source": "quads.obj"})";
    const std::string objPath = write(dir / "objs.json", R"({"meshes": [)" + objs + "]}");
    LoadOptions vertices;
    vertices.limits.maxVertices = 30; // 4 files of 7
    EXPECT_TRUE(mentions(errorOf([&] { loadSceneJson(objPath, 64, 48, vertices); }),
                         {objPath + ": meshes[4].source: " + (dir / "quads.obj").string() + ":",
                          "vertices would bring the scene to 31, beyond its budget of 30 vertices (LoadLimits::maxVertices)"}));

    // Bytes: 12 per position, normal and triangle of each tetrahedron, plus
    // the scene file and the tetrahedron's file while it loads.
    const std::uint64_t per = countOf(loadPly(dataPath("tetra_le.ply"))).bytes();
    const std::uint64_t fileBytes = std::filesystem::file_size(dir / "tetra.ply");
    const std::uint64_t held = std::filesystem::file_size(path) + fileBytes;
    LoadOptions bytes;
    bytes.limits.maxBytes = 4 * per + held - 1; // the fourth tetrahedron does not fit
    EXPECT_TRUE(mentions(errorOf([&] { loadSceneJson(path, 64, 48, bytes); }),
                         {path + ": meshes[3].source: " + (dir / "tetra.ply").string() + ":",
                          std::to_string(per) + " bytes of geometry would bring the scene's memory to " +
                              std::to_string(4 * per + held) + " bytes, beyond its budget of " +
                              std::to_string(bytes.limits.maxBytes) + " bytes (LoadLimits::maxBytes, --max-memory)"}));
    bytes.limits.maxBytes = 10 * per + held;
    EXPECT_EQ(loadSceneJson(path, 64, 48, bytes).meshes.size(), 10u);
    // A file alone beyond the budget is not read.
    LoadOptions tiny;
    tiny.limits.maxBytes = fileBytes - 1;
    EXPECT_TRUE(mentions(errorOf([&] { loadMeshFile((dir / "tetra.ply").string(), tiny); }),
                         {(dir / "tetra.ply").string() + ": a file of " + std::to_string(fileBytes) +
                          " bytes would bring the scene's memory to " + std::to_string(fileBytes)}));
}

// Issue 17, item 3: nodes sharing one mesh were each given a copy; 3000 nodes
// of a 12000-vertex mesh took 3.7 GB. Every instance is now counted from the
// accessors before anything is copied.
TEST(LoadLimits, GltfInstancesAreCountedBeforeAnyIsCopied)
{
    const std::filesystem::path dir = testDir();
    const std::string path = write(dir / "instances.gltf", phongrast::testing::instancedGltf(3000, 1002)); // 3000 x 1000 triangles
    EXPECT_TRUE(mentions(errorOf([&] { loadGltf(path, withTriangles(2'999'999)); }),
                         {path + ": 3000 mesh instances (nodes with a mesh): 3000000 triangles would bring the scene to "
                                 "3000000, beyond its budget of 2999999 triangles (LoadLimits::maxTriangles, "
                                 "--max-triangles)"}));
    const std::vector<Mesh> meshes = loadGltf(path, withTriangles(3'000'000));
    ASSERT_EQ(meshes.size(), 3000u);
    for (std::size_t i = 0; i < meshes.size(); i += 999) {
        EXPECT_EQ(meshes[i].triangles.size(), 1000u);
        EXPECT_EQ(meshes[i].positions.size(), 4u);
        EXPECT_EQ(meshes[i].model * glm::vec4(0, 0, 0, 1), glm::vec4(float(i), 0, 0, 1)) << i;
    }
    EXPECT_EQ(meshes[0].triangles, meshes[2999].triangles); // copies of one read

    // With the default budget: 3000 instances of 40000 triangles, in a file
    // of about 175 KB, are 120M triangles, refused at once (a copy of each
    // would take 1.5 GB and seconds).
    const std::string big = write(dir / "big_instances.gltf", phongrast::testing::instancedGltf(3000, 40002));
    EXPECT_LT(std::filesystem::file_size(big), 200'000u);
    std::string message;
    const double seconds = secondsOf([&] { message = errorOf([&] { loadMeshFile(big); }); });
    EXPECT_TRUE(mentions(message, {big + ": 3000 mesh instances (nodes with a mesh): 120000000 triangles",
                                   "beyond its budget of 100000000 triangles"}));
    EXPECT_LT(seconds, 2.0);
    // The same file through a scene: the JSON path says which source.
    const std::string scene = write(dir / "scene.json", R"({"meshes": [{"source": "big_instances.gltf"}]})");
    EXPECT_TRUE(mentions(errorOf([&] { loadScene(scene, 64, 48); }),
                         {scene + ": meshes[0].source: " + big + ": 3000 mesh instances"}));
}

// A glTF's buffers are held while it loads and count as they are read: many
// buffers naming one big file are refused before the one that passes the
// budget is read.
TEST(LoadLimits, GltfBuffersCountAsTheyAreRead)
{
    const std::filesystem::path dir = testDir();
    write(dir / "big.bin", std::string(100000, '\0'));
    std::string buffers;
    for (int i = 0; i < 20; ++i) buffers += std::string(i ? ", " : "") + R"({"byteLength": 100000, "uri": "big.bin"})";
    const std::string text = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
 "bufferViews": [{"buffer": 19, "byteLength": 36}], "buffers": [)" + buffers + "]}";
    const std::string path = write(dir / "buffers.gltf", text);
    LoadOptions options;
    options.limits.maxBytes = text.size() + 550'000; // five buffers and a half
    EXPECT_TRUE(mentions(errorOf([&] { loadGltf(path, options); }),
                         {path + ": buffer or image uri: " + (dir / "big.bin").string() +
                              ": a file of 100000 bytes would bring the scene's memory to " +
                              std::to_string(text.size() + 600'000) + " bytes, beyond its budget of " +
                              std::to_string(options.limits.maxBytes) + " bytes"}));
    // The buffers, the geometry and what its one mesh costs a frame.
    options.limits.maxBytes = text.size() + 2'000'000 + 36 * 2 + kFrameBytesPerMesh;
    EXPECT_EQ(loadGltf(path, options).size(), 1u);
}

// Many meshes of a face each (an OBJ of one group per face) cost a frame far
// more than their geometry: they are counted at kFrameBytesPerMesh each.
TEST(LoadLimits, ManySmallMeshesCountWhatAFrameGivesEachMesh)
{
    std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (int i = 0; i < 200; ++i) obj += "g part" + std::to_string(i) + "\nf 1 2 3\n";
    LoadOptions options;
    options.limits.maxBytes = 100 * kFrameBytesPerMesh; // the geometry alone is ~10 KB
    EXPECT_TRUE(mentions(errorOf([&] { loadMeshFromMemory(obj, "parts.obj", nullptr, options); }),
                         {"parts.obj (200 meshes, one per group and material)", "--max-memory"}));
    options.limits.maxBytes = 300 * kFrameBytesPerMesh;
    EXPECT_EQ(loadMeshFromMemory(obj, "parts.obj", nullptr, options).size(), 200u);
}

// ---- from memory --------------------------------------------------------------

TEST(LoadFromMemory, EveryFormatLoadsAsItsFileDoes)
{
    for (const char* name : {"quad_and_triangle.obj", "split_normals.obj", "tetra_ascii.ply", "tetra_le.ply",
                             "tetra_be.ply", "hierarchy.gltf"}) {
        const std::vector<Mesh> fromFile = loadMeshFile(dataPath(name));
        const std::vector<Mesh> fromMemory = loadMeshFromMemory(readBytes(dataPath(name)), name);
        ASSERT_EQ(fromFile.size(), fromMemory.size()) << name;
        for (std::size_t i = 0; i < fromFile.size(); ++i) {
            EXPECT_EQ(fromFile[i].name, fromMemory[i].name) << name;
            EXPECT_EQ(fromFile[i].positions, fromMemory[i].positions) << name;
            EXPECT_EQ(fromFile[i].normals, fromMemory[i].normals) << name;
            EXPECT_EQ(fromFile[i].triangles, fromMemory[i].triangles) << name;
            EXPECT_EQ(fromFile[i].model, fromMemory[i].model) << name;
        }
    }
    // The name gives the format (any case) and begins every message.
    EXPECT_EQ(loadMeshFromMemory(readBytes(dataPath("tetra_be.ply")), "models/T.PLY").at(0).name, "T.PLY");
    EXPECT_TRUE(mentions(errorOf([] { loadMeshFromMemory("v 0 0 0\nv 1 0 x\n", "held.obj"); }),
                         {"held.obj:2: bad vertex position 'x'"}));
    EXPECT_TRUE(mentions(errorOf([] { loadMeshFromMemory("ply\n", "mem/held.ply"); }), {"mem/held.ply:"}));
    EXPECT_TRUE(mentions(errorOf([] { loadMeshFromMemory("solid x", "held.stl"); }),
                         {"held.stl: unknown mesh file type '.stl'"}));
    EXPECT_TRUE(mentions(errorOf([] { loadSceneFromMemory("{}", "held.txt", 64, 48); }), {"held.txt: neither"}));
    const Scene s = loadSceneFromMemory(readBytes(dataPath("tetra_ascii.ply")), "t.ply", 64, 48);
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_FALSE(s.camera);
}

// The resolver is the only way to other files, and it is asked for paths
// joined to the directory of the naming file's name.
TEST(LoadFromMemory, ReferencedFilesComeFromTheResolver)
{
    std::map<std::string, std::string> files{{"scenes/meshes/tetra.ply", readBytes(dataPath("tetra_le.ply"))},
                                             {"scenes/tri.bin", std::string(36, '\0')}};
    // One triangle at (0,0,0), (1,0,0), (0,1,0).
    const float tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    files["scenes/tri.bin"].assign(reinterpret_cast<const char*>(tri), sizeof tri);
    files["scenes/tri.gltf"] = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
 "bufferViews": [{"buffer": 0, "byteLength": 36}], "buffers": [{"byteLength": 36, "uri": "tri.bin"}]})";
    std::vector<std::string> asked;
    const FileResolver resolver = [&](const std::string& path) {
        asked.push_back(path);
        const auto it = files.find(path);
        if (it == files.end()) throw Error(path + ": no such file in the test's map");
        return it->second;
    };
    const std::string json = R"({"meshes": [{"source": "meshes/tetra.ply"}, {"source": "./tri.gltf"},
                                           {"source": "sphere:10"}]})";
    const Scene scene = loadSceneFromMemory(json, "scenes/a.json", 64, 48, resolver);
    ASSERT_EQ(scene.meshes.size(), 3u);
    EXPECT_EQ(scene.meshes[0].triangles.size(), 4u);
    EXPECT_EQ(scene.meshes[1].positions.at(1), glm::vec3(1, 0, 0));
    EXPECT_EQ(asked, (std::vector<std::string>{"scenes/meshes/tetra.ply", "scenes/tri.gltf", "scenes/tri.bin"}));

    // The resolver's error, with the place that named the file.
    EXPECT_TRUE(mentions(errorOf([&] { loadSceneFromMemory(R"({"meshes": [{"source": "gone.obj"}]})", "scenes/b.json",
                                                           64, 48, resolver); }),
                         {"scenes/b.json: meshes[0].source: scenes/gone.obj: no such file in the test's map"}));
    // Without a resolver, only data URIs and procedural sources are reachable.
    EXPECT_TRUE(mentions(errorOf([&] { loadMeshFromMemory(files["scenes/tri.gltf"], "tri.gltf"); }),
                         {"tri.gltf: cannot load glTF: ", "tri.bin: no FileResolver was given"}));
    EXPECT_EQ(loadSceneFromMemory(R"({"meshes": [{"source": "torus:100"}]})", "c.json", 64, 48).meshes.size(), 1u);

    // Paths out of the naming file's directory are refused before the
    // resolver is asked; allowed, it gets them normalised.
    asked.clear();
    const std::string out = R"({"meshes": [{"source": "../meshes/tetra.ply"}]})";
    EXPECT_TRUE(mentions(errorOf([&] { loadSceneFromMemory(out, "scenes/sub/c.json", 64, 48, resolver); }),
                         {"scenes/sub/c.json: meshes[0].source: \"../meshes/tetra.ply\" climbs out of the directory of "
                          "scenes/sub/c.json (refused; LoadOptions::allowAnyPath or --allow-any-path allows it)"}));
    EXPECT_TRUE(mentions(errorOf([&] { loadSceneFromMemory(R"({"meshes": [{"source": "/etc/x.obj"}]})", "c.json", 64,
                                                           48, resolver); }),
                         {"c.json: meshes[0].source: \"/etc/x.obj\" is an absolute path (refused"}));
    EXPECT_TRUE(asked.empty());
    LoadOptions any;
    any.allowAnyPath = true;
    EXPECT_EQ(loadSceneFromMemory(out, "scenes/sub/c.json", 64, 48, resolver, any).meshes.size(), 1u);
    EXPECT_EQ(asked, std::vector<std::string>{"scenes/meshes/tetra.ply"});

    // What the resolver returns counts against the budget.
    const std::string tetra = R"({"meshes": [{"source": "meshes/tetra.ply"}]})";
    LoadOptions small;
    small.limits.maxBytes = tetra.size() + 100;
    EXPECT_TRUE(mentions(errorOf([&] { loadSceneFromMemory(tetra, "scenes/a.json", 64, 48, resolver, small); }),
                         {"scenes/a.json: meshes[0].source: scenes/meshes/tetra.ply: a file of ",
                          "beyond its budget of " + std::to_string(small.limits.maxBytes) + " bytes"}));
}
