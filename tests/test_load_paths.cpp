// Which files a scene may read (load_scene.h): glTF buffer and image URIs and
// JSON mesh sources resolve inside the directory of the file naming them.
// An absolute path, a ".." that climbs out or a symbolic link that leads out
// is refused, naming the file, the reference and the option that allows it;
// LoadOptions::allowAnyPath allows them; a subdirectory is fine.
//
// The tree each test works in:
//   root/scene/            scene files, model.gltf, inside.bin, sub/inside.obj, sub/inside.bin
//   root/scene/link.obj    -> ../outside/secret.obj
//   root/scene/link.bin    -> ../outside/secret.bin
//   root/scene/linkdir     -> ../outside
//   root/scene/back        -> .  (a link that stays inside)
//   root/outside/          secret.obj, secret.bin, secret.png
#include "error_matchers.h"

#include "phongrast/error.h"
#include "phongrast/load_scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace phongrast;
using phongrast::testing::errorOf;
using phongrast::testing::mentions;
namespace fs = std::filesystem;

namespace {

const char* const kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

std::string triangleBin()
{
    const float tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    return std::string(reinterpret_cast<const char*>(tri), sizeof tri);
}

// A .gltf of one triangle whose buffer is `uri`, with an image `image`
// (not decoded: images are read and ignored) when given.
std::string gltfWithBuffer(const std::string& uri, const std::string& image = "")
{
    return R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
 "bufferViews": [{"buffer": 0, "byteLength": 36}],
 "buffers": [{"byteLength": 36, "uri": ")" + uri + R"("}])" +
           (image.empty() ? "" : R"(, "images": [{"uri": ")" + image + R"("}])") + "}";
}

class LoadPaths : public ::testing::Test {
protected:
    void SetUp() override
    {
        root = fs::path(::testing::TempDir()) /
               ("phongrast_paths_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(root);
        scene = root / "scene";
        outside = root / "outside";
        fs::create_directories(scene / "sub");
        fs::create_directories(outside);
        write(outside / "secret.obj", kTriangleObj);
        write(outside / "secret.bin", triangleBin());
        write(outside / "secret.png", "not an image");
        write(scene / "sub" / "inside.obj", kTriangleObj);
        write(scene / "sub" / "inside.bin", triangleBin());
        write(scene / "inside.bin", triangleBin());
        fs::create_symlink("../outside/secret.obj", scene / "link.obj");
        fs::create_symlink("../outside/secret.bin", scene / "link.bin");
        fs::create_directory_symlink("../outside", scene / "linkdir");
        fs::create_directory_symlink(".", scene / "back");
    }
    void TearDown() override { fs::remove_all(root); }

    static std::string write(const fs::path& path, const std::string& bytes)
    {
        std::ofstream(path, std::ios::binary) << bytes;
        return path.string();
    }

    std::string sceneWithSource(const std::string& name, const std::string& source) const
    {
        return write(scene / name, R"({"meshes": [{"source": ")" + source + R"("}]})");
    }

    fs::path root, scene, outside;
};

const LoadOptions kAnyPath{.allowAnyPath = true};

} // namespace

TEST_F(LoadPaths, JsonSourcesStayInTheSceneDirectory)
{
    struct Case {
        const char* file;
        std::string source;
        std::string why;
    };
    const Case refused[] = {
        {"absolute.json", (outside / "secret.obj").string(), "is an absolute path"},
        {"up.json", "../outside/secret.obj", "climbs out of the directory of "},
        {"up_and_back.json", "sub/../../outside/secret.obj", "climbs out of the directory of "},
        {"link.json", "link.obj", "leads out of the directory of "},
        {"linkdir.json", "linkdir/secret.obj", "leads out of the directory of "},
    };
    for (const Case& c : refused) {
        const std::string path = sceneWithSource(c.file, c.source);
        EXPECT_TRUE(mentions(errorOf([&] { loadSceneJson(path, 64, 48); }),
                             {path + ": meshes[0].source: \"" + c.source + "\" " + c.why,
                              "(refused; LoadOptions::allowAnyPath or --allow-any-path allows it)"}))
            << c.file;
        EXPECT_EQ(loadSceneJson(path, 64, 48, kAnyPath).meshes.size(), 1u) << c.file;
        EXPECT_EQ(loadScene(path, 64, 48, kAnyPath).meshes.at(0).name, fs::path(c.source).filename().string()) << c.file;
    }
    for (const char* inside : {"sub/inside.obj", "./sub/inside.obj", "sub/../sub/inside.obj", "back/sub/inside.obj"}) {
        const std::string path = sceneWithSource("inside.json", inside);
        const Scene s = loadSceneJson(path, 64, 48);
        ASSERT_EQ(s.meshes.size(), 1u) << inside;
        EXPECT_EQ(s.meshes[0].triangles.size(), 1u) << inside;
    }
}

