// The unit normal of a triangle (a, b, c), front counter-clockwise:
// normalize((b - a) x (c - a)) with glm's cross and length, so the flat
// colour, Phong's fallback normal and averaged vertex normals all start from
// the same floats. `degenerate` is returned for a triangle without area.
// Baseline code only: the per-ISA kernels compute it in their lanes
// (geometry/triangle_setup_simd.h, unitFaceNormals).
#pragma once

#include <glm/glm.hpp>

namespace phongrast {

inline glm::vec3 unitFaceNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& degenerate)
{
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float len = glm::length(n);
    return len > 0.0f ? n / len : degenerate;
}

} // namespace phongrast
