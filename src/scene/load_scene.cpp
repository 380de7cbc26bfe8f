// Dispatch for `phongrast render SCENE`: procedural names first, then by file
// extension (case-insensitive). A mesh file makes a scene without camera and
// lights, so the quick-look camera and lighting of BENCH_SCENES.md apply.
#include "phongrast/load_scene.h"

#include "phongrast/error.h"
#include "phongrast/procedural.h"
#include "scene/text_reader.h"

namespace phongrast {

std::vector<Mesh> loadMeshFile(const std::string& path)
{
    const std::string ext = lowerExtension(path);
    if (ext == ".obj") return {loadObj(path)};
    if (ext == ".ply") return {loadPly(path)};
    if (ext == ".gltf" || ext == ".glb") return loadGltf(path);
    throw Error(path + ": unknown mesh file type '" + ext + "' (expected .obj, .ply, .gltf or .glb)");
}

Scene loadScene(const std::string& scene, int width, int height)
{
    if (std::optional<Scene> procedural = makeProceduralScene(scene, width, height)) return std::move(*procedural);
    const std::string ext = lowerExtension(scene);
    if (ext == ".json") return loadSceneJson(scene, width, height);
    if (ext == ".obj" || ext == ".ply" || ext == ".gltf" || ext == ".glb") {
        Scene s;
        s.meshes = loadMeshFile(scene);
        return s;
    }
    throw Error("'" + scene + "' is neither a procedural scene (sphere:N, torus:N, quads:K) nor a .json, .obj, .ply, "
                ".gltf or .glb file");
}

} // namespace phongrast
