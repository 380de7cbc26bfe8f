#include "frame/tile_size_choice.h"

namespace phongrast {

TileSize chooseTileSize(const TileSizeEvidence& last, int threads)
{
    constexpr TileSize small{kSmallTileSide, kSmallTileSide}, large{kLargeTileSide, kLargeTileSide};
    if (last.trianglesRasterized == 0 || last.touchedTilePixels == 0) return small;
    const double pixelsPerTriangle = double(last.pixelsCovered) / double(last.trianglesRasterized);
    // The area the last frame's tiles touched, in 128 x 128 tiles.
    const double largeTiles = double(last.touchedTilePixels) / (double(kLargeTileSide) * kLargeTileSide);
    const double trianglesPerLargeTile = double(last.trianglesRasterized) / largeTiles;
    const bool wasLarge = last.tileWidth == kLargeTileSide && last.tileHeight == kLargeTileSide;
    const double slack = wasLarge ? kTileSizeHysteresis : 1;
    if (pixelsPerTriangle > kLargeTileMaxPixelsPerTriangle * slack ||
        trianglesPerLargeTile > kLargeTileMaxTriangles * slack ||
        largeTiles * slack < kLargeTileMinTilesPerThread * threads)
        return small;
    return large;
}

} // namespace phongrast
