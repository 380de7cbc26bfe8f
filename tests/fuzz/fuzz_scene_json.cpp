// JSON scene files through loadSceneFromMemory (tests/fuzz/README.md). The
// scene is named "scenes/fuzz.json"; its sources may be procedural or the
// resolver's three files, scenes/a.obj, scenes/b.ply and scenes/c.gltf (any
// other path does not exist, and paths out of scenes/ are refused before the
// resolver is asked, which the harness checks). What loads is validated as
// a frame would (camera, lights) and drawn small.
#include "fuzz_common.h"

#include <cstddef>
#include <cstdint>
#include <map>

namespace {

const std::map<std::string, std::string>& files()
{
    static const std::map<std::string, std::string> f{
        {"scenes/a.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 4//1\n"},
        {"scenes/b.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                         "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
                         "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n4 0 2 3 1\n"},
        {"scenes/c.gltf",
         R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0, "scale": [2, 2, 2]}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
 "bufferViews": [{"buffer": 0, "byteLength": 36}],
 "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})"},
    };
    return f;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace phongrast;
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    const FileResolver resolver = [](const std::string& path) {
        if (path.rfind("scenes/", 0) != 0) fuzz::finding("the resolver was asked for '" + path + "', outside scenes/");
        const auto it = files().find(path);
        if (it == files().end()) throw Error(path + ": no such file");
        return it->second;
    };
    Scene scene;
    try {
        scene = loadSceneFromMemory(bytes, "scenes/fuzz.json", 64, 48, resolver, fuzz::loadOptions());
    } catch (const Error&) {
        return 0;
    }
    if (scene.meshes.empty()) fuzz::finding("a scene without meshes loaded");
    fuzz::checkMeshes(scene.meshes);
    try {
        RenderOptions o;
        o.width = 64;
        o.height = 48;
        validateScene(scene, o);
    } catch (const Error&) {
        return 0;
    }
    fuzz::drawSmall(scene);
    return 0;
}
