// The one rule for a usable camera up vector, shared by scene validation and
// the JSON scene reader (which reports it with the file position): up must
// not be zero nor parallel to the view direction (their cross product must
// keep more than 1e-6 of the lengths' product).
#pragma once

#include <glm/glm.hpp>

namespace phongrast {

inline bool upIsDegenerate(const glm::vec3& forward, const glm::vec3& up)
{
    return glm::length(glm::cross(forward, up)) <= 1e-6f * glm::length(forward) * glm::length(up);
}

} // namespace phongrast
