// A benchmark scene of many small meshes, as a CAD assembly or a scene graph
// hands a renderer: `count` octahedra (8 triangles each, their own vertices,
// normals and model matrix) on a square grid in the z = 0 plane, seen by the
// quick-look camera. What it measures is the per-mesh work of a frame (a
// batch, a vertex-stage task, set-up and bins for each mesh), which a
// million triangles in one mesh never show.
#pragma once

#include "phongrast/scene.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <string>

namespace phongrast::bench {

inline Scene manyOctahedra(int count)
{
    Mesh octahedron;
    octahedron.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    octahedron.normals = octahedron.positions; // unit already
    // Counter-clockwise seen from outside: each face (±x, ±y, ±z).
    octahedron.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    const int side = int(std::ceil(std::sqrt(double(count))));
    const float spacing = 2.0f / float(side), radius = 0.4f * spacing;
    Scene scene;
    scene.meshes.reserve(std::size_t(count));
    for (int i = 0; i < count; ++i) {
        Mesh m = octahedron;
        m.name = "octahedron " + std::to_string(i);
        const float x = -1.0f + spacing * (float(i % side) + 0.5f), y = -1.0f + spacing * (float(i / side) + 0.5f);
        m.model = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(x, y, 0.0f)), glm::vec3(radius));
        scene.meshes.push_back(std::move(m));
    }
    return scene;
}

} // namespace phongrast::bench