TEST_F(LoadPaths, GltfBuffersStayInTheFileDirectory)
{
    struct Case {
        const char* file;
        std::string uri;
        std::string shown; // the URI as the message quotes it (percent-decoded)
        std::string why;
    };
    const Case refused[] = {
        {"absolute.gltf", (outside / "secret.bin").string(), (outside / "secret.bin").string(), "is an absolute path"},
        {"up.gltf", "../outside/secret.bin", "../outside/secret.bin", "climbs out of the directory of "},
        {"encoded.gltf", "..%2Foutside%2Fsecret.bin", "../outside/secret.bin", "climbs out of the directory of "},
        {"link.gltf", "link.bin", "link.bin", "leads out of the directory of "},
        {"linkdir.gltf", "linkdir/secret.bin", "linkdir/secret.bin", "leads out of the directory of "},
    };
    for (const Case& c : refused) {
        const std::string path = write(scene / c.file, gltfWithBuffer(c.uri));
        const std::string why = c.why.back() == ' ' ? c.why + path : c.why; // "... the directory of FILE"
        EXPECT_TRUE(mentions(errorOf([&] { loadGltf(path); }),
                             {path + ": buffer or image uri: \"" + c.shown + "\" " + why,
                              "(refused; LoadOptions::allowAnyPath or --allow-any-path allows it)"}))
            << c.file;
        const std::vector<Mesh> allowed = loadGltf(path, kAnyPath);
        ASSERT_EQ(allowed.size(), 1u) << c.file;
        EXPECT_EQ(allowed[0].positions.at(2), glm::vec3(0, 1, 0)) << c.file;
    }
    for (const char* inside : {"inside.bin", "sub/inside.bin", "sub/../inside.bin", "back/inside.bin"})
        EXPECT_EQ(loadGltf(write(scene / "inside.gltf", gltfWithBuffer(inside))).size(), 1u) << inside;
    // tinygltf also looked in the working directory for a buffer the file's
    // directory lacks; only the file's directory counts now.
    const std::string missing = write(scene / "missing.gltf", gltfWithBuffer("nowhere.bin"));
    EXPECT_TRUE(mentions(errorOf([&] { loadGltf(missing); }), {missing + ": cannot load glTF: ", "nowhere.bin: cannot open"}));
}

// Images are never decoded, but they are read: their URIs follow the same
// rules, and a refused one fails the load (tinygltf only warns about an
// image it cannot read, which stays so for a missing one).
TEST_F(LoadPaths, GltfImagesFollowTheSameRules)
{
    const std::string data = "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA";
    for (const std::string& image : {(outside / "secret.png").string(), std::string("../outside/secret.png")}) {
        const std::string path = write(scene / "image.gltf", gltfWithBuffer(data, image));
        EXPECT_TRUE(mentions(errorOf([&] { loadGltf(path); }), {path + ": buffer or image uri: \"" + image + "\" "}))
            << image;
        EXPECT_EQ(loadGltf(path, kAnyPath).size(), 1u) << image;
    }
    EXPECT_EQ(loadGltf(write(scene / "missing_image.gltf", gltfWithBuffer(data, "textures/none.png"))).size(), 1u);
}

// A glTF named by a scene resolves its buffers against its own directory,
// which must itself be inside the scene's.
TEST_F(LoadPaths, NestedFilesResolveAgainstTheirOwnDirectory)
{
    write(scene / "sub" / "model.gltf", gltfWithBuffer("inside.bin"));
    const std::string path = sceneWithSource("nested.json", "sub/model.gltf");
    EXPECT_EQ(loadSceneJson(path, 64, 48).meshes.size(), 1u);
    write(scene / "sub" / "leaky.gltf", gltfWithBuffer("../../outside/secret.bin"));
    const std::string leaky = sceneWithSource("leaky.json", "sub/leaky.gltf");
    EXPECT_TRUE(mentions(errorOf([&] { loadSceneJson(leaky, 64, 48); }),
                         {leaky + ": meshes[0].source: " + (scene / "sub" / "leaky.gltf").string() +
                          ": buffer or image uri: \"../../outside/secret.bin\" climbs out"}));
    // The file a caller names is read wherever it is.
    EXPECT_EQ(loadMeshFile((outside / "secret.obj").string()).size(), 1u);
    EXPECT_EQ(loadMeshFile((scene / "link.obj").string()).size(), 1u);
}

// OBJ's mtllib is read past, never opened: a path out of the directory is no
// reason to refuse the file.
// An OBJ's mtllib files follow the rules of every file a scene reads: an
// absolute path or one climbing out is refused (a missing file inside is
// only a warning, see test_assets.cpp).
TEST_F(LoadPaths, ObjMaterialLibrariesFollowThePathRules)
{
    const std::string absolute =
        write(scene / "abs.obj", std::string("mtllib ") + (outside / "secret.mtl").string() + "\n" + kTriangleObj);
    EXPECT_TRUE(mentions(errorOf([&] { loadObj(absolute); }), {absolute + ": line 1: mtllib: ", "is an absolute path (refused"}));
    const std::string climbing = write(scene / "up.obj", std::string("mtllib ../outside/x.mtl\n") + kTriangleObj);
    EXPECT_TRUE(mentions(errorOf([&] { loadObj(climbing); }), {climbing + ": line 1: mtllib: ", "refused"}));
    write(outside / "x.mtl", "newmtl m\nKd 1 0 0\n");
    EXPECT_EQ(loadObj(climbing, kAnyPath).triangles.size(), 1u);
}
