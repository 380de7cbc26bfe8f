// Loading what `phongrast render SCENE` names: a JSON scene file, a mesh file
// or a procedural scene (docs/SCENE_FORMAT.md describes all of them), from
// the file system or from bytes in memory.
//
// Every loader validates what it reads and throws Error naming the file and
// the place of the first problem:
//   text (OBJ, PLY header, ASCII PLY)  "file:LINE: what"
//   binary PLY data                    "file: byte N: what" (N counts from 0)
//   JSON syntax                        "file: byte N: <nlohmann message with line, column>"
//   JSON content                       "file: meshes[2].material.kd: what"
//   glTF                               "file: mesh 0 primitive 1 indices: what"
// Meshes keep the file's triangle order and counter-clockwise winding, are
// named after the file and get the quick-look material unless the file has
// its own (glTF, an OBJ's mtllib). A loader never returns a mesh without triangles: a glTF
// primitive that makes none (points, lines, a strip of two vertices) is
// skipped, and a file that makes none at all is an error.
//
// What loading may cost is bounded twice over: per mesh (at most 100M
// vertices and triangles; no count in a file drives an allocation beyond
// what the file's size can hold) and per scene (LoadLimits, summed over every
// source of the scene and every instance of a glTF mesh, refused before the
// geometry that would pass them is made).
//
// Which files a scene may read: the file it is loaded from, and the files
// that names (glTF buffers and images, a JSON scene's mesh sources) inside
// the directory of the file naming them. An absolute path, a ".." that
// climbs out of that directory or a symbolic link that leads out of it is
// refused unless LoadOptions::allowAnyPath says otherwise. Data URIs are
// part of their file. An OBJ's `mtllib` files follow the same rules; one that
// does not exist is a warning (the geometry is still right), not an error.
//
// What a loader ignores (a texture, transparency) or repairs (a zero-length
// normal, a self-intersecting polygon) is a LoadWarning, not silence: the
// loaders append them to LoadOptions::warnings, and LoadOptions::strict
// makes the first one an Error instead.
#pragma once

