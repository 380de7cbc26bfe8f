// Loading a range of a scene's triangles without the rest, where the source
// allows it: what a rank of a distributed renderer (phongrast/mpi_render.h)
// holds. A piece is vertex for vertex what cutting the range from the whole
// mesh as drawn gives (mpi::makeShare), so it renders the same pixels.
//
// Which sources allow it: procedural scenes (sphere:N, torus:N, quads:K),
// made range by range; PLY files, ASCII or binary, whose vertices carry
// nx ny nz: every vertex is kept (the bounding sphere needs them all) but only
// the range's triangles (the faces are read in order, and the faces before
// the range, whose lists may have any length, are counted, not kept). A mesh
// without normals of its own does not: its averaged normals depend on every
// face around a vertex, crease splits and welded positions included, so it is
// loaded whole and cut (as are OBJ, glTF and JSON scenes), and so is a PLY
// one of whose normals is zero or not finite (the loader repairs it from the
// faces around its vertex).
#pragma once

#include "phongrast/export.h"
#include "phongrast/load_scene.h"
#include "phongrast/scene.h"

#include <cstdint>
#include <optional>
#include <string>

namespace phongrast {

// The triangle count of SCENE's one mesh when pieces of it can be made (see
// above; a PLY file is read through once to count, every element checked as
// loadScene checks it); nullopt for a scene that must be loaded whole. Throws
// Error as loadScene would for a bad scene.
PHONGRAST_API std::optional<std::uint64_t> pieceableTriangles(const std::string& scene, int width, int height,
                                                              const LoadOptions& options = {});

// Triangles first .. first + count - 1 of that mesh with the vertices they
// use, renumbered in order of first use, in a scene without camera and
// lights whose quickLookSphere is the whole mesh's bounding sphere: the bits
// PreparedScene::boundingSphere() gives loadScene's scene. Error naming the
// source for a range past its triangles or a scene that has no pieces.
PHONGRAST_API Scene loadScenePiece(const std::string& scene, int width, int height, const LoadOptions& options,
                                   std::uint64_t first, std::uint64_t count);

} // namespace phongrast
