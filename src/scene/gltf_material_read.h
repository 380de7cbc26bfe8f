// One tinygltf material read into the Phong model: its factors (and
// extensions) through gltf_material.h's mapping, each texture, non-opaque
// alphaMode and unread extension a warning with its JSON path
// ("materials[0].pbrMetallicRoughness.baseColorTexture"). Kept apart from
// load_gltf.cpp, which walks the file's structure.
#pragma once

#include "phongrast/scene.h"
#include "scene/load_warnings.h"

#include <tiny_gltf.h>

#include <string>

namespace phongrast {

// Throws Error "path: material N: ..." for a negative or non-finite factor.
Material readGltfMaterial(const tinygltf::Material& material, int index, const std::string& path, LoadWarnings& warnings);

} // namespace phongrast
