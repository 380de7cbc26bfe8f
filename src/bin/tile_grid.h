// The screen split into tiles: tile (i, j) covers pixels
// [i tileWidth, (i + 1) tileWidth) x [j tileHeight, (j + 1) tileHeight),
// cut at the image border. Tiles are numbered row by row from the top left.
#pragma once

#include <algorithm>

namespace phongrast {

struct TileGrid {
    int imageWidth, imageHeight;
    int tileWidth, tileHeight;
    int columns, rows;

    TileGrid(int width, int height, int tw, int th)
        : imageWidth(width), imageHeight(height), tileWidth(tw), tileHeight(th),
          columns((width + tw - 1) / tw), rows((height + th - 1) / th)
    {
    }
    int count() const { return columns * rows; }
    int x0(int tile) const { return (tile % columns) * tileWidth; }
    int y0(int tile) const { return (tile / columns) * tileHeight; }
    int width(int tile) const { return std::min(tileWidth, imageWidth - x0(tile)); }
    int height(int tile) const { return std::min(tileHeight, imageHeight - y0(tile)); }
};

} // namespace phongrast
