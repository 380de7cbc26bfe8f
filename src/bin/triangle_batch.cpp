#include "bin/triangle_batch.h"

#include "debug/dcheck.h"
#include "geometry/fixed_point.h"

#include <algorithm>
#include <cstddef>
#include <cstring>

namespace phongrast {
namespace {

bool tileOutside(const RasterTriangle& t, int x0, int y0, int x1, int y1)
{
    for (int i = 0; i < 3; ++i)
        if (maxEdgeOver(t, i, x0, y0, x1, y1) < 0) return true;
    return false;
}

// A record's pixel box, or a BackFaceGroup's in its place (at the same
// offsets, frame_data.h): read as bytes, whichever it is.
struct PixelBox {
    std::int16_t minX, minY, maxX, maxY;
};
static_assert(offsetof(RasterTriangle, maxY) == offsetof(RasterTriangle, minX) + 3 * sizeof(std::int16_t));
PixelBox boxOf(const RasterTriangle& record)
{
    PixelBox box;
    std::memcpy(&box, reinterpret_cast<const unsigned char*>(&record) + offsetof(RasterTriangle, minX), sizeof box);
    return box;
}

// Tiles per triangle above which each tile is tested against the edges: a
// long thin diagonal triangle's box holds many tiles it never touches.
constexpr int kEdgeTestTileCount = 4;

// The counting sort's storage, kept by each thread between the batches it
// bins. Reached once per batch, through the reference a call returns: in
// the shared library a thread_local's address is a call to __tls_get_addr,
// which GCC repeats at each use rather than keep, and would repeat again if
// binScratch() were inlined: in the pair loop below that was two calls, and
// the spills around them, per pair.
struct BinScratch {
    std::vector<std::uint32_t> singleTile, pairTile, pairTriangle;
    std::vector<std::uint32_t> gridCount; // per grid tile, see setupAndBin
    std::vector<std::uint64_t> gridArea;
    std::vector<std::uint32_t> gridGroups;
    std::vector<std::uint32_t> cursor; // each tile's next entry, for the fill
};
[[gnu::noinline]] BinScratch& binScratch()
{
    thread_local BinScratch scratch;
    return scratch;
}

} // namespace

void setupAndBin(const FrameContext& frame, const KernelTable& kernels, const ClipVertex* vertices,
                 const ScreenVertex* screen, const std::uint8_t* outcodes, const TileGrid& grid, TriangleBatch& batch,
                 int groupSide)
{
    batch.vertices = vertices;
    batch.screen = screen;
    batch.outcodes = outcodes;
    batch.triangleCount = 0;
    batch.clippedVertices.clear();
    batch.binStart.clear();
    batch.binEntries.clear();
    batch.binArea.clear();
    batch.binGroups.clear();
    batch.counters = {};
    batch.tileX0 = batch.tileY0 = 0;
    batch.tileX1 = batch.tileY1 = -1;
    // Set up in place, into the lent storage until set-up stops for room,
    // then into the spill vector, grown by at least the room the next group
    // may need (a big batch's at least doubles, so that heavy clipping costs
    // few copies).
    const std::size_t step = std::size_t(kernels.lanes) * kMaxRasterTrianglesPerTriangle;
    // Tile of a pixel coordinate: a shift for power-of-two tiles (the
    // default), else a division.
    const auto shiftOf = [](int size) { return (size & (size - 1)) == 0 ? __builtin_ctz(unsigned(size)) : -1; };
    const int shiftX = shiftOf(grid.tileWidth), shiftY = shiftOf(grid.tileHeight);
    const SetupJob job{&frame, batch.mesh, vertices, screen, outcodes, &batch.clippedVertices, &batch.counters,
                       shiftX, shiftY, groupSide};
    if (batch.summary.size() < batch.capacity) batch.summary.resize(batch.capacity);
    for (std::uint32_t t = batch.firstTriangle; t < batch.endTriangle;) {
        const std::size_t room = batch.capacity - batch.triangleCount;
        const SetupProgress p = kernels.setupTriangles(job, t, batch.endTriangle, batch.triangles + batch.triangleCount,
                                                       batch.summary.data() + batch.triangleCount, room);
        // Set-up wrote within the room it was given, and moved on unless the
        // room was short of a step.
        PHONGRAST_DCHECK_LE(p.written, room);
        PHONGRAST_DCHECK(p.next > t || room < step);
        t = p.next;
        batch.triangleCount += p.written;
        if (t == batch.endTriangle) continue;
        // Set-up stopped: the next group's records might not fit.
        const std::size_t group = std::min<std::size_t>(std::size_t(kernels.lanes), batch.endTriangle - t);
        const std::size_t grow = std::max(group * kMaxRasterTrianglesPerTriangle, batch.capacity);
        const bool lent = batch.triangles != batch.spill.data(); // else resize moves them
        batch.spill.resize(batch.triangleCount + grow);
        if (lent) std::copy_n(batch.triangles, batch.triangleCount, batch.spill.data());
        batch.triangles = batch.spill.data();
        batch.capacity = batch.spill.size();
        batch.summary.resize(batch.capacity); // keeps the first triangleCount
    }
    // A bin entry keeps the record's index in 30 bits (BinEntry::kIndex).
    PHONGRAST_DCHECK_LE(batch.triangleCount, BinEntry::kIndex);
    if (batch.triangleCount == 0) return;

    // Counting sort by tile that keeps each tile's triangles in submission
    // order: count, prefix sums, fill. A triangle inside one tile (most of a
    // dense mesh) remembers its tile; the others list their (tile, triangle)
    // pairs on the side, in order.
    const std::size_t tiles = std::size_t(grid.count());
    BinScratch& scratch = binScratch();
    std::vector<std::uint32_t>& singleTile = scratch.singleTile;
    std::vector<std::uint32_t>& pairTile = scratch.pairTile;
    std::vector<std::uint32_t>& pairTriangle = scratch.pairTriangle;
    constexpr std::uint32_t kSeveralTiles = 0xffffffffu;
    singleTile.resize(batch.triangleCount);
    pairTile.clear();
    pairTriangle.clear();
    // Counts and areas per grid tile, all zero between batches: the count
    // pass adds into them, and the copy into the batch's box-sized bins
    // zeroes the tiles it read (those in the box, the only ones counted).
    std::vector<std::uint32_t>& gridCount = scratch.gridCount;
    std::vector<std::uint64_t>& gridArea = scratch.gridArea;
    std::vector<std::uint32_t>& gridGroups = scratch.gridGroups;
    std::vector<std::uint32_t>& cursor = scratch.cursor;
    if (gridCount.size() < tiles || gridArea.size() < tiles || gridGroups.size() < tiles)
        gridCount.assign(tiles, 0), gridArea.assign(tiles, 0), gridGroups.assign(tiles, 0);
    if (cursor.size() < tiles) cursor.resize(tiles);
    std::uint64_t* binArea = gridArea.data();
    std::uint32_t* count = gridCount.data();
    std::uint32_t* groups = gridGroups.data();
    struct ZeroOnThrow { // the count pass allocates (the pairs): keep the invariant if it throws
        std::vector<std::uint32_t>& count;
        std::vector<std::uint64_t>& area;
        std::vector<std::uint32_t>& groups;
        bool done = false;
        ~ZeroOnThrow()
        {
            if (done) return;
            std::fill(count.begin(), count.end(), 0u);
            std::fill(area.begin(), area.end(), std::uint64_t(0));
            std::fill(groups.begin(), groups.end(), 0u);
        }
    } zeroOnThrow{gridCount, gridArea, gridGroups};
    const auto tileX = [&](int x) { return shiftX >= 0 ? x >> shiftX : x / grid.tileWidth; };
    const auto tileY = [&](int y) { return shiftY >= 0 ? y >> shiftY : y / grid.tileHeight; };
    int boxX0 = grid.columns, boxY0 = grid.rows, boxX1 = -1, boxY1 = -1; // the triangles' tiles
    const auto extendBox = [&](int tx0, int ty0, int tx1, int ty1) {
        boxX0 = std::min(boxX0, tx0), boxX1 = std::max(boxX1, tx1);
        boxY0 = std::min(boxY0, ty0), boxY1 = std::max(boxY1, ty1);
    };
    // One more triangle (or group) in tile's bin, `area` of its box in the tile.
    const auto addToTile = [&](std::uint32_t tile, std::uint64_t area, bool group) {
        ++count[tile];
        binArea[tile] += area;
        groups[tile] += group;
    };
    // The loops' bounds and arrays in locals: the stores into singleTile and
    // the counts (uint32) could otherwise alias batch.triangleCount and the
    // vectors' insides, which would be reloaded after every triangle.
    const std::uint32_t triangleCount = batch.triangleCount;
    const TriangleSummary* summaries = batch.summary.data();
    const RasterTriangle* records = batch.triangles;
    std::uint32_t* single = singleTile.data();
    const std::uint32_t columns = std::uint32_t(grid.columns);
    // The tile word of a summary (column | row << 16): equal for two
    // triangles in the same one tile.
    const auto tileWord = [summaries](std::uint32_t i) {
        return std::uint32_t(summaries[i].column) | std::uint32_t(summaries[i].row) << 16;
    };
    for (std::uint32_t i = 0; i < triangleCount;) {
        const TriangleSummary& summary = summaries[i];
        if (summary.column != TriangleSummary::kSeveralTiles) {
            // In one tile (most of a dense mesh), known from set-up: the record
            // is not read. Consecutive one-tile triangles of a dense mesh mostly
            // share their tile (a few dozen in a row): the run is counted in a
            // loop of its own, its sums in registers, and added to the tile
            // once (a store-to-load chain through the tile's count and areas
            // per triangle was the hottest part of binning).
            PHONGRAST_DCHECK_LT(summary.column, grid.columns);
            PHONGRAST_DCHECK_LT(summary.row, grid.rows);
            const std::uint32_t tile = std::uint32_t(summary.row) * columns + summary.column;
            const std::uint32_t word = tileWord(i);
            std::uint64_t area = 0;
            std::uint32_t runGroups = 0;
            std::uint32_t j = i;
            do {
                single[j] = tile;
                area += summaries[j].area;
                runGroups += summaries[j].group;
                ++j;
            } while (j < triangleCount && tileWord(j) == word);
            count[tile] += j - i;
            binArea[tile] += area;
            groups[tile] += runGroups;
            extendBox(summary.column, summary.row, summary.column, summary.row);
            i = j;
            continue;
        }
        const PixelBox r = boxOf(records[i]);
        const int tx0 = tileX(r.minX), tx1 = tileX(r.maxX);
        const int ty0 = tileY(r.minY), ty1 = tileY(r.maxY);
        // Set-up clipped the box to the image, so its tiles are the grid's.
        PHONGRAST_DCHECK(0 <= tx0 && tx0 <= tx1 && tx1 < grid.columns);
        PHONGRAST_DCHECK(0 <= ty0 && ty0 <= ty1 && ty1 < grid.rows);
        extendBox(tx0, ty0, tx1, ty1);
        if (tx0 == tx1 && ty0 == ty1) { // in one tile of a size set-up could not bin (not a power of two)
            single[i] = std::uint32_t(ty0 * grid.columns + tx0);
            addToTile(single[i], std::uint64_t(r.maxX - r.minX + 1) * std::uint64_t(r.maxY - r.minY + 1), summary.group);
            ++i;
            continue;
        }
        single[i] = kSeveralTiles;
        // A group has no edges to test (its box is a few tiles at most).
        const bool testEdges = !summary.group && (tx1 - tx0 + 1) * (ty1 - ty0 + 1) > kEdgeTestTileCount;
        for (int ty = ty0; ty <= ty1; ++ty)
            for (int tx = tx0; tx <= tx1; ++tx) {
                const int x0 = std::max(tx * grid.tileWidth, int(r.minX)), y0 = std::max(ty * grid.tileHeight, int(r.minY));
                const int x1 = std::min((tx + 1) * grid.tileWidth - 1, int(r.maxX));
                const int y1 = std::min((ty + 1) * grid.tileHeight - 1, int(r.maxY));
                if (testEdges && tileOutside(records[i], x0, y0, x1, y1)) continue;
                const std::uint32_t tile = std::uint32_t(ty * grid.columns + tx);
                pairTile.push_back(tile);
                pairTriangle.push_back(i);
                addToTile(tile, std::uint64_t(x1 - x0 + 1) * std::uint64_t(y1 - y0 + 1), summary.group);
            }
        ++i;
    }
    // Every triangle's box lies in the image, so the box is not empty.
    PHONGRAST_DCHECK(boxX0 <= boxX1 && boxY0 <= boxY1);
    const int boxColumns = boxX1 - boxX0 + 1;
    const std::size_t boxTiles = std::size_t(boxColumns) * std::size_t(boxY1 - boxY0 + 1);
    batch.binStart.assign(boxTiles + 1, 0);
    batch.binArea.resize(boxTiles);
    batch.binGroups.resize(boxTiles);
    zeroOnThrow.done = true; // nothing below allocates but the entries, after the grid counts are zero again
    batch.tileX0 = boxX0, batch.tileY0 = boxY0, batch.tileX1 = boxX1, batch.tileY1 = boxY1;
    // The grid's counts into the box's bins, as running sums (the sum in a
    // register, not reloaded from the slot just stored); each tile's cursor
    // where its bin starts.
    {
        std::uint32_t* start = batch.binStart.data();
        std::uint32_t sum = 0;
        std::size_t k = 0;
        for (int ty = boxY0; ty <= boxY1; ++ty)
            for (int tx = boxX0; tx <= boxX1; ++tx, ++k) {
                const std::size_t tile = std::size_t(ty) * std::size_t(grid.columns) + std::size_t(tx);
                cursor[tile] = sum;
                start[k + 1] = sum += count[tile];
                batch.binArea[k] = binArea[tile];
                batch.binGroups[k] = groups[tile];
                count[tile] = 0;
                binArea[tile] = 0;
                groups[tile] = 0;
            }
    }
    batch.binEntries.resize(batch.binStart[boxTiles]);
    BinEntry* entries = batch.binEntries.data();
    std::size_t pair = 0;
    // A run of one-tile triangles in the same tile is filled by a loop of its
    // own, the tile's cursor in a register (else each entry's slot would
    // chain through the store of the one before).
    const std::uint32_t* pairTriangles = pairTriangle.data();
    const std::size_t pairs = pairTriangle.size();
    std::uint32_t* cursors = cursor.data();
    const auto entryOf = [summaries](std::uint32_t i) {
        const TriangleSummary& summary = summaries[i];
        const std::uint32_t kind = summary.group ? BinEntry::kBackFacing | BinEntry::kGroup
                                   : summary.frontFacing ? 0u
                                                         : BinEntry::kBackFacing;
        return BinEntry{i | kind, summary.nearest, summary.triangleId};
    };
    for (std::uint32_t i = 0; i < triangleCount;) {
        const std::uint32_t tile = single[i];
        if (tile != kSeveralTiles) {
            std::uint32_t slot = cursors[tile], j = i;
            [[maybe_unused]] const std::uint32_t binEnd =
                dcheck::kOn ? batch.binStart[batch.binIndex(int(tile % columns), int(tile / columns)) + 1] : 0;
            do {
                PHONGRAST_DCHECK_LT(slot, binEnd); // each write inside its tile's slots, as counted
                entries[slot++] = entryOf(j++);
            } while (j < triangleCount && single[j] == tile);
            cursors[tile] = slot;
            i = j;
            continue;
        }
        // Stored field by field: a copy of the whole entry was built on the
        // stack in two stores and read back in loads that straddled them,
        // which store forwarding cannot serve (a stall per triangle).
        const BinEntry entry = entryOf(i);
        const std::uint32_t triangle = entry.triangle, triangleId = entry.triangleId;
        const float nearest = entry.nearest;
        for (; pair < pairs && pairTriangles[pair] == i; ++pair) {
            PHONGRAST_DCHECK_LT(cursors[pairTile[pair]],
                                batch.binStart[batch.binIndex(int(pairTile[pair] % columns), int(pairTile[pair] / columns)) + 1]);
            BinEntry& e = entries[cursors[pairTile[pair]]++];
            e.triangle = triangle;
            e.nearest = nearest;
            e.triangleId = triangleId;
        }
        ++i;
    }
    // Every counted slot was filled: the fill saw what the count saw.
    PHONGRAST_DCHECK_EQ(pair, pairTriangle.size());
    if constexpr (dcheck::kOn)
        for (int ty = boxY0; ty <= boxY1; ++ty)
            for (int tx = boxX0; tx <= boxX1; ++tx)
                PHONGRAST_DCHECK_EQ(cursor[std::size_t(ty) * std::size_t(grid.columns) + std::size_t(tx)],
                                    batch.binStart[batch.binIndex(tx, ty) + 1]);
}

} // namespace phongrast
