// The rule that picks the tile size per frame (frame/tile_size_choice.h), on
// the counters of the benchmark frames at 1920x1080 (phongrast render SCENE
// --stats, Gouraud, 64x64 tiles unless said).
#include "frame/tile_size_choice.h"

#include <gtest/gtest.h>

using namespace phongrast;

namespace {

constexpr TileSize kSmall{64, 64}, kLarge{128, 128};

// rasterized, covered, touched tiles of 64 x 64 (whole ones: the figures
// below are of 1920 x 1080, whose last row of tiles is 56 pixels tall, but
// the sphere and Wuson.ply do not reach it).
TileSizeEvidence at64(std::uint64_t rasterized, std::uint64_t covered, std::uint64_t touched)
{
    return {rasterized, covered, touched * 64 * 64, 64, 64};
}

} // namespace

TEST(TileSizeChoice, NothingMeasuredGivesSmallTiles)
{
    EXPECT_EQ(chooseTileSize({}, 1), kSmall);
    EXPECT_EQ(chooseTileSize(at64(0, 0, 0), 2), kSmall);      // an empty frame
    EXPECT_EQ(chooseTileSize(at64(10, 0, 0), 2), kSmall);     // triangles, none on screen
}

TEST(TileSizeChoice, TrianglesOfTensOfPixelsGetLargeTiles)
{
    EXPECT_EQ(chooseTileSize(at64(10190, 957643, 262), 2), kLarge); // sphere:10000, 94 pixels a triangle
    EXPECT_EQ(chooseTileSize(at64(99026, 939423, 262), 2), kLarge); // sphere:100000, 9.5
    EXPECT_EQ(chooseTileSize(at64(20146, 692030, 204), 2), kLarge); // torus:20000, 34
    EXPECT_EQ(chooseTileSize(at64(3658, 163924, 40), 2), kLarge);   // Wuson.ply, 45, 10 large tiles
}

TEST(TileSizeChoice, LargeTrianglesKeepSmallTiles)
{
    EXPECT_EQ(chooseTileSize(at64(2024, 987178, 263), 2), kSmall); // sphere:2000, 488 pixels a triangle
    EXPECT_EQ(chooseTileSize(at64(1932, 731483, 209), 2), kSmall); // torus:2000, 379
    EXPECT_EQ(chooseTileSize(at64(32, 6853408, 510), 2), kSmall);  // quads:16
}

TEST(TileSizeChoice, CrowdedTilesKeepSmallTiles)
{
    // sphere:1000000: ~12700 rasterized triangles per 128 x 128 tile.
    EXPECT_EQ(chooseTileSize(at64(827412, 932552, 260), 2), kSmall);
    // At the bound of 4000 a large tile: 65.5 large tiles.
    EXPECT_EQ(chooseTileSize(at64(262000, 2620000, 262), 2), kLarge);
    EXPECT_EQ(chooseTileSize(at64(262100, 2621000, 262), 2), kSmall);
}

TEST(TileSizeChoice, TooFewTilesForTheWorkersKeepSmallTiles)
{
    // sphere:10000's 65.5 large tiles: enough for 16 workers, not for 17.
    EXPECT_EQ(chooseTileSize(at64(10190, 957643, 262), 16), kLarge);
    EXPECT_EQ(chooseTileSize(at64(10190, 957643, 262), 17), kSmall);
    // Wuson.ply's 10: two workers, not three.
    EXPECT_EQ(chooseTileSize(at64(3658, 163924, 40), 3), kSmall);
    // A 200 x 120 image drawn in one 1024 x 1024 tile is 1.5 large tiles,
    // not 64: the pixels counted are the image's.
    EXPECT_EQ(chooseTileSize({1000, 24000, 200 * 120, 1024, 1024}, 1), kSmall);
}

TEST(TileSizeChoice, AFrameAtABoundKeepsItsSize)
{
    // 200 pixels a triangle: past the bound (190) from small tiles, within
    // its 10% from large ones (which count a little more covered pixels).
    const TileSizeEvidence small = at64(5000, 1000000, 262);
    TileSizeEvidence large = small;
    large.tileWidth = large.tileHeight = 128;
    large.touchedTilePixels = 66 * 128 * 128;
    EXPECT_EQ(chooseTileSize(small, 2), kSmall);
    EXPECT_EQ(chooseTileSize(large, 2), kLarge);
    large.pixelsCovered = 1050000; // 210: past the bound by 10%
    EXPECT_EQ(chooseTileSize(large, 2), kSmall);
    // Other tile sizes (the options' own) are not the large size.
    TileSizeEvidence other = small;
    other.tileWidth = 128, other.tileHeight = 64;
    other.touchedTilePixels = 131 * 128 * 64;
    EXPECT_EQ(chooseTileSize(other, 2), kSmall);
}
