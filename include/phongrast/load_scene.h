// Loading what `phongrast render SCENE` names: a JSON scene file, a mesh file
// or a procedural scene (docs/SCENE_FORMAT.md describes all of them).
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
// its own (glTF). Counts in a file never drive an allocation beyond what the
// file's size can hold; at most 100M vertices and triangles per mesh.
#pragma once

#include "phongrast/export.h"
#include "phongrast/scene.h"

#include <string>
#include <vector>

namespace phongrast {

// SCENE is "sphere:N", "torus:N", "quads:K", a .json scene file, or a mesh
// file (.obj, .ply, .gltf, .glb; extensions in any case). width and height
// are the image size (quads:K depends on the aspect). A mesh file gives a
// scene without camera and lights, so the quick-look ones apply.
PHONGRAST_API Scene loadScene(const std::string& scene, int width, int height);

// A mesh file, by extension. glTF files may hold several meshes (node
// transforms applied as each mesh's model matrix). Normals from the file are
// kept (renormalised); meshes without normals get averaged ones later.
PHONGRAST_API std::vector<Mesh> loadMeshFile(const std::string& path);

PHONGRAST_API Mesh loadObj(const std::string& path);
PHONGRAST_API Mesh loadPly(const std::string& path);              // ASCII, binary little- and big-endian
PHONGRAST_API std::vector<Mesh> loadGltf(const std::string& path); // .gltf and .glb, through tinygltf
PHONGRAST_API Scene loadSceneJson(const std::string& path, int width, int height); // docs/SCENE_FORMAT.md

} // namespace phongrast
