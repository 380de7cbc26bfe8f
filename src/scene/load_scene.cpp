// Dispatch for `phongrast render SCENE`: procedural names first, then by file
// extension (case-insensitive). A mesh file makes a scene without camera and
// lights, so the quick-look camera and lighting of BENCH_SCENES.md apply.
//
// Every entry point, from a path or from memory, makes one LoadContext for
// the scene (its budget and its way to other files) and hands the loaders
// the bytes of the file and the name standing for it.
#include "phongrast/load_scene.h"

#include "phongrast/error.h"
#include "phongrast/procedural.h"
#include "scene/load_context.h"
#include "scene/text_reader.h"

namespace phongrast {
namespace {

[[noreturn]] void unknownMeshFile(const std::string& name)
{
    throw Error(name + ": unknown mesh file type '" + lowerExtension(name) + "' (expected .obj, .ply, .gltf or .glb)");
}

// The file at path through one of the loaders, its bytes counted as held
// while it loads.
template <class Load>
auto loadFile(const std::string& path, const LoadOptions& options, const Load& load)
{
    LoadContext context(options, nullptr, false);
    const std::string bytes = context.readTop(path);
    const HeldBytes held(context.budget(), bytes.size());
    return load(std::string_view(bytes), context);
}

// A mesh file's scene: its meshes, and the camera it brings (a glTF's).
Scene sceneOfMeshFile(std::string_view bytes, const std::string& name, LoadContext& context)
{
    Scene s;
    context.wantCamera();
    s.meshes = loadMeshBytes(bytes, name, context);
    s.camera = context.camera();
    return s;
}

} // namespace

std::vector<Mesh> loadMeshBytes(std::string_view bytes, const std::string& name, LoadContext& context)
{
    const std::string ext = lowerExtension(name);
    std::vector<Mesh> meshes;
    if (ext == ".obj") meshes = loadObjBytes(bytes, name, context);
    else if (ext == ".ply") meshes.push_back(loadPlyBytes(bytes, name, context));
    else if (ext == ".gltf" || ext == ".glb") meshes = loadGltfBytes(bytes, name, context);
    else unknownMeshFile(name);
    for (const Mesh& m : meshes) context.budget().add(countOf(m));
    return meshes;
}

std::vector<Mesh> loadMeshFile(const std::string& path) { return loadMeshFile(path, LoadOptions{}); }

std::vector<Mesh> loadMeshFile(const std::string& path, const LoadOptions& options)
{
    if (!isMeshFileName(path)) unknownMeshFile(path);
    return loadFile(path, options, [&](std::string_view bytes, LoadContext& c) { return loadMeshBytes(bytes, path, c); });
}

Mesh loadObj(const std::string& path) { return loadObj(path, LoadOptions{}); }
Mesh loadObj(const std::string& path, const LoadOptions& options)
{
    return loadFile(path, options,
                    [&](std::string_view bytes, LoadContext& c) { return std::move(loadObjBytes(bytes, path, c, true).front()); });
}

Mesh loadPly(const std::string& path) { return loadPly(path, LoadOptions{}); }
Mesh loadPly(const std::string& path, const LoadOptions& options)
{
    return loadFile(path, options, [&](std::string_view bytes, LoadContext& c) { return loadPlyBytes(bytes, path, c); });
}

std::vector<Mesh> loadGltf(const std::string& path) { return loadGltf(path, LoadOptions{}); }
std::vector<Mesh> loadGltf(const std::string& path, const LoadOptions& options)
{
    return loadFile(path, options, [&](std::string_view bytes, LoadContext& c) { return loadGltfBytes(bytes, path, c); });
}

Scene loadSceneJson(const std::string& path, int width, int height)
{
    return loadSceneJson(path, width, height, LoadOptions{});
}
Scene loadSceneJson(const std::string& path, int width, int height, const LoadOptions& options)
{
    return loadFile(path, options, [&](std::string_view bytes, LoadContext& c) {
        return loadSceneJsonBytes(bytes, path, width, height, c);
    });
}

Scene loadScene(const std::string& scene, int width, int height) { return loadScene(scene, width, height, LoadOptions{}); }

Scene loadScene(const std::string& scene, int width, int height, const LoadOptions& options)
{
    // A procedural mesh is counted before it is made.
    if (const std::optional<GeometryCount> count = proceduralCount(scene)) {
        LoadBudget(options.limits).require(scene, *count);
        return std::move(*makeProceduralScene(scene, width, height));
    }
    const std::string ext = lowerExtension(scene);
    if (ext == ".json") return loadSceneJson(scene, width, height, options);
    if (isMeshFileName(scene))
        return loadFile(scene, options, [&](std::string_view bytes, LoadContext& c) { return sceneOfMeshFile(bytes, scene, c); });
    throw Error("'" + scene + "' is neither a procedural scene (sphere:N, torus:N, quads:K) nor a .json, .obj, .ply, "
                ".gltf or .glb file");
}

// ---- from memory ------------------------------------------------------------

namespace {

template <class Load>
auto loadMemory(std::string_view bytes, const std::string& name, const FileResolver& resolver,
                const LoadOptions& options, const Load& load)
{
    LoadContext context(options, resolver, true);
    context.budget().require(name, {}, bytes.size());
    const HeldBytes held(context.budget(), bytes.size());
    return load(context);
}

} // namespace

std::vector<Mesh> loadMeshFromMemory(std::string_view bytes, const std::string& name, const FileResolver& resolver,
                                     const LoadOptions& options)
{
    if (!isMeshFileName(name)) unknownMeshFile(name);
    return loadMemory(bytes, name, resolver, options, [&](LoadContext& c) { return loadMeshBytes(bytes, name, c); });
}

Scene loadSceneFromMemory(std::string_view bytes, const std::string& name, int width, int height,
                          const FileResolver& resolver, const LoadOptions& options)
{
    const std::string ext = lowerExtension(name);
    if (ext == ".json")
        return loadMemory(bytes, name, resolver, options,
                          [&](LoadContext& c) { return loadSceneJsonBytes(bytes, name, width, height, c); });
    if (isMeshFileName(name))
        return loadMemory(bytes, name, resolver, options, [&](LoadContext& c) { return sceneOfMeshFile(bytes, name, c); });
    throw Error(name + ": neither a .json scene nor a .obj, .ply, .gltf or .glb file (the name's extension gives the "
                       "format)");
}

} // namespace phongrast
