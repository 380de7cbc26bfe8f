// Loading what `phongrast render SCENE` names: a JSON scene file, a mesh file
// or a procedural scene. Every loader validates what it reads and throws
// Error naming the file and the line (text formats) or byte offset (binary
// formats) of the first problem.
#pragma once

#include "phongrast/scene.h"

#include <string>
#include <vector>

namespace phongrast {

// SCENE is "sphere:N", "torus:N", "quads:K", a .json scene file, or a mesh
// file (.obj, .ply, .gltf, .glb). width and height are the image size
// (quads:K depends on the aspect).
Scene loadScene(const std::string& scene, int width, int height);

// A mesh file, by extension. glTF files may hold several meshes (node
// transforms applied as each mesh's model matrix). Normals from the file are
// kept (renormalised); meshes without normals get averaged ones later.
std::vector<Mesh> loadMeshFile(const std::string& path);

Mesh loadObj(const std::string& path);
Mesh loadPly(const std::string& path);              // ASCII, binary little- and big-endian
std::vector<Mesh> loadGltf(const std::string& path); // .gltf and .glb, through tinygltf
Scene loadSceneJson(const std::string& path, int width, int height); // docs/SCENE_FORMAT.md

} // namespace phongrast
