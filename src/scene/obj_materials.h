// An OBJ's materials: the `mtllib` files it names (read through LoadContext,
// so the path rules and the budget of load_scene.h apply) and what their
// statements mean for the Phong model of PHONG_SPEC.md:
//   Ka, Kd, Ks, Ke -> ka, kd, ks, ke (r g b, or one number for grey)
//   Ns             -> n, at least 1 (the model's lower bound); Ns 0, whose
//                     (R.V)^0 = 1 would light every point alike, means no
//                     highlight (ks = 0), as assimp and most viewers read it
//   illum 0, 1     -> ks = 0 (these models have no highlight); 2 is the
//                     model itself; 3 and above (reflection, refraction,
//                     ray tracing) are drawn as 2, with a warning.
// A material starts as the quick-look one (ka 0.1, kd 0.7, ks 0.5, n 32);
// without its own Ka it gets ka = 0.1 kd, the rule of the glTF loader, so
// that a file giving only Kd is lit like the quick-look grey in its colour.
// What the model cannot draw is a warning, not silence: transparency
// (d < 1, Tr > 0; opaque values are what the model does anyway), texture
// maps (map_*, bump, disp, decal, refl, norm), and any other statement (Ni,
// Tf, the PBR extension's Pr, Pm, ...). Spectral and CIE XYZ colours
// ("Kd spectral file.rfl", "Kd xyz ...") are warned about and ignored.
// Malformed numbers and negative or non-finite coefficients are errors
// naming file:line.
#pragma once

#include "phongrast/scene.h"
#include "scene/load_context.h"

#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

namespace phongrast {

using ObjMaterials = std::unordered_map<std::string, Material>;

// Reads the materials of the `mtllib` statement at objPath:line whose
// argument (the rest of the line) is names, into materials (a name defined
// twice keeps its first definition, as the first-read file wins). names is
// one file, or several separated by spaces; a name with spaces is tried whole
// first. A file that does not exist is a warning; a refused path or a file
// beyond the budget is an Error. With alreadyRead, a file whose resolved
// path is in it is not read again (its names are defined already), and each
// file read is added: an OBJ that repeats its mtllib lines reads each once.
void readMaterialLibraries(std::string_view names, const std::string& objPath, std::size_t line, LoadContext& context,
                           ObjMaterials& materials, std::unordered_set<std::string>* alreadyRead = nullptr);

// The statements of one .mtl file.
void parseMtl(std::string_view text, const std::string& path, LoadWarnings& warnings, ObjMaterials& materials);

} // namespace phongrast
