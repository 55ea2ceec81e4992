#include "engine/render/tiles.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <stdexcept>

namespace illum {

Tile tileAt(int width, int height, int index) {
    int tilesX = (width + kTileSize - 1) / kTileSize;
    int x0 = (index % tilesX) * kTileSize, y0 = (index / tilesX) * kTileSize;
    return Tile{x0, y0, std::min(x0 + kTileSize, width), std::min(y0 + kTileSize, height),
                index};
}

void forEachTileInParallel(int width, int height,
                           const std::function<void(const Tile&)>& renderTile,
                           TileSource* source) {
    if (source) {  // one loop per thread of the arena, each taking tiles until none
        int count = tileCount(width, height, kTileSize);
        tbb::parallel_for(
            0, tbb::this_task_arena::max_concurrency(), 1,
            [&](int) {
                for (int index = source->next(); index >= 0; index = source->next()) {
                    if (index >= count)
                        throw std::out_of_range("tile index out of range");
                    renderTile(tileAt(width, height, index));
                }
            },
            tbb::simple_partitioner());
        return;
    }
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
