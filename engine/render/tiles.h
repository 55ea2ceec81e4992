#pragma once
// The render's unit of work: independent kTileSize x kTileSize tiles of pixels, run in
// parallel under TBB. A tile depends on nothing but the scene, so it could be scheduled
// anywhere.

#include <functional>

namespace illum {

// Pixels per side of a tile.
inline constexpr int kTileSize = 16;

struct Tile {
    int x0, y0, x1, y1;  // pixels [x0, x1) x [y0, y1)
    int index;           // row-major, in [0, tileCount)
};

inline int tileCount(int width, int height, int tileSize) {
    return ((width + tileSize - 1) / tileSize) * ((height + tileSize - 1) / tileSize);
}

// Calls renderTile once for each tile of a width x height image, from TBB's workers in
// the calling task arena.
void forEachTileInParallel(int width, int height,
                           const std::function<void(const Tile&)>& renderTile);

}  // namespace illum
