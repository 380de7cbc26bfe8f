// Triangles of one polygonal face (an OBJ or PLY face of more than three
// corners), correct for concave faces: ear clipping in the face's own plane.
//
// The plane is the Newell normal's (robust for non-planar and nearly
// collinear corners); the corners are projected onto the coordinate plane
// the normal is most nearly perpendicular to, oriented so that the polygon
// runs counter-clockwise there, and each triangle keeps the face's winding.
// A convex face keeps the fan around its first corner (what the loaders
// always made, so convex files load as before).
//
// A face this cannot triangulate correctly gets the fan as a defined
// fallback, with the reason (for the loader's warning): one without area
// (collinear or coincident corners, or a figure eight whose halves cancel),
// a self-intersecting one, one whose ear clipping finds no ear (numerically
// degenerate), and a concave one of more than kMaxClippedCorners corners
// (ear clipping is quadratic; such faces are not seen in practice).
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace phongrast {

inline constexpr std::size_t kMaxClippedCorners = 256;

enum class PolygonProblem { None, ZeroArea, SelfIntersecting, NoEar, TooManyCorners };

// Appends corners.size() - 2 triangles of corner numbers (0 .. size - 1) to
// out; corners.size() >= 3. Returns what made it fall back to the fan.
PolygonProblem triangulatePolygon(std::span<const glm::vec3> corners, std::vector<std::array<std::uint32_t, 3>>& out);

// The warning's feature and message for a problem (not None).
const char* polygonProblemFeature(PolygonProblem p);
const char* polygonProblemMessage(PolygonProblem p);

} // namespace phongrast
