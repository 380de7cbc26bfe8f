// From an Embree hit (instance, primitive, u, v) to a PickHit: positions and
// normals are interpolated from the picker's own copy of the mesh with the
// hit's barycentrics, rather than taken from the ray (org + t dir) or Embree's
// geometric normal, so they lie exactly on the triangle and carry the vertex
// normals the renderer shades with.
#pragma once

#include "phongrast/pick.h"
#include "pick/pick_scene.h"

namespace phongrast {

// Embree's (u, v) weight corners 1 and 2: p = (1 - u - v) p0 + u p1 + v p2.
PickHit makePickHit(const PickInstance& instance, std::uint32_t objectId, std::uint32_t triangleId, float u, float v,
                    const glm::mat4& eyeFromWorld);

} // namespace phongrast
