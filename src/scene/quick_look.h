// BENCH_SCENES.md's quick-look camera and lighting: what a scene without a
// camera or without lights is drawn with, to the last constant.
#pragma once

#include "phongrast/camera_fit.h" // quickLookCamera
#include "phongrast/scene.h"

#include <cstdint>
#include <functional>
#include <span>

namespace phongrast {

// Centre of the world-space axis-aligned box of all vertices and the distance
// from it to the farthest vertex (xyz = centre, w = radius). A big scene's
// blocks of vertices run on the calling thread's oneTBB workers, combined in
// order: the same bits at any thread count.
// (scene.quickLookSphere instead, when it has one.)
glm::vec4 boundingSphere(const Scene& scene);

// The same of meshes given by their positions and model matrices.
struct PlacedPositions {
    std::span<const glm::vec3> positions;
    const glm::mat4* model;
};
glm::vec4 boundingSphere(std::span<const PlacedPositions> meshes);

// The same of one mesh with the identity model matrix whose `count` positions
// are not held but made on demand: make(first, n, out) writes positions first
// .. first + n - 1 to out (n <= 1024). The blocks, their arithmetic and the
// order they combine in are boundingSphere's, so the bits are those of
// boundingSphere over all the positions held at once; make is called twice
// per block (box, then farthest vertex), from the caller's oneTBB workers.
using MakePositions = std::function<void(std::uint64_t first, std::size_t n, glm::vec3* out)>;
glm::vec4 boundingSphereOfMade(std::uint64_t count, const MakePositions& make);

// Ia = 0.2 grey; a point light Ip = 1 at eye-space (r, r, 0) with c1 = 1,
// c2 = 0.1 / r, c3 = 0.01 / r^2; a directional light towards normalize(-1, 1, 1)
// with Ip = (0.25, 0.30, 0.45), in eye space.
Lighting quickLookLighting(float radius);

// The quick-look grey material: ke = 0, ka = 0.1, kd = 0.7, ks = 0.5, n = 32.
Material quickLookMaterial();

} // namespace phongrast
