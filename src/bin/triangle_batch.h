// The front end's unit of work: a run of consecutive triangles of one mesh,
// set up and binned into screen tiles.
//
// Each batch keeps its set-up triangles in submission order and, per tile,
// the indices of those that overlap it (ascending). The back end walks the
// batches in order, so every tile sees its triangles in submission order
// whatever thread ran which batch: the image cannot depend on scheduling.
#pragma once

#include "bin/tile_grid.h"
#include "debug/dcheck.h"
#include "geometry/primitive_assembly.h"
#include "memory/huge_pages.h"
#include "pipeline/frame_data.h"
#include "raster/kernel_table.h"

#include <cstdint>
#include <deque>
#include <type_traits>
#include <vector>

namespace phongrast {

static_assert(std::is_trivially_default_constructible_v<RasterTriangle>, "grown without initialisation");


struct TriangleBatch {
    const MeshFrame* mesh = nullptr;
    std::uint32_t firstTriangle = 0, endTriangle = 0; // mesh triangle range

    // triangles[0 .. triangleCount) are this frame's. The caller lends the
    // storage, `capacity` records (a slice of one pool for all batches, see
    // recordCapacity); should clipping make more than that, set-up moves
    // them into `spill` (grown without zeroing) and points triangles there.
    RasterTriangle* triangles = nullptr;
    std::size_t capacity = 0;
    std::uint32_t triangleCount = 0;
    FrameVector<RasterTriangle> spill;
    std::deque<ClipVertex> clippedVertices; // new vertices made by the clipper
    // Bins of the tiles in the batch's box (tileX0 .. below), row-major over
    // the box, in compressed-row form: the triangles overlapping tile
    // (column, row) are binEntries[binStart[k] .. binStart[k + 1]),
    // k = binIndex(column, row). Sized by the box, not by the grid: a mesh
    // costs entries for the tiles its triangles' boxes span (a few, for a
    // small one, whatever the image), and a frame of many meshes no
    // batch-times-grid arrays. binStart is empty when the batch has no
    // triangles.
    std::vector<std::uint32_t> binStart;
    FrameVector<BinEntry> binEntries; // grown without zeroing: the fill writes every entry
    // summary[i] of triangles[i] (set up with them, room for `capacity`):
    // binning reads it instead of the records where it can.
    std::vector<TriangleSummary> summary;
    // Per tile: the summed areas of its triangles' boxes clipped to the tile
    // (how much per-pixel work the tile's bin holds, for the back end's
    // forward/deferred choice, without touching the triangles again).
    std::vector<std::uint64_t> binArea; // by binIndex
    // Per tile: how many of its bin's entries are BackFaceGroups (each of
    // which holds a slot for every triangle of its own in the tile).
    std::vector<std::uint32_t> binGroups; // by binIndex
    AssemblyCounters counters;
    // The mesh's vertices after the vertex stage, which set-up read: a tile
    // sets up a BackFaceGroup's triangles from them.
    const ClipVertex* vertices = nullptr;
    const ScreenVertex* screen = nullptr;
    const std::uint8_t* outcodes = nullptr;

    // The tiles the bins may touch: columns [tileX0, tileX1] of rows
    // [tileY0, tileY1], empty when the batch has no triangles. A batch of a
    // dense mesh covers a small part of the screen: TileBatchIndex lists it
    // only for the tiles of its box whose bins hold an entry, so that the
    // other tiles never read its bins (two cache misses each).
    int tileX0 = 0, tileY0 = 0, tileX1 = -1, tileY1 = -1;
    bool mayTouch(int column, int row) const
    {
        return column >= tileX0 && column <= tileX1 && row >= tileY0 && row <= tileY1;
    }

    // A tile of the box's place in binStart and binArea.
    std::uint32_t binIndex(int column, int row) const
    {
        PHONGRAST_DCHECK(mayTouch(column, row));
        const std::uint32_t k = std::uint32_t((row - tileY0) * (tileX1 - tileX0 + 1) + (column - tileX0));
        PHONGRAST_DCHECK_LT(std::size_t(k) + 1, binStart.size());
        return k;
    }
    // The entries of bin k (a binIndex).
    std::uint32_t binSize(std::uint32_t k) const { return binStart[k + 1] - binStart[k]; }
};

// Storage a batch of n triangles is lent: enough unless clipping splits
// many of them. Room for a full step of lanes (what set-up needs to be sure
// of moving on) past a big batch's triangles; a small batch (a mesh of a few
// triangles, of which a scene may have thousands) gets room for one clipped
// triangle and one more record for each of its triangles, and spills beyond.
inline std::size_t recordCapacity(std::uint32_t n, int lanes)
{
    const std::size_t step = std::size_t(lanes) * kMaxRasterTrianglesPerTriangle;
    const std::size_t small = std::size_t(kMaxRasterTrianglesPerTriangle) + n;
    return std::size_t(n) + (small < step ? small : step);
}

// Sets up the batch's triangles from the mesh's transformed and projected
// vertices and bins them into grid. Reuses the batch's storage. groupSide:
// SetupJob's (0: no BackFaceGroup).
void setupAndBin(const FrameContext& frame, const KernelTable& kernels, const ClipVertex* vertices,
                 const ScreenVertex* screen, const std::uint8_t* outcodes, const TileGrid& grid, TriangleBatch& batch,
                 int groupSide = 0);

} // namespace phongrast
