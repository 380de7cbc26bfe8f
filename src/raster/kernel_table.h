// The contract between the tiled renderer (src/frame, src/bin) and the
// per-instruction-set kernels (src/raster, src/shade, simd/).
//
// Kernels work on one screen tile at a time, in tile-local planar buffers that
// stay in cache while the tile is worked. They never throw and never allocate
// (but for setupTriangles, whose clipped triangles append their new vertices
// to the job's deque, as assembleTriangle does).
// Every kernel covers exactly the pixels the reference covers (the shared
// fixed-point edge functions of geometry/triangle_setup.h) and writes exactly
// the reference's depth (depthAt); colours agree with the reference within 1
// unit of 8 bits.
#pragma once

#include "geometry/primitive_assembly.h"
#include "geometry/triangle_setup.h"
#include "phongrast/render.h"
#include "pipeline/frame_data.h"

#include <cstddef>
#include <cstdint>

namespace phongrast {

// Tile rows are padded to a multiple of the widest vector's 16 lanes, so
// that every kernel's whole-vector loads and stores stay inside a row.
inline constexpr int kTileRowAlign = 16;
inline constexpr int tileRowStride(int width) { return (width + kTileRowAlign - 1) / kTileRowAlign * kTileRowAlign; }

// One tile's buffers. Planes are row-major with `stride` elements per row,
// tile-local: element (x - x0, y - y0) holds image pixel (x, y).
struct TileBuffers {
    int x0, y0;          // tile origin in image pixels
    int width, height;   // pixels of this tile inside the image
    int stride;          // row pitch of every plane: tileRowStride(width of a full tile)
    float* depth;        // cleared to 1
    std::uint32_t* slot; // 0 = background, else the slot of the triangle that won the pixel:
                         // an identifier > 0 the caller gives each triangle, unique within the tile
    float* red;          // colour planes, meaningful only where slot != 0
    float* green;
    float* blue;
    // Or null: when set (a tile of flat colours only, drawn forward into an
    // 8-bit target), rasterizeAndShade writes each pixel's colour here
    // instead of into the colour planes, as the pixel packColor8 would pack
    // from them (toByte of each channel: bytes R, G, B, A from the lowest,
    // or B, G, R, A when bgra8; alpha 255), packed once per triangle: one
    // store instead of three, and a write-out that only copies. Every
    // triangle drawn into the tile must then be flat-shaded.
    std::uint32_t* pixels8 = nullptr;
    bool bgra8 = false;
    // An upper bound of every depth stored in the tile (1 when cleared). The
    // kernels lower it once every pixel has a triangle, and skip a triangle
    // whose depths in the tile all lie beyond it (or at it, in ascending slot
    // order): no pixel of it could win.
    float maxDepth = 1.0f;
    // Depth bounds per block of kBoundBlockSide x kBoundBlockSide pixels,
    // for a tile that holds empty pixels (maxDepth stays 1 there: the edge
    // of a mesh's silhouette): blockDepth[by * boundBlockColumns(width) + bx]
    // bounds every depth stored in block (bx, by), 1 where a pixel of it is
    // empty. Room for boundBlockCount(width, height) floats given by the
    // caller, or null (the kernels then bound the tile as a whole only);
    // blocksBounded once the kernels filled it (false for a new tile, like
    // maxDepth's 1).
    float* blockDepth = nullptr;
    bool blocksBounded = false;
};

inline constexpr int kBoundBlockSide = 8;
inline constexpr int boundBlockColumns(int width) { return (width + kBoundBlockSide - 1) / kBoundBlockSide; }
inline constexpr std::size_t boundBlockCount(int width, int height)
{
    return std::size_t(boundBlockColumns(width)) * std::size_t(boundBlockColumns(height));
}

// The largest of the block bounds (TileBuffers::blockDepth, once
// blocksBounded) over the tile-local pixels [x0, x1] x [y0, y1]. Static for
// the kernels, like stepX.
static inline float blockBoundOver(const TileBuffers& tile, int x0, int y0, int x1, int y1)
{
    const int columns = boundBlockColumns(tile.width);
    const int bx0 = x0 / kBoundBlockSide, bx1 = x1 / kBoundBlockSide;
    float bound = 0.0f;
    for (int by = y0 / kBoundBlockSide; by <= y1 / kBoundBlockSide; ++by) {
        const float* row = tile.blockDepth + std::size_t(by) * std::size_t(columns);
        for (int bx = bx0; bx <= bx1; ++bx) bound = row[bx] > bound ? row[bx] : bound;
    }
    return bound;
}

// The least bound the tile knows of its stored depths over the tile-local
// pixels [x0, x1] x [y0, y1]: its own, or its blocks' there once
// blocksBounded. 1 (no bound) while it has neither. Static, like stepX.
static inline float depthBoundOver(const TileBuffers& tile, int x0, int y0, int x1, int y1)
{
    if (!tile.blocksBounded) return tile.maxDepth;
    const float blocks = blockBoundOver(tile, x0, y0, x1, y1);
    return blocks < tile.maxDepth ? blocks : tile.maxDepth;
}

// What lighting a triangle needs besides its RasterTriangle.
struct ShadeParams {
    const Material* material;
    const EyeLights* lights;
    Shading shading;
    // The mesh has vertex colours (Mesh::colors): Phong interpolates them
    // from ClipVertex::color as kd = ka per pixel. (Flat and Gouraud colours
    // were lit with them before the tiles.)
    bool vertexColors = false;
};

// How a call's visit order relates to slots, which picks the cheapest exact
// depth test (TileBin). Ascending and Descending are exact when every
// triangle drawn into the tile so far (by this call and earlier ones) came
// in that order; a call after one in another order must use Any.
enum class SlotOrder {
    Ascending,  // slots rising: "less"
    Descending, // slots falling: "less or equal", below the cleared 1
    Any,        // any order: least depth, ties to the lower slot (two more vector operations)
};

// Triangles for one kernel call on a tile. triangles[i] has slot
// firstSlot + i, so slots rise in submission order. The kernels draw the
// triangles visit[0 .. count) names, in that order, and may skip one whose
// nearest[i] (a lower bound of its depths, nearestDepth()) shows it hidden
// behind the tile's depth bound, without reading it. A pixel goes to the least
// depth below the cleared 1, ties to the lowest slot (the reference's "less"
// in submission order), whatever the order, provided `order` describes it
// (counting the triangles earlier calls drew into the tile): so a tile can
// draw its nearest surfaces first.
struct TileBin {
    const RasterTriangle* const* triangles;
    const ShadeParams* const* params; // lighting for rasterizeAndShade; the visibility pass reads the shading
                                      // (what the deferred lighting will read, to prefetch it)
    const float* nearest;
    const std::uint32_t* visit;
    std::size_t count; // entries of visit
    std::uint32_t firstSlot;
    SlotOrder order;
    // Some of params may have vertexColors set; false: none has, and
    // rasterizeAndShade runs without the code for them.
    bool vertexColors = true;
    // Another call draws into the tile after this one: bound its depth after
    // the last triangle too (drawBin), for that call to skip with.
    bool drawnAfter = true;
};


struct TileCounters {
    std::uint64_t pixelsCovered = 0; // pixel-triangle pairs inside the edges
    std::uint64_t pixelsShaded = 0;  // pixels the lighting equation (or Gouraud interpolation) ran for
    std::uint64_t hiddenByTileDepth = 0; // triangle-tile pairs skipped by TileBuffers::maxDepth or blockDepth
                                         // (their covered pixels are then not counted in pixelsCovered)
};

// A run of one mesh's triangles to set up (setupTriangles): the mesh's
// vertices after the vertex stage, and where the clipper's new vertices and
// the counts go. Mirrors assembleTriangle's arguments.
struct SetupJob {
    const FrameContext* frame;
    const MeshFrame* mesh;
    const ClipVertex* vertices;
    const ScreenVertex* screen;
    const std::uint8_t* outcodes; // readable 3 bytes past the last vertex (kOutcodePadding)
    std::deque<ClipVertex>* clipped;
    AssemblyCounters* counters;
    int tileShiftX, tileShiftY; // log2 of the bins' tile size, -1 when it is not a power of two
    // Greater than 0: a step of lanes whose surviving triangles all face
    // away, none clipped, and whose boxes' union is at most this many pixels
    // a side, is written as one BackFaceGroup instead of their records.
    int groupSide = 0;
};

// A summary's tile: the one tile that holds the pixel box [x0, x1] x
// [y0, y1] (its column, row and `area`), when the job's tiles are powers of
// two and there is one; else s is left as it was (column kSeveralTiles).
static inline void placeInTile(TriangleSummary& s, const SetupJob& job, int x0, int y0, int x1, int y1,
                               std::uint32_t area)
{
    if (job.tileShiftX < 0 || job.tileShiftY < 0) return;
    const int tx0 = x0 >> job.tileShiftX, tx1 = x1 >> job.tileShiftX;
    const int ty0 = y0 >> job.tileShiftY, ty1 = y1 >> job.tileShiftY;
    if (tx0 != tx1 || ty0 != ty1) return;
    s.column = std::uint16_t(tx0), s.row = std::uint16_t(ty0);
    s.area = area;
}

// The summary of a set-up record (the scalar definition; setupTriangles'
// lanes compute the same integers).
static inline TriangleSummary summarize(const RasterTriangle& r, const SetupJob& job)
{
    TriangleSummary s{nearestDepth(r), r.triangleId, TriangleSummary::kSeveralTiles, 0, 0, 0, r.frontFacing};
    placeInTile(s, job, r.minX, r.minY, r.maxX, r.maxY, std::uint32_t((r.maxX - r.minX + 1) * (r.maxY - r.minY + 1)));
    return s;
}

// Bytes after the last vertex's outcode that setupTriangles may read (its
// gathers load 4 bytes per outcode).
inline constexpr std::size_t kOutcodePadding = 3;

struct SetupProgress {
    std::uint32_t next;    // first mesh triangle not yet set up
    std::uint32_t written; // raster triangles written
};

struct KernelTable {
    Isa isa;
    const char* name; // "scalar", "sse4", "avx2", "avx512"
    int lanes;        // W

