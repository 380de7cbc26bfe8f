// Which batches have triangles in each tile: a tile walks its own list
// instead of every batch of the frame. A scene of many small meshes has a
// batch per mesh, nearly all of them far from any one tile, and testing
// each against each tile made the tiles' work grow with tiles x meshes
// (README, "Many small meshes").
#pragma once

#include "bin/tile_grid.h"
#include "bin/triangle_batch.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace phongrast {

class TileBatchIndex {
public:
    // Lists, for every tile of grid, the batches whose bin of that tile is
    // not empty, in ascending order (submission order, which the tiles keep).
    // Reuses its storage from frame to frame.
    void build(const TriangleBatch* batches, std::size_t count, const TileGrid& grid);

    std::span<const std::uint32_t> of(int tile) const
    {
        return {batches_.data() + start_[std::size_t(tile)], batches_.data() + start_[std::size_t(tile) + 1]};
    }

private:
    std::vector<std::size_t> start_;     // tile t's list: batches_[start_[t] .. start_[t + 1])
    std::vector<std::uint32_t> batches_; // batch indices
    std::vector<std::size_t> next_;      // build's fill cursors, one per tile
};

} // namespace phongrast
