// A vertex after the vertex stage: clip-space position plus what lighting
// needs, all interpolated linearly in clip space by the clipper (which is
// what makes later perspective-correct interpolation right).
#pragma once

#include <glm/glm.hpp>

namespace phongrast {

struct ClipVertex {
    glm::vec4 clip;      // projection * eye position
    glm::vec3 eyePos;    // eye-space position (Phong lighting)
    glm::vec3 eyeNormal; // eye-space normal, unit at mesh vertices (Phong, Gouraud)
    glm::vec3 color;     // Gouraud: the lit colour; Flat and Phong: the mesh's vertex colour (kd = ka), if it
                         // has colours (Mesh::colors), else 0
};

inline ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, float t)
{
    return {a.clip + (b.clip - a.clip) * t, a.eyePos + (b.eyePos - a.eyePos) * t,
            a.eyeNormal + (b.eyeNormal - a.eyeNormal) * t, a.color + (b.color - a.color) * t};
}

} // namespace phongrast
