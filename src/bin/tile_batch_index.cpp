#include "bin/tile_batch_index.h"

#include "debug/dcheck.h"

namespace phongrast {
namespace {

// Calls f(tile) for each tile whose bin of `batch` holds an entry.
template <class F> void forEachBinnedTile(const TriangleBatch& batch, const TileGrid& grid, F&& f)
{
    if (batch.binStart.empty()) return; // no triangles
    for (int row = batch.tileY0; row <= batch.tileY1; ++row)
        for (int column = batch.tileX0; column <= batch.tileX1; ++column)
            if (batch.binSize(batch.binIndex(column, row)) != 0) f(row * grid.columns + column);
}

} // namespace

void TileBatchIndex::build(const TriangleBatch* batches, std::size_t count, const TileGrid& grid)
{
    PHONGRAST_DCHECK_LE(count, std::size_t(UINT32_MAX));
    const std::size_t tiles = std::size_t(grid.count());
    start_.assign(tiles + 1, 0);
    for (std::size_t b = 0; b < count; ++b)
        forEachBinnedTile(batches[b], grid, [&](int tile) { ++start_[std::size_t(tile) + 1]; });
    for (std::size_t t = 0; t < tiles; ++t) start_[t + 1] += start_[t];
    batches_.resize(start_[tiles]);
    next_.assign(start_.begin(), start_.end() - 1);
    for (std::size_t b = 0; b < count; ++b)
        forEachBinnedTile(batches[b], grid, [&](int tile) { batches_[next_[std::size_t(tile)]++] = std::uint32_t(b); });
}

} // namespace phongrast
