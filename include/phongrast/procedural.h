// The procedural meshes of BENCH_SCENES.md, vertex and triangle order exactly
// as defined there: sphere:N, torus:N, quads:K.
#pragma once

#include "phongrast/export.h"
#include "phongrast/scene.h"

#include <cstdint>
#include <optional>
#include <string>

namespace phongrast {

PHONGRAST_API Mesh makeSphere(long long n);
PHONGRAST_API Mesh makeTorus(long long n);
// quads:K depends on the image aspect (half-width = h W / H).
PHONGRAST_API Mesh makeQuads(long long k, int width, int height);

// "sphere:N", "torus:N" or "quads:K" as a one-mesh scene with the quick-look
// material; nullopt when name is not procedural. Throws Error for a
// procedural name with a bad count.
PHONGRAST_API std::optional<Scene> makeProceduralScene(const std::string& name, int width, int height);

// The triangle count of the procedural mesh `name` without making it; nullopt
// when name is not procedural (Error for a bad count).
PHONGRAST_API std::optional<std::uint64_t> proceduralTriangles(const std::string& name);

// makeProceduralScene's scene with only triangles first .. first + count - 1
// of its mesh and the vertices they use, renumbered in order of first use:
// vertex for vertex what mpi::makeShare cuts from the whole mesh, made
// without making the rest (a distributed rank's share). Its quickLookSphere
// is the whole mesh's bounding sphere, the bits PreparedScene::boundingSphere
// gives the whole scene (found by making the vertices block by block, never
// all at once). nullopt when name is not procedural; Error for a bad count or
// a range past the mesh's triangles.
PHONGRAST_API std::optional<Scene> makeProceduralPiece(const std::string& name, int width, int height,
                                                       std::uint64_t first, std::uint64_t count);

} // namespace phongrast
