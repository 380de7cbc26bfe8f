// The procedural meshes of BENCH_SCENES.md, vertex and triangle order exactly
// as defined there: sphere:N, torus:N, quads:K.
#pragma once

#include "phongrast/export.h"
#include "phongrast/scene.h"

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

} // namespace phongrast
