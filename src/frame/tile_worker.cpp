#include "frame/tile_worker.h"

#include "frame/stream_rows.h"

#include <algorithm>

namespace phongrast {
namespace {

// Deferred lighting pays a second walk over the tile's triangles; it wins
// once per-pixel lit triangles cover the tile more than about this many times
// over (sum of their box areas in the tile / tile area), i.e. once overdraw
// would otherwise light hidden pixels.
constexpr float kDeferredOverdraw = 1.5f;
// Box area counts by how much its lighting costs next to the visibility
// pass: Gouraud a quarter, a flat colour an eighth. Measured when chosen
// (callgrind, avx2): Gouraud on quads:16 (16 layers) is cheaper deferred
// (344 M vs 506 M instr/frame), on sphere:10000 (box area about 4x the tile's)
// forward (122 M vs 161 M). Still so after the lighting got cheaper (kernel
// benchmarks, avx512, ms, forward / deferred): Gouraud quads:16 21.0 / 14.0,
// sphere:10000 11.7 / 12.3; Phong sphere:10000 17.7 / 14.5.

float lightingWeight(Shading s) { return s == Shading::Phong ? 1.0f : s == Shading::Gouraud ? 0.25f : 0.125f; }

// Whether a tile's later triangles lie mostly in front of its earlier ones
// (a scene drawn back to front, say): drawn last to first then
// (KernelTable::rasterizeVisibility), the nearer ones come first and the
// tile's depth bound skips what they hide, for the same image. Judged from
// up to 16 pairs (i, count - 1 - i) spread over the tile's triangles, by the
// depth of each at its box origin: cheap, and a function of the triangles
// alone, so the image cannot depend on it or on the thread count.
bool laterInFront(const RasterTriangle* const* triangles, std::size_t count)
{
    const std::size_t pairs = std::min<std::size_t>(16, count / 2);
    int nearer = 0;
    for (std::size_t k = 0; k < pairs; ++k) {
        const std::size_t i = k * (count / 2) / pairs, j = count - 1 - i;
        const float early = triangles[i]->depth.c, late = triangles[j]->depth.c;
        nearer += late < early ? 1 : late > early ? -1 : 0;
    }
    return nearer > 0;
}

// Colour planes are not cleared: a pixel's colour is read only where its
// slot says a triangle won it (writeTile puts the background elsewhere).
void clearTile(TileBuffers& b, TileScratch& s)
{
    const std::size_t n = std::size_t(b.stride) * std::size_t(b.height);
    std::fill_n(s.depth.begin(), n, 1.0f);
    std::fill_n(s.slot.begin(), n, 0u);
}

// Room for a tile row in the framebuffer's layout: the width rounded up to
// whole vectors of 16 (packRow writes whole vectors).
constexpr std::size_t kRow = (kMaxTileSide + 15) / 16 * 16;

// Streams one tile row (image row y, width pixels from x0) into the
// framebuffer's planes.
void streamRow(Framebuffer& fb, int x0, int y, std::size_t width, const float* depth, const float* color,
               const std::uint32_t* triangleId, const std::uint32_t* objectId)
{
    const std::size_t p0 = fb.index(x0, y);
    streamFloats(fb.depth.data() + p0, depth, width);
    streamFloats(fb.color.data() + 3 * p0, color, 3 * width);
    streamWords(fb.triangleId.data() + p0, triangleId, width);
    streamWords(fb.objectId.data() + p0, objectId, width);
}

// Each row is assembled in the framebuffer's layout (interleaved RGB, ids)
// in small local buffers by the kernels' packRow, then streamed out
// (frame/stream_rows.h). The ids come from per-slot tables built here once
// per tile: a slot's triangle and mesh are looked up once, not per pixel.
void writeTile(const TileBuffers& b, TileScratch& s, const TileJob& job)
{
    const ShadeParams* meshParams = job.paramsPerMesh->data();
    const std::size_t slots = s.triangles.size();
    s.triangleIdOfSlot.resize(slots + 1);
    s.objectIdOfSlot.resize(slots + 1);
    s.triangleIdOfSlot[0] = s.objectIdOfSlot[0] = 0;
    for (std::size_t k = 0; k < slots; ++k) {
        s.triangleIdOfSlot[k + 1] = s.triangles[k]->triangleId + 1;
        s.objectIdOfSlot[k + 1] = std::uint32_t(s.params[k] - meshParams) + 1;
    }
    const float background[3] = {job.background.x, job.background.y, job.background.z};
    alignas(64) float color[3 * kRow];
    alignas(64) std::uint32_t triangleId[kRow], objectId[kRow];
    for (int y = 0; y < b.height; ++y) {
        job.kernels->packRow(b, y, s.triangleIdOfSlot.data(), s.objectIdOfSlot.data(), background, color, triangleId,
                             objectId);
        streamRow(*job.out, b.x0, b.y0 + y, std::size_t(b.width), s.depth.data() + std::size_t(y) * std::size_t(b.stride),
                  color, triangleId, objectId);
    }
    streamFence();
}

// A tile no triangle touches (most of the image around a small model): one
// row of background colour, depth 1 and ids 0, made once and streamed into
// every row, instead of clearing, packing and copying the tile's planes.
void writeEmptyTile(const TileBuffers& b, const TileJob& job)
{
    alignas(64) float color[3 * kRow], depth[kRow];
    alignas(64) std::uint32_t ids[kRow];
    const std::size_t width = std::size_t(b.width);
    for (std::size_t x = 0; x < width; ++x) {
        color[3 * x] = job.background.x, color[3 * x + 1] = job.background.y, color[3 * x + 2] = job.background.z;
        depth[x] = 1.0f;
        ids[x] = 0;
    }
    for (int y = 0; y < b.height; ++y) streamRow(*job.out, b.x0, b.y0 + y, width, depth, color, ids, ids);
    streamFence();
}

} // namespace

bool drawTile(const TileJob& job, int tile, TileScratch& s, TileCounters& counters)
{
    const TileGrid& grid = *job.grid;
    TileBuffers b;
    b.x0 = grid.x0(tile);
    b.y0 = grid.y0(tile);
    b.width = grid.width(tile);
    b.height = grid.height(tile);
    b.stride = (grid.tileWidth + 15) / 16 * 16;
    const std::size_t n = std::size_t(b.stride) * std::size_t(grid.tileHeight);
    if (s.depth.size() < n) {
        s.depth.resize(n);
        s.red.resize(n);
        s.green.resize(n);
        s.blue.resize(n);
        s.slot.resize(n);
    }
    b.depth = s.depth.data();
    b.slot = s.slot.data();
    b.red = s.red.data();
    b.green = s.green.data();
    b.blue = s.blue.data();

    // Gather the tile's triangles in submission order and weigh the lighting
    // work (box areas summed exactly per batch, one mesh and so one weight each).
    std::size_t total = 0;
    for (std::size_t bi = 0; bi < job.batchCount; ++bi) total += job.batches[bi].binSize(tile);
    s.triangles.resize(total);
    s.params.resize(total);
    const RasterTriangle** triangleOut = s.triangles.data();
    const ShadeParams** paramsOut = s.params.data();
    double perPixelArea = 0.0;
    for (std::size_t bi = 0; bi < job.batchCount && total > 0; ++bi) {
        const TriangleBatch& batch = job.batches[bi];
        const std::uint32_t count = batch.binSize(tile);
        if (count == 0) continue;
        const ShadeParams* params = &(*job.paramsPerMesh)[batch.mesh->objectId];
        const std::uint32_t* entry = batch.binEntries.data() + batch.binStart[tile];
        const RasterTriangle* triangles = batch.triangles;
        for (std::uint32_t k = 0; k < count; ++k) {
            *triangleOut++ = triangles + entry[k];
            *paramsOut++ = params;
        }
        perPixelArea += double(lightingWeight(params->shading)) * double(batch.binArea[tile]);
    }
    if (s.triangles.empty()) {
        writeEmptyTile(b, job);
        return false;
    }
    clearTile(b, s);
    const KernelTable& k = *job.kernels;
    const std::size_t count = s.triangles.size();
    const bool reversed = laterInFront(s.triangles.data(), count);
    if (perPixelArea > kDeferredOverdraw * double(b.width) * double(b.height)) {
        k.rasterizeVisibility(s.triangles.data(), count, 1, reversed, b, counters);
        k.shadeTile(s.triangles.data(), s.params.data(), b, counters);
    } else {
        k.rasterizeAndShade(s.triangles.data(), s.params.data(), count, 1, reversed, b, counters);
    }
    writeTile(b, s, job);
    return count > 0;
}

} // namespace phongrast
