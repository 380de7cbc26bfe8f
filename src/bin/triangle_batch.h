// The front end's unit of work: a run of consecutive triangles of one mesh,
// set up and binned into screen tiles.
//
// Each batch keeps its set-up triangles in submission order and, per tile,
// the indices of those that overlap it (ascending). The back end walks the
// batches in order, so every tile sees its triangles in submission order
// whatever thread ran which batch: the image cannot depend on scheduling.
#pragma once

#include "bin/tile_grid.h"
#include "frame/frame_context.h"
#include "geometry/primitive_assembly.h"
#include "raster/kernel_table.h"

#include <cstdint>
#include <deque>
#include <vector>

namespace phongrast {

struct TriangleBatch {
    const MeshFrame* mesh = nullptr;
    std::uint32_t firstTriangle = 0, endTriangle = 0; // mesh triangle range

    // triangles[0 .. triangleCount) are this frame's; the vector is only
    // storage (it may be longer, left over from earlier frames).
    std::vector<RasterTriangle> triangles;
    std::uint32_t triangleCount = 0;
    std::deque<ClipVertex> clippedVertices; // new vertices made by the clipper
    // Bins in compressed-row form: the triangles overlapping tile k are
    // triangles[binEntries[binStart[k] .. binStart[k + 1])]. binStart is empty
    // when the batch has no triangles.
    std::vector<std::uint32_t> binStart;
    std::vector<std::uint32_t> binEntries;
    // Per tile: the summed areas of its triangles' boxes clipped to the tile
    // (how much per-pixel work the tile's bin holds, for the back end's
    // forward/deferred choice without touching the triangles again).
    std::vector<std::uint64_t> binArea;
    AssemblyCounters counters;

    std::uint32_t binSize(int tile) const { return binStart.empty() ? 0 : binStart[tile + 1] - binStart[tile]; }
};

// Sets up the batch's triangles from the mesh's transformed and projected
// vertices and bins them into grid. Reuses the batch's storage.
void setupAndBin(const FrameContext& frame, const KernelTable& kernels, const std::vector<ClipVertex>& vertices,
                 const ScreenVertex* screen, const std::uint8_t* outcodes, const TileGrid& grid, TriangleBatch& batch);

} // namespace phongrast
