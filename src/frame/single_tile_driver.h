// A minimal driver of the kernels, without the tiled renderer: the vertex
// stage through the kernel table, primitive assembly of every triangle in
// order, then the kernels on tiles of a chosen size (by default one tile
// covering the whole image), either forward (rasterizeAndShade) or deferred
// (rasterizeVisibility for all triangles, then shadeTile). Used by the
// kernel equivalence tests and benchmarks to compare every width with the
// reference; one thread, triangles binned to tiles by their pixel boxes and
// drawn in the order a SlotOrder names (submission order, reversed, or for
// Any a fixed pseudo-random shuffle per tile): the image must not depend on
// it.
#pragma once

#include "geometry/primitive_assembly.h"
#include "pipeline/frame_data.h"
#include "raster/kernel_table.h"

#include <deque>
#include <vector>

namespace phongrast {

enum class KernelPath { Forward, Deferred };

struct SingleTileFrame {
    FrameContext frame;
    std::vector<std::vector<ClipVertex>> vertices; // per mesh
    std::vector<std::vector<ScreenVertex>> screen; // per mesh, projections of vertices
    std::deque<ClipVertex> clipped;                // the clipper's new vertices
    std::vector<RasterTriangle> triangles;         // slot k + 1 <-> triangles[k]
    std::vector<std::uint32_t> objectIds;          // objectIds[k]: triangles[k]'s mesh
    std::vector<ShadeParams> params;               // per mesh
    std::vector<const RasterTriangle*> bySlot;     // &triangles[k] (shadeTile's look-up)
    std::vector<const ShadeParams*> paramsBySlot;  // &params[objectIds[k]]
    std::vector<float> nearest;                    // nearestDepth(triangles[k])
    AssemblyCounters assembly;
    int tileWidth = 0, tileHeight = 0, stride = 0;
    std::vector<float> depth, red, green, blue;   // one tile
    std::vector<std::uint32_t> slot;
    int tilesX = 0, tilesY = 0;
    std::vector<std::vector<std::uint32_t>> bins; // per tile: indices into triangles, in order
};

// Resolves the frame, runs the vertex stage with `kernels` and assembles all
// triangles. tileWidth/Height 0 = the whole image. `scene` must outlive frame.
void prepareSingleTile(const Scene& scene, const RenderOptions& options, const KernelTable& kernels,
                       SingleTileFrame& frame, int tileWidth = 0, int tileHeight = 0);

// Clears and draws every tile, one kernel call per tile with frame-wide
// slots, and writes it into out (resized); returns the kernels' counters.
TileCounters drawSingleTile(SingleTileFrame& frame, const KernelTable& kernels, KernelPath path, Framebuffer& out,
                            SlotOrder order = SlotOrder::Ascending);

// Both steps.
TileCounters renderSingleTile(const Scene& scene, const RenderOptions& options, const KernelTable& kernels,
                              KernelPath path, Framebuffer& out, int tileWidth = 0, int tileHeight = 0,
                              SlotOrder order = SlotOrder::Ascending);

} // namespace phongrast