    // Visibility pass: coverage and the depth test, writing depth and slot,
    // for the triangles bin.visit lists, in that order (see TileBin).
    void (*rasterizeVisibility)(const TileBin& bin, TileBuffers& tile, TileCounters& counters);
    // Deferred lighting of the whole tile after the visibility pass: colours
    // every pixel whose slot is not 0 as bySlot[slot - 1] with
    // paramsBySlot[slot - 1] (those are exactly the pixels each triangle won).
    // vertexColors: some of those ShadeParams may have vertexColors set (when
    // false, none has: the kernel then runs without the code for them).
    void (*shadeTile)(const RasterTriangle* const* bySlot, const ShadeParams* const* paramsBySlot,
                      TileBuffers& tile, TileCounters& counters, bool vertexColors);
    // Forward path, the same triangles, slots and orders, triangles[i] lit
    // with bin.params[i]: coverage, depth, lighting and all writes in one pass.
    void (*rasterizeAndShade)(const TileBin& bin, TileBuffers& tile, TileCounters& counters);
    // The write-out of tile row y, one plane at a time, into local rows that
    // hold the tile width rounded up to 16 pixels (the caller copies the
    // tile's width of them out). Pixels whose slot is 0 get the background.
    // Colour as interleaved linear RGB floats:
    void (*packColorFloat)(const TileBuffers& tile, int y, const float background[3], float* color);
    // Colour as 8-bit pixels, toByte of each channel (bit for bit): bytes R,
    // G, B from the lowest, or B, G, R when bgra, alpha 255 in byte 3;
    // background is the whole background pixel. From tile.pixels8 when it is
    // set (whose bgra8 must then say the same).
    void (*packColor8)(const TileBuffers& tile, int y, std::uint32_t background, bool bgra, std::uint32_t* pixels);
    // Ids: each pixel's slot looked up in idOfSlot, whose entry 0 is the background's.
    void (*packIds)(const TileBuffers& tile, int y, const std::uint32_t* idOfSlot, std::uint32_t* ids);
    // assembleTriangle for mesh triangles [first, end), in order, into out:
    // the same records, byte for byte, but for flat colours (lit by the SIMD
    // lighting: within its tolerance), and summary[k] of out[k] (its
    // nearestDepth bit for bit); with job.groupSide, some steps of lanes
    // become a BackFaceGroup each instead (summary[k].group), whose
    // triangles the same call without groupSide sets up. Stops early (next
    // < end, possibly next == first) before a group of lanes whose records
    // might not fit the room left; with lanes * kMaxRasterTrianglesPerTriangle
    // records of room it always moves on.
    SetupProgress (*setupTriangles)(const SetupJob& job, std::uint32_t first, std::uint32_t end, RasterTriangle* out,
                                    TriangleSummary* summary, std::size_t capacity);
    // Vertex stage for vertices [begin, end) of a mesh: the same results as
    // geometry/vertex_stage.h (lit per vertex when mesh.shading is Gouraud),
    // projectVertex and computeOutcodes, bit for bit.
    void (*transformVertices)(const FrameContext& frame, const MeshFrame& mesh, std::size_t begin,
                              std::size_t end, ClipVertex* out, ScreenVertex* screen, std::uint8_t* outcodes);
};

// The best instruction set this CPU and OS support (CPUID and XGETBV).
Isa detectIsa();
// What the machine offers (machineIsa(), phongrast/render.h: detectIsa()
// capped by PHONGRAST_ISA) includes isa.
bool isaSupported(Isa isa);
// Caps a request to machineIsa() (Auto -> machineIsa()); falls back
// AVX-512 -> AVX2 -> SSE4.1 -> scalar.
Isa resolveIsa(Isa requested);
// The kernels of a supported (resolved) instruction set.
const KernelTable& kernelTable(Isa resolved);

} // namespace phongrast
