// The built-in demo scene that `phongrast` with no arguments draws.
//
// Top row, one sphere in each shading: flat (facets), Gouraud (smooth, the
// highlight smeared across vertices) and Phong (a tight per-pixel highlight).
// Bottom row, one cylinder given without normals, shaded per pixel with
// averaged vertex normals at crease 0 (face normals), 45 (smooth side, sharp
// caps) and 180 (everything averaged: the cap edges smear).
#pragma once

#include "phongrast/export.h"
#include "phongrast/scene.h"

namespace phongrast {

PHONGRAST_API Scene makeDemoScene();

// A closed cylinder along +Y (radius 1, height 2, centred at the origin) with
// `segments` sides and no normals: positions shared between side and caps, so
// the crease angle decides where it looks sharp.
PHONGRAST_API Mesh makeCylinderWithoutNormals(int segments);

} // namespace phongrast
