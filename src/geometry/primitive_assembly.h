// From a mesh triangle to the raster triangles that cover it: flat colour,
// trivial reject, homogeneous clipping, fan triangulation and setup. Both
// renderers call this, so their triangles are identical.
#pragma once

#include "geometry/clip_triangle.h"
#include "geometry/triangle_setup.h"
#include "pipeline/frame_data.h"

#include <cstdint>
#include <deque>
#include <vector>

namespace phongrast {

inline constexpr int kMaxRasterTrianglesPerTriangle = kMaxClippedVertices - 2;

struct AssemblyCounters {
    std::uint64_t culled = 0;  // nothing of the triangle reaches a pixel centre
    std::uint64_t clipped = 0; // the triangle crossed a clip plane
    std::uint64_t rasterized = 0;
};

// Per vertex: the clip outcode (bit i set when outside plane i, see
// clip_triangle.h), or kNonFinite when a coordinate is inf or NaN (huge input
// coordinates overflow; such triangles are dropped, never drawn wrong).
inline constexpr std::uint8_t kNonFinite = 0xff;
void computeOutcodes(const FrameContext& frame, const ClipVertex* vertices, std::size_t count, std::uint8_t* out);

// projectVertex for each vertex (values of vertices outside the clip volume
// are never read).
void projectVertices(const FrameContext& frame, const ClipVertex* vertices, std::size_t count, ScreenVertex* out);

// Writes the raster triangles of mesh triangle t into out; returns how many.
// They point into `vertices` (unclipped) or into `clipped`, where the clipper's
// new vertices are appended (a deque: its elements never move). `screen`
// holds the vertices' projections.
int assembleTriangle(const FrameContext& frame, const MeshFrame& mesh, const ClipVertex* vertices,
                     const ScreenVertex* screen, const std::uint8_t* outcodes, std::uint32_t t,
                     std::deque<ClipVertex>& clipped,
                     RasterTriangle out[kMaxRasterTrianglesPerTriangle], AssemblyCounters& counters);

} // namespace phongrast
