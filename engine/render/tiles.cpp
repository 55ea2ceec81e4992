#include "engine/render/tiles.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>

#include <algorithm>

namespace illum {

void forEachTileInParallel(int width, int height,
                           const std::function<void(const Tile&)>& renderTile) {
    int tilesX = (width + kTileSize - 1) / kTileSize;
    int tilesY = (height + kTileSize - 1) / kTileSize;
    tbb::parallel_for(
        tbb::blocked_range2d<int>(0, tilesY, 1, 0, tilesX, 1),
        [&](const tbb::blocked_range2d<int>& range) {
            for (int ty = range.rows().begin(); ty < range.rows().end(); ++ty) {
                for (int tx = range.cols().begin(); tx < range.cols().end(); ++tx) {
                    int x0 = tx * kTileSize, y0 = ty * kTileSize;
                    renderTile(Tile{x0, y0, std::min(x0 + kTileSize, width),
                                    std::min(y0 + kTileSize, height), ty * tilesX + tx});
                }
            }
        });
}

}  // namespace illum
