// The vertex stage, one vertex at a time: to eye space (positions by
// model-view, normals by its inverse transpose, renormalised), to clip space,
// and for Gouraud the lighting at the vertex.
#pragma once

#include "pipeline/frame_data.h"

#include <vector>

namespace phongrast {

ClipVertex transformVertex(const MeshFrame& mesh, std::size_t index);

// All vertices of a mesh, lit per vertex when its shading is Gouraud.
void runVertexStage(const MeshFrame& mesh, const EyeLights& lights, std::vector<ClipVertex>& out);

// The flat colour of triangle t: lit once at the centroid with the unit
// geometric normal normalize((b - a) x (c - a)), in eye space; for a mesh
// with colours, with kd = ka = the average of the three vertex colours (the
// colour at the centroid).
glm::vec3 flatColor(const MeshFrame& mesh, const EyeLights& lights, const ClipVertex& a,
                    const ClipVertex& b, const ClipVertex& c);

// True when all of v's clip coordinates are finite (huge input coordinates can
// overflow to inf; such triangles are dropped, not drawn wrong).
bool isFinite(const ClipVertex& v);

} // namespace phongrast