#include "phongrast/export.h"
#include "phongrast/scene.h"

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace phongrast {

// The scene-wide budget. Counts are summed over every mesh of the scene
// (each instance of a glTF mesh counts in full, as each is a Mesh of its
// own); a load that would pass one is refused with an Error naming the
// budget and the source that broke it, before that source's geometry is
// made.
struct LoadLimits {
    // The defaults let a scene hold as much as the largest single mesh the
    // loaders accept (100M vertices and triangles, 3.6 GB of geometry).
    std::uint64_t maxTriangles = 100'000'000;
    std::uint64_t maxVertices = 100'000'000; // positions
    // Bytes of scene memory: the geometry the scene holds, 12 bytes for each
    // position, normal and triangle, plus, while a file loads, the bytes of
    // that file and of the files it reads (a glTF's buffers and images),
    // which the loader holds at the same time. The loaders' own working
    // arrays (an OBJ's face corners, say) and the normals a renderer averages
    // later for meshes without them are not counted.
    std::uint64_t maxBytes = std::uint64_t(4) << 30; // 4 GiB
};

// One kind of thing a loader ignored or repaired in one file, with where it
// first happened and how often: "box.obj:12: map_Kd texture: not supported,
// ignored (13 times)". Loaders report each kind once per file, counted.
struct LoadWarning {
    std::string feature;     // the kind: "map_Kd texture", "zero-length normal", "KHR_materials_clearcoat"
    std::string file;        // the file it is in (as named to the loader)
    std::string where;       // its first place: a line number ("12") or a JSON path ("materials[0]"); may be empty
    std::string message;     // what was done about it: "not supported, ignored"
    std::uint64_t count = 1; // how many times in this file
};

// "file:12: feature: message (N times)", or "file: where: ..." for a JSON
// path; the count only when above 1.
PHONGRAST_API std::string describe(const LoadWarning& warning);

struct LoadOptions {
    LoadLimits limits;
    // Let a scene read files outside the directory of the file naming them
    // (absolute paths, "..", symbolic links leading out).
    bool allowAnyPath = false;
    // Where the loaders append their warnings (nullptr: dropped). Not
    // cleared first.
    std::vector<LoadWarning>* warnings = nullptr;
    // A warning is an Error instead ("file:12: feature: message (strict
    // loading)"), so that nothing is ignored or repaired silently or not.
    bool strict = false;
    // Which of a glTF file's cameras a scene loaded from it uses, counting
    // the nodes with a camera in the order the scene's hierarchy is walked
    // (depth-first, children in order): 0, the first, by default; a number
    // beyond the last is an Error. kQuickLookCamera: none (the quick-look
    // camera). Files without cameras, and glTF sources of a JSON scene (the
    // JSON's camera applies), ignore it.
    static constexpr int kQuickLookCamera = -1;
    int gltfCamera = 0;
};

// SCENE is "sphere:N", "torus:N", "quads:K", a .json scene file, or a mesh
// file (.obj, .ply, .gltf, .glb; extensions in any case). width and height
// are the image size (quads:K depends on the aspect). A mesh file gives a
// scene without camera and lights, so the quick-look ones apply. Without
// options, the default LoadOptions apply.
PHONGRAST_API Scene loadScene(const std::string& scene, int width, int height);
PHONGRAST_API Scene loadScene(const std::string& scene, int width, int height, const LoadOptions& options);

// A mesh file, by extension. glTF files may hold several meshes (node
// transforms applied as each mesh's model matrix). Normals from the file are
// kept (renormalised); meshes without normals get averaged ones later.
PHONGRAST_API std::vector<Mesh> loadMeshFile(const std::string& path);
PHONGRAST_API std::vector<Mesh> loadMeshFile(const std::string& path, const LoadOptions& options);

// loadObj gives the whole file as one mesh with the quick-look material (or
// the one material its faces use); loadMeshFile splits it into one mesh per
// group and material, with the .mtl's coefficients.
PHONGRAST_API Mesh loadObj(const std::string& path);
PHONGRAST_API Mesh loadObj(const std::string& path, const LoadOptions& options);
PHONGRAST_API Mesh loadPly(const std::string& path); // ASCII, binary little- and big-endian
PHONGRAST_API Mesh loadPly(const std::string& path, const LoadOptions& options);
PHONGRAST_API std::vector<Mesh> loadGltf(const std::string& path); // .gltf and .glb, through tinygltf
PHONGRAST_API std::vector<Mesh> loadGltf(const std::string& path, const LoadOptions& options);
PHONGRAST_API Scene loadSceneJson(const std::string& path, int width, int height); // docs/SCENE_FORMAT.md
PHONGRAST_API Scene loadSceneJson(const std::string& path, int width, int height, const LoadOptions& options);

// ---- from memory -------------------------------------------------------

// The bytes of a file a scene in memory names. path is the reference as the
// file wrote it (a glTF URI after percent-decoding, a JSON source) joined to
// the directory of the naming file's name and lexically normalised: a scene
// named "scenes/a.json" whose source is "../meshes/b.obj" asks for
// "meshes/b.obj"; a glTF named "b.gltf" with buffer "b.bin" asks for "b.bin".
// Paths that climb out or are absolute are refused before the resolver is
// asked, unless LoadOptions::allowAnyPath (then it gets them, normalised).
// Throw Error when there is no such file (the loader adds who named it).
using FileResolver = std::function<std::string(const std::string& path)>;

// A scene or mesh file held in memory. name stands for the file: its
// extension gives the format (.json, .obj, .ply, .gltf, .glb, any case), it
// begins every error message, and the files the scene names are resolved
// against its directory. The resolver is the only way to other files: with
// none, a file that names another one is an error (data URIs need none).
PHONGRAST_API Scene loadSceneFromMemory(std::string_view bytes, const std::string& name, int width, int height,
                                        const FileResolver& resolver = nullptr, const LoadOptions& options = {});
PHONGRAST_API std::vector<Mesh> loadMeshFromMemory(std::string_view bytes, const std::string& name,
                                                   const FileResolver& resolver = nullptr,
                                                   const LoadOptions& options = {});

} // namespace phongrast
