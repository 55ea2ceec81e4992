#pragma once
// The render's unit of work: independent kTileSize x kTileSize tiles of pixels, run in
// parallel under TBB. A tile depends on nothing but the scene, so it could be scheduled
// anywhere.

#include <functional>

namespace illum {

struct RenderResult;

// Pixels per side of a tile.
inline constexpr int kTileSize = 16;

struct Tile {
    int x0, y0, x1, y1;  // pixels [x0, x1) x [y0, y1)
    int index;           // row-major, in [0, tileCount)
};

inline int tileCount(int width, int height, int tileSize) {
    return ((width + tileSize - 1) / tileSize) * ((height + tileSize - 1) / tileSize);
}

// The tile with index `index` of a width x height image.
Tile tileAt(int width, int height, int index);

// Where a render takes its tiles from when it renders only some of them, handed out
// while it runs: a distributed render's share (cluster/).
class TileSource {
  public:
    virtual ~TileSource() = default;
    // The next tile's index, or -1 once there are no more for this render. Called from
    // any of the render's threads; may wait until the next tile is known.
    virtual int next() = 0;
    // Called once `tile`'s pixels are all written in `result` (which holds the whole
    // image), from the thread that rendered it.
    virtual void finished(const Tile& tile, const RenderResult& result) = 0;
};

// Calls renderTile once for each tile of a width x height image, from TBB's workers in
// the calling task arena; with `source`, once for each tile it hands out instead.
void forEachTileInParallel(int width, int height,
                           const std::function<void(const Tile&)>& renderTile,
                           TileSource* source = nullptr);

}  // namespace illum
