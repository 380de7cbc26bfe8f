// phongrast — cameras fitted to a bounding sphere.
//
// A sphere is a glm::vec4: xyz its centre c, w its radius r. A scene's own is
// PreparedScene::boundingSphere(): the centre of the world-space box of its
// vertices and the distance from it to the farthest vertex (or the scene's
// quickLookSphere). These are the rules the library applies itself, for a
// program (the command line's --eye, --orbit) that builds a camera the way
// the library would: the same sphere and the same arithmetic give the same
// camera, bit for bit, hence the same image.
#pragma once

#include "phongrast/export.h"
#include "phongrast/scene.h"

namespace phongrast {

// BENCH_SCENES.md's quick-look camera, what a scene without a camera is drawn
// with: eye at c + (0, 0, d) with d = r / sin 22.5 deg, looking down -Z (its
// target is eye - (0, 0, 1), one unit towards c), +Y up, fovy 45 deg,
// near = d - 1.01 r, far = d + 1.01 r.
PHONGRAST_API Camera quickLookCamera(const glm::vec4& sphere);

// Sets camera.near and camera.far to enclose the sphere as seen from
// camera.eye, the rule of a scene file's camera that names neither: with D the
// distance from eye to c, far = D + 1.01 r and near = max(D - 1.01 r, 0.01 r)
// (an eye inside the sphere, or close to it, keeps a near plane of a hundredth
// of the radius, so that depth keeps its precision).
PHONGRAST_API void fitNearFar(Camera& camera, const glm::vec4& sphere);

} // namespace phongrast
