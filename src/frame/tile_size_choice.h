// The fast path's tile size when the options leave it to the renderer
// (RenderOptions::tileWidth = tileHeight = 0): square tiles of 64 or 128
// pixels a side, chosen from what the previous frame drew. The image is the
// same at either size (every kernel works relative to its triangle's box,
// never to the tile), so the choice changes only the time.
//
// Why the two sizes win on different frames (README, Performance, "Tile size
// chosen per frame"):
// - A triangle-tile pair costs a fixed few hundred instructions (gather,
//   clamping, depth bound, the row walk's set-up). Triangles of a few dozen
//   pixels make several pairs each at 64 x 64; 128 x 128 halves their pairs.
// - Large triangles gain nothing from fewer pairs and lose the finer tiles'
//   depth bounds, which skip a hidden pair whole.
// - Triangles of about a pixel crowd a tile: at 128 x 128 the records the
//   visibility pass prefetches for the deferred lighting no longer stay in
//   L2 next to the tile's planes until the lighting reads them.
// - Fewer tiles balance worse over the workers.
#pragma once

#include <cstdint>

namespace phongrast {

// What the rule reads of a frame: counters that depend little on the tile
// size it was drawn at (covered pixels per rasterized triangle moved by
// 0.5% between 64 and 128 on sphere:10000), and the pixels of the tiles that
// held a triangle (within the image).
struct TileSizeEvidence {
    std::uint64_t trianglesRasterized = 0;
    std::uint64_t pixelsCovered = 0;
    std::uint64_t touchedTilePixels = 0;
    int tileWidth = 0, tileHeight = 0; // of the frame measured
};

struct TileSize {
    int width, height;
    bool operator==(const TileSize&) const = default;
};

inline constexpr int kSmallTileSide = 64;
inline constexpr int kLargeTileSide = 128;
// Above this many covered pixels per rasterized triangle, 64 x 64: torus:2000
// (379) and sphere:2000 (488) cost more at 128 x 128, sphere:10000 (94) less.
inline constexpr double kLargeTileMaxPixelsPerTriangle = 190;
// Above this many rasterized triangles per 128 x 128 tile touched, 64 x 64:
// sphere:100000 (~1400) is faster at 128 x 128, sphere:1000000 (~11000) slower.
inline constexpr double kLargeTileMaxTriangles = 4000;
// Below this many touched 128 x 128 tiles per worker, 64 x 64: the workers'
// stealing needs tiles to spread (Wuson.ply's 10-15 such tiles are still
// faster than its 40-odd of 64 x 64 at 2 threads).
inline constexpr double kLargeTileMinTilesPerThread = 4;
// A frame drawn at 128 x 128 counts a little more covered pixels (fewer
// pairs are hidden whole by a tile's depth bound): it keeps its size until
// the measure passes the bound by this factor, so that a frame sitting at a
// bound does not flip between the sizes each frame.
inline constexpr double kTileSizeHysteresis = 1.1;

// The tile size of the next frame on `threads` workers, after a frame of the
// same image size that gave `last` (none yet: all zero, and 64 x 64).
TileSize chooseTileSize(const TileSizeEvidence& last, int threads);

} // namespace phongrast
