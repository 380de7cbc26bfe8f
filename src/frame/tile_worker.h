// The back end's unit of work: one screen tile, from cleared buffers to the
// pixels written into the framebuffer.
//
// Visibility first, lighting after: all surfaces are opaque, so a tile with
// overdraw of per-pixel lit triangles first resolves depth and the winning
// triangle of every pixel (rasterizeVisibility), then lights each visible
// pixel once (shadeTile). A tile whose triangles barely overlap, or whose
// lighting is cheap (flat, Gouraud), is drawn in one forward pass instead,
// which saves the second walk over the triangles.
#pragma once

#include "bin/tile_batch_index.h"
#include "bin/tile_grid.h"
#include "bin/triangle_batch.h"
#include "frame/render_target.h"
#include "raster/kernel_table.h"

#include <cstdint>
#include <deque>
#include <vector>

namespace phongrast {

// Per-thread scratch: the tile's planes and the triangles it holds.
struct TileScratch {
    // Line-aligned, as the planes' stride is a multiple of 16: a tile row's
    // vectors then never straddle two cache lines.
    ImagePlane<float> depth, red, green, blue;
    ImagePlane<std::uint32_t> slot;
    ImagePlane<std::uint32_t> pixels8; // TileBuffers::pixels8
    std::vector<float> blockDepth; // TileBuffers::blockDepth
    std::vector<const RasterTriangle*> triangles; // slot k + 1 <-> triangles[k]
    std::vector<const ShadeParams*> params; // into TileJob::paramsPerMesh: its index is the object id
    std::vector<float> nearest;             // nearestDepth(*triangles[k])
    std::vector<std::uint32_t> visit;       // the draw order (planVisits in tile_worker.cpp)
    // id + 1 of slot k, entry 0 the background's 0; filled only when the
    // target has an id plane (TileOutput::ids: writeTile alone reads them).
    std::vector<std::uint32_t> triangleIdOfSlot, objectIdOfSlot;

    // The tile's BackFaceGroups (frame_data.h), each holding the slots of
    // its triangles from firstSlot on (triangles[firstSlot + lane], null
    // until a group's triangle is set up), and what setting up those that
    // its depth bounds could not skip made: their records (the targets of
    // those slots' pointers), summaries and visit order.
    struct PendingGroup {
        const TriangleBatch* batch;
        const ShadeParams* params;
        std::uint32_t record; // index of the group in batch->triangles
        std::uint32_t firstSlot;
        std::uint32_t objectId;      // + 1, as objectIdOfSlot holds it
        std::uint32_t firstTriangle; // the group's, once read
    };
    std::vector<PendingGroup> groups;
    FrameVector<RasterTriangle> groupRecords;
    std::vector<TriangleSummary> groupSummaries;
    std::vector<std::uint32_t> groupVisit;
    std::deque<ClipVertex> groupClipped; // set-up's: a group's triangles need no clipping
};

// Where and how the tiles write the frame: the caller's planes (validated),
// and the background in each form a plane takes.
struct TileOutput {
    RenderTarget target;
    float background[3];
    std::uint32_t background8; // the background pixel in target.colorFormat, when that has 8 bits
    PixelLayout8 layout;       // of target.colorFormat, when that has 8 bits
    bool shade;                // colour wanted: without it the tiles resolve visibility only
    bool ids;                  // an id plane wanted: only then are the slots' id tables filled
    bool forward8;             // 8-bit pixels that packColor8 packs (not sRGB): the forward pass writes them
    bool stream;               // non-temporal stores: the frame is too big to stay in cache (stream_rows.h)

    TileOutput(const RenderTarget& target, const glm::vec3& background, int width, int height);
};

struct TileJob {
    const FrameContext* frame;
    const TileGrid* grid;
    const TriangleBatch* batches;      // this frame's batches, in submission order
    const TileBatchIndex* tileBatches; // of batches: those with triangles in each tile
    const std::vector<ShadeParams>* paramsPerMesh; // indexed by objectId
    const KernelTable* kernels;
    const TileOutput* output;
};

// Draws tile `tile`; returns false when no triangle touches it (it is then
// only cleared).
bool drawTile(const TileJob& job, int tile, TileScratch& scratch, TileCounters& counters);

} // namespace phongrast
