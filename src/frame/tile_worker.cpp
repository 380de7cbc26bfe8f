#include "frame/tile_worker.h"

#include "debug/dcheck.h"
#include "frame/srgb_table.h"
#include "frame/stream_rows.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <span>

namespace phongrast {
namespace {

// Deferred lighting pays a second walk over the tile's triangles; it wins
// once per-pixel lit triangles cover the tile more than about this many times
// over (sum of their box areas in the tile / tile area), i.e. once overdraw
// would otherwise light hidden pixels.
constexpr float kDeferredOverdraw = 1.5f;
// Box area counts by how much its lighting costs next to the visibility
// pass: a Gouraud or flat colour a twentieth, so that their tiles are drawn
// in one forward pass unless the boxes cover them some 30 times over. Once
// chosen as a quarter and an eighth; since the forward pass draws tiny spans
// in one window (coverage_simd.h), forward is as fast or faster on every
// frame of the benchmark set (README, Performance: session 13).

float lightingWeight(Shading s) { return s == Shading::Phong ? 1.0f : 0.05f; }

// Whether a tile's later triangles lie mostly in front of its earlier ones
// (a scene drawn back to front, say): drawn last to first then, the nearer
// ones come first and the tile's depth bound skips what they hide, for the
// same image (TileBin). Judged from up to 16 pairs (i, count - 1 - i) spread
// over the tile's triangles, by their nearest depths: cheap (no triangle is
// read), and a function of the triangles alone, so the image cannot depend
// on it or on the thread count.
bool laterInFront(const float* nearest, std::size_t count)
{
    const std::size_t pairs = std::min<std::size_t>(16, count / 2);
    int nearer = 0;
    for (std::size_t k = 0; k < pairs; ++k) {
        const std::size_t i = k * (count / 2) / pairs, j = count - 1 - i;
        nearer += nearest[j] < nearest[i] ? 1 : nearest[j] > nearest[i] ? -1 : 0;
    }
    return nearer > 0;
}

// n words of p set to the bits `word`, by the string store: it writes whole
// lines at a time, where a loop compiled for the baseline ISA (this file's)
// stores 16 bytes at a time, which made the clear a large part of drawTile.
void fillWords(void* p, std::size_t n, std::uint32_t word)
{
    asm volatile("rep stosl" : "+D"(p), "+c"(n) : "a"(word) : "memory");
}

// Colour planes are not cleared: a pixel's colour is read only where its
// slot says a triangle won it (writeTile puts the background elsewhere).
void clearTile(TileBuffers& b, TileScratch& s)
{
    const std::size_t n = std::size_t(b.stride) * std::size_t(b.height);
    fillWords(s.depth.data(), n, 0x3f800000u); // 1.0f
    std::fill_n(s.slot.begin(), n, 0u);
}

// Room for a tile row in the local rows: the width rounded up to whole
// vectors of 16 (the packers write whole vectors).
constexpr std::size_t kRow = tileRowStride(kMaxTileSide);

// Row y of a plane, from pixel x on.
template <class T> T* planeRow(const PlaneView& plane, int x, int y, std::size_t elementsPerPixel = 1)
{
    return reinterpret_cast<T*>(static_cast<unsigned char*>(plane.data) + std::size_t(y) * plane.rowBytes) +
           std::size_t(x) * elementsPerPixel;
}

// Interleaved floats to 8-bit sRGB pixels, through the exact table.
void encodeSrgb(const float* color, std::size_t width, const PixelLayout8& layout, std::uint32_t* pixels)
{
    const SrgbTable& table = srgbTable();
    for (std::size_t x = 0; x < width; ++x, color += 3) {
        std::uint32_t p = 0xff000000u;
        for (int c = 0; c < 3; ++c) p |= std::uint32_t(srgbByte(table, color[c])) << (8 * layout.offset[c]);
        pixels[x] = p;
    }
}

// Each plane the target has is written row by row: the kernels pack a tile
// row of it in the target's format into a small local row, which is then
// copied out (frame/stream_rows.h). The ids come from the per-slot tables
// gatherTriangles built from the bin entries: no record is read for them.
void writeTile(const TileBuffers& b, TileScratch& s, const TileJob& job)
{
    const TileOutput& out = *job.output;
    const RenderTarget& t = out.target;
    const KernelTable& kernels = *job.kernels;
    alignas(64) float color[3 * kRow];
    alignas(64) std::uint32_t words[kRow];
    const std::size_t width = std::size_t(b.width);
    // The packers write whole vectors: the local rows hold the width rounded up.
    PHONGRAST_DCHECK_LE(tileRowStride(b.width), kRow);
    for (int y = 0; y < b.height; ++y) {
        const int iy = b.y0 + y;
        if (t.color.data) {
            if (t.colorFormat == PixelFormat::RgbFloat) {
                kernels.packColorFloat(b, y, out.background, color);
                copyFloats(planeRow<float>(t.color, b.x0, iy, 3), color, 3 * width, out.stream);
            } else {
                if (out.layout.srgb) {
                    kernels.packColorFloat(b, y, out.background, color);
                    encodeSrgb(color, width, out.layout, words);
                } else {
                    kernels.packColor8(b, y, out.background8, out.layout.bgra, words);
                }
                copyWords(planeRow<std::uint32_t>(t.color, b.x0, iy), words, width, out.stream);
            }
        }
        if (t.depth.data)
            copyFloats(planeRow<float>(t.depth, b.x0, iy), s.depth.data() + std::size_t(y) * std::size_t(b.stride), width,
                       out.stream);
        if (t.triangleIds.data) {
            kernels.packIds(b, y, s.triangleIdOfSlot.data(), words);
            copyWords(planeRow<std::uint32_t>(t.triangleIds, b.x0, iy), words, width, out.stream);
        }
        if (t.objectIds.data) {
            kernels.packIds(b, y, s.objectIdOfSlot.data(), words);
            copyWords(planeRow<std::uint32_t>(t.objectIds, b.x0, iy), words, width, out.stream);
        }
    }
    streamFence();
}

// A tile no triangle touches (most of the image around a small model): one
// row of each plane's background (colour, depth 1, ids 0), made once and
// copied into every row, instead of clearing, packing and copying the
// tile's planes.
void writeEmptyTile(const TileBuffers& b, const TileJob& job)
{
    const TileOutput& out = *job.output;
    const RenderTarget& t = out.target;
    alignas(64) float color[3 * kRow], depth[kRow];
    alignas(64) std::uint32_t pixels[kRow], ids[kRow];
    const std::size_t width = std::size_t(b.width);
    PHONGRAST_DCHECK_LE(width, kRow);
    for (std::size_t x = 0; x < width; ++x) {
        for (int c = 0; c < 3; ++c) color[3 * x + std::size_t(c)] = out.background[c];
        pixels[x] = out.background8;
        depth[x] = 1.0f;
        ids[x] = 0;
    }
    const bool floats = t.colorFormat == PixelFormat::RgbFloat;
    for (int y = 0; y < b.height; ++y) {
        const int iy = b.y0 + y;
        if (t.color.data) {
            if (floats) copyFloats(planeRow<float>(t.color, b.x0, iy, 3), color, 3 * width, out.stream);
            else copyWords(planeRow<std::uint32_t>(t.color, b.x0, iy), pixels, width, out.stream);
        }
        if (t.depth.data) copyFloats(planeRow<float>(t.depth, b.x0, iy), depth, width, out.stream);
        if (t.triangleIds.data) copyWords(planeRow<std::uint32_t>(t.triangleIds, b.x0, iy), ids, width, out.stream);
        if (t.objectIds.data) copyWords(planeRow<std::uint32_t>(t.objectIds, b.x0, iy), ids, width, out.stream);
    }
    streamFence();
}

// What gatherTriangles found besides the triangles.
struct Gathered {
    double perPixelArea; // box area weighted by lighting cost (kDeferredOverdraw)
    // Records in scratch.visit: front faces first, slots rising, then back
    // faces, slots falling (BackFaceGroups are in scratch.groups instead).
    std::size_t fronts, backs;
    bool vertexColors;   // some triangle's ShadeParams has vertexColors (KernelTable::shadeTile)
    bool allFlat;        // every triangle is flat-shaded (TileBuffers::pixels8)
};

// The tile's triangles in submission order (slot k + 1 is triangles[k]),
// with their nearest depths and ids from the bin entries (no record is
// read), and the lighting work weighed (box areas summed exactly per batch,
// one mesh and so one weight each).
Gathered gatherTriangles(const TileJob& job, int tile, TileScratch& s)
{
    const TileGrid& grid = *job.grid;
    const int column = tile % grid.columns, row = tile / grid.columns;
    // A group holds a slot for each of its triangles (BackFaceGroup).
    const std::uint32_t groupLanes = std::uint32_t(job.kernels->lanes);
    const std::span<const std::uint32_t> binned = job.tileBatches->of(tile);
    std::size_t total = 0, slots = 0;
    for (const std::uint32_t bi : binned) {
        const TriangleBatch& batch = job.batches[bi];
        const std::uint32_t bin = batch.binIndex(column, row);
        const std::uint32_t count = batch.binSize(bin);
        PHONGRAST_DCHECK_GT(count, 0u);
        total += count;
        slots += count + std::size_t(batch.binGroups[bin]) * (groupLanes - 1);
        // Each batch's bin of this tile and its area were written by the front
        // end long ago: cache misses, a few per batch, that the copy below
        // would take one after another (a fifth of this function's time).
        __builtin_prefetch(&batch.binArea[bin]);
        __builtin_prefetch(batch.binEntries.data() + batch.binStart[bin]);
    }
    s.triangles.resize(slots);
    s.params.resize(slots);
    s.nearest.resize(slots);
    s.visit.resize(total);
    s.triangleIdOfSlot.resize(slots + 1);
    s.objectIdOfSlot.resize(slots + 1);
    s.triangleIdOfSlot[0] = s.objectIdOfSlot[0] = 0; // the background's
    s.groups.clear();
    Gathered g{0.0, 0, 0, false, true};
    if (total == 0) return g;
    // Front faces are listed from the start of visit, back faces from its end.
    std::uint32_t* frontOut = s.visit.data();
    std::uint32_t* backOut = s.visit.data() + total;
    // The copy writes through locals: a store through a vector's element
    // may alias another vector's data pointer, which would be loaded again
    // after every store.
    const RasterTriangle** const outTriangles = s.triangles.data();
    const ShadeParams** const outParams = s.params.data();
    float* const outNearest = s.nearest.data();
    std::uint32_t* const outTriangleIds = s.triangleIdOfSlot.data() + 1;
    std::uint32_t* const outObjectIds = s.objectIdOfSlot.data() + 1;
    const bool ids = job.output->ids;
    std::uint32_t k = 0;
    for (const std::uint32_t bi : binned) {
        const TriangleBatch& batch = job.batches[bi];
        const std::uint32_t bin = batch.binIndex(column, row);
        const std::uint32_t count = batch.binSize(bin);
        PHONGRAST_DCHECK_LT(batch.mesh->objectId, job.paramsPerMesh->size());
        const ShadeParams* params = &(*job.paramsPerMesh)[batch.mesh->objectId];
        const BinEntry* entry = batch.binEntries.data() + batch.binStart[bin];
        const RasterTriangle* triangles = batch.triangles;
        const std::uint32_t objectId = batch.mesh->objectId + 1;
        for (std::uint32_t e = 0; e < count; ++e, ++k) {
            // The entry names one of its batch's records; the slots hold what the first pass counted.
            PHONGRAST_DCHECK_LT(entry[e].triangle & BinEntry::kIndex, batch.triangleCount);
            PHONGRAST_DCHECK_LT(k, s.triangles.size());
            if (entry[e].triangle & BinEntry::kGroup) {
                // A group: a slot for each of its triangles, in submission order
                // like any other, filled in for those set up (setUpGroups; the
                // others are never read).
                const std::uint32_t record = entry[e].triangle & BinEntry::kIndex;
                __builtin_prefetch(triangles + record);
                s.groups.push_back({&batch, params, record, k, objectId, 0});
                // planVisits samples the slots' nearest depths.
                std::fill_n(s.nearest.begin() + k, groupLanes, entry[e].nearest);
                if constexpr (dcheck::kOn) std::fill_n(s.triangles.begin() + k, groupLanes, nullptr);
                k += groupLanes - 1;
                continue;
            }
            outTriangles[k] = triangles + (entry[e].triangle & BinEntry::kIndex);
            outParams[k] = params;
            outNearest[k] = entry[e].nearest;
            if (ids) {
                outTriangleIds[k] = entry[e].triangleId + 1;
                outObjectIds[k] = objectId;
            }
            // Branch-free: facing is unpredictable on a closed mesh.
            const bool backFacing = (entry[e].triangle & BinEntry::kBackFacing) != 0;
            *frontOut = k;
            backOut[-1] = k;
            frontOut += !backFacing;
            backOut -= backFacing;
        }
        g.perPixelArea += double(lightingWeight(params->shading)) * double(batch.binArea[bin]);
        g.vertexColors = g.vertexColors || params->vertexColors;
        g.allFlat = g.allFlat && params->shading == Shading::Flat;
    }
    PHONGRAST_DCHECK_EQ(k, s.triangles.size());
    g.fronts = std::size_t(frontOut - s.visit.data());
    g.backs = std::size_t(s.visit.data() + total - backOut);
    // Groups took no visits: the back faces move down to follow the fronts.
    if (g.fronts + g.backs < total) std::copy(backOut, backOut + g.backs, frontOut);
    return g;
}

// Sets up the triangles of the tile's BackFaceGroups that its depth bounds,
// as the calls so far left them, cannot show hidden (the rest are counted
// as hidden, their triangles never set up), and lists their records in
// scratch.groupVisit, each in the slot its group reserved. Returns how many.
std::size_t setUpGroups(const TileJob& job, const TileBuffers& b, TileScratch& s, TileCounters& counters)
{
    const KernelTable& kernels = *job.kernels;
    const std::size_t lanes = std::size_t(kernels.lanes);
    // First the groups the bounds cannot skip, kept at the front of s.groups:
    // only theirs need room for records.
    std::size_t kept = 0;
    for (const TileScratch::PendingGroup& pending : s.groups) {
        BackFaceGroup group;
        std::memcpy(&group, static_cast<const void*>(pending.batch->triangles + pending.record), sizeof group);
        PHONGRAST_DCHECK_EQ(group.lanes, lanes);
        // Binning put the group here: its box meets the tile.
        const int x0 = std::max(int(group.minX), b.x0) - b.x0, y0 = std::max(int(group.minY), b.y0) - b.y0;
        const int x1 = std::min(int(group.maxX), b.x0 + b.width - 1) - b.x0;
        const int y1 = std::min(int(group.maxY), b.y0 + b.height - 1) - b.y0;
        PHONGRAST_DCHECK(x0 <= x1 && y0 <= y1);
        const float bound = depthBoundOver(b, x0, y0, x1, y1);
        // The back faces' call is in any order: a tie may win (behindBound).
        if (bound < 1.0f && group.nearest > bound) {
            ++counters.hiddenByTileDepth;
            continue;
        }
        TileScratch::PendingGroup& keep = s.groups[kept++];
        keep = pending;
        keep.firstTriangle = group.firstTriangle;
    }
    s.groups.resize(kept);
    s.groupVisit.clear();
    s.groupRecords.resize(kept * lanes); // before any pointer into it is taken
    s.groupSummaries.resize(kept * lanes);
    RasterTriangle* records = s.groupRecords.data();
    TriangleSummary* summaries = s.groupSummaries.data();
    AssemblyCounters again; // the front end counted these triangles when it made their group
    for (const TileScratch::PendingGroup& pending : s.groups) {
        const TriangleBatch& batch = *pending.batch;
        const SetupJob setup{job.frame,       batch.mesh, batch.vertices, batch.screen, batch.outcodes,
                             &s.groupClipped, &again,     -1,             -1};
        const std::uint32_t first = pending.firstTriangle, end = first + std::uint32_t(lanes);
        const SetupProgress made = kernels.setupTriangles(setup, first, end, records, summaries, lanes);
        // The group's lanes need no clipping: one record each at most, and room for all.
        PHONGRAST_DCHECK_EQ(made.next, end);
        PHONGRAST_DCHECK_LE(made.written, lanes);
        for (std::uint32_t r = 0; r < made.written; ++r) {
            const RasterTriangle& t = records[r];
            if (t.maxX < b.x0 || t.minX >= b.x0 + b.width || t.maxY < b.y0 || t.minY >= b.y0 + b.height) continue;
            PHONGRAST_DCHECK(!t.frontFacing && t.triangleId >= first && t.triangleId < end);
            const std::uint32_t slot = pending.firstSlot + (t.triangleId - first);
            s.triangles[slot] = &t;
            s.params[slot] = pending.params;
            s.nearest[slot] = summaries[r].nearest;
            if (job.output->ids) {
                s.triangleIdOfSlot[slot + 1] = t.triangleId + 1;
                s.objectIdOfSlot[slot + 1] = pending.objectId;
            }
            s.groupVisit.push_back(slot);
        }
        records += made.written;
        summaries += made.written;
    }
    return s.groupVisit.size();
}

// The records' visit order, as up to two kernel calls (any order gives the
// same image, TileBin); the groups' triangles come in a call after them.
// Front faces first, when the tile has both kinds: they hide a closed
// mesh's back faces, which the depth bounds of the tile or, where the mesh's
// silhouette leaves pixels empty, of its blocks then skip (depth_simd.h).
// Else submission order, where ties need no slot test.
// Either way, last to first when later triangles lie in front (a scene
// drawn back to front). Measured against fronts first only where their boxes
// summed to twice the tile, for the back faces' tie test (SlotOrder::Any):
// as fast or faster on every frame of the benchmark set (README,
// Performance: session 14). moreAfter: another call follows (the groups'
// triangles), for which the last call here bounds the tile's depth.
int planVisits(TileScratch& s, const Gathered& g, TileBin bins[2], bool moreAfter)
{
    const std::size_t fronts = g.fronts, count = g.fronts + g.backs;
    const bool reversed = laterInFront(s.nearest.data(), s.nearest.size());
    const SlotOrder direction = reversed ? SlotOrder::Descending : SlotOrder::Ascending;
    std::uint32_t* const visit = s.visit.data();
    if (fronts > 0 && fronts < count) {
        // The back faces were listed from the end, so they are in reverse already.
        if (reversed) std::reverse(visit, visit + fronts);
        else std::reverse(visit + fronts, visit + count);
        // The back faces' slots are interleaved with the front faces'.
        bins[0] = {s.triangles.data(), s.params.data(), s.nearest.data(), visit, fronts, 1, direction, g.vertexColors};
        bins[1] = {s.triangles.data(), s.params.data(), s.nearest.data(), visit + fronts, count - fronts, 1,
                   SlotOrder::Any, g.vertexColors, moreAfter};
        return 2;
    }
    if (count == 0) return 0;
    // One kind: front faces are listed with slots rising, back faces falling.
    if ((fronts == 0) != reversed) std::reverse(visit, visit + count);
    bins[0] = {s.triangles.data(), s.params.data(), s.nearest.data(), visit, count, 1, direction, g.vertexColors,
               moreAfter};
    return 1;
}

// Every slot the tile's passes wrote names one of its triangles (slot k + 1
// is s.triangles[k]): deferred lighting reads records, and the write-out
// ids, through them, with no bound of their own.
void dcheckSlots(const TileBuffers& b, std::size_t slots)
{
    for (int y = 0; y < b.height; ++y)
        for (int x = 0; x < b.width; ++x)
            PHONGRAST_DCHECK_LE(b.slot[std::size_t(y) * std::size_t(b.stride) + std::size_t(x)], slots);
}

} // namespace

TileOutput::TileOutput(const RenderTarget& t, const glm::vec3& bg, int width, int height)
    : target(t), background{bg.x, bg.y, bg.z}, background8(0), layout(pixelLayout8(t.colorFormat)),
      shade(t.color.data != nullptr), ids(t.triangleIds.data != nullptr || t.objectIds.data != nullptr),
      forward8(shade && isEightBit(t.colorFormat) && !layout.srgb)
{
    std::size_t bytesPerPixel = t.color.data ? phongrast::bytesPerPixel(t.colorFormat) : 0;
    for (const PlaneView* p : {&t.depth, &t.triangleIds, &t.objectIds}) bytesPerPixel += p->data ? 4 : 0;
    stream = std::size_t(width) * std::size_t(height) * bytesPerPixel >= streamingThreshold();
    if (isEightBit(t.colorFormat)) {
        const SrgbTable& table = srgbTable();
        background8 = 0xff000000u;
        for (int c = 0; c < 3; ++c)
            background8 |= std::uint32_t(layout.srgb ? srgbByte(table, background[c]) : toByte(background[c]))
                           << (8 * layout.offset[c]);
    }
}

bool drawTile(const TileJob& job, int tile, TileScratch& s, TileCounters& counters)
{
    const TileGrid& grid = *job.grid;
    PHONGRAST_DCHECK(tile >= 0 && tile < grid.count());
    TileBuffers b;
    b.x0 = grid.x0(tile);
    b.y0 = grid.y0(tile);
    b.width = grid.width(tile);
    b.height = grid.height(tile);
    b.stride = tileRowStride(grid.tileWidth);
    // The tile lies in the frame, and is at most a grid tile: its rows are
    // written into the caller's planes, its planes hold a grid tile.
    PHONGRAST_DCHECK(b.x0 >= 0 && b.width >= 1 && b.width <= grid.tileWidth && b.x0 + b.width <= grid.imageWidth);
    PHONGRAST_DCHECK(b.y0 >= 0 && b.height >= 1 && b.height <= grid.tileHeight && b.y0 + b.height <= grid.imageHeight);
    const std::size_t n = std::size_t(b.stride) * std::size_t(grid.tileHeight);
    if (s.depth.size() < n) {
        s.depth.resize(n);
        s.red.resize(n);
        s.green.resize(n);
        s.blue.resize(n);
        s.slot.resize(n);
        s.pixels8.resize(n);
    }
    b.depth = s.depth.data();
    b.slot = s.slot.data();
    b.red = s.red.data();
    b.green = s.green.data();
    b.blue = s.blue.data();
    s.blockDepth.resize(boundBlockCount(grid.tileWidth, grid.tileHeight));
    b.blockDepth = s.blockDepth.data();

    const Gathered g = gatherTriangles(job, tile, s);
    // Slots are int32 in the kernels' lanes.
    PHONGRAST_DCHECK_LE(s.triangles.size(), std::size_t(INT32_MAX));
    if (s.triangles.empty()) {
        writeEmptyTile(b, job);
        return false;
    }
    clearTile(b, s);
    const KernelTable& kernels = *job.kernels;
    const std::uint64_t tileArea = std::uint64_t(b.width) * std::uint64_t(b.height);
    TileBin bins[2];
    const bool groups = !s.groups.empty();
    const int calls = planVisits(s, g, bins, groups);
    // Without a colour plane the tile resolves visibility alone: depth and
    // slots are exactly those of either shading path.
    const bool shade = job.output->shade;
    const bool deferred = !shade || g.perPixelArea > kDeferredOverdraw * double(tileArea);
    // Flat colours into 8-bit pixels are packed once per triangle: the
    // forward pass then stores one plane instead of three, and the
    // write-out only copies. Gouraud's would be packed per vector, which
    // measured slower than the float planes (README, Performance: session 16).
    if (!deferred && g.allFlat && job.output->forward8) {
        b.pixels8 = s.pixels8.data();
        b.bgra8 = job.output->layout.bgra;
    }
    const auto draw = [&](const TileBin& bin) {
        if (deferred) kernels.rasterizeVisibility(bin, b, counters);
        else kernels.rasterizeAndShade(bin, b, counters);
    };
    for (int c = 0; c < calls; ++c) draw(bins[c]);
    // Then the groups' triangles that the bounds the records left cannot
    // skip, after every other triangle: in any order.
    if (groups) {
        if (const std::size_t n = setUpGroups(job, b, s, counters))
            draw({s.triangles.data(), s.params.data(), s.nearest.data(), s.groupVisit.data(), n, 1, SlotOrder::Any,
                  g.vertexColors, false});
    }
    if constexpr (dcheck::kOn) dcheckSlots(b, s.triangles.size());
    if (deferred && shade) kernels.shadeTile(s.triangles.data(), s.params.data(), b, counters, g.vertexColors);
    writeTile(b, s, job);
    return true;
}

} // namespace phongrast
