#pragma once
// Deterministic stratified sample positions inside a pixel: spp samples, one in each
// cell of a columns x rows grid; the same pixel and sample index give the same offset
// on any thread.

#include <cstdint>

#include "engine/math/types.h"

namespace illum {

// A 32-bit integer hash (lowbias32, public-domain constants by C. Wellons).
inline uint32_t hashBits(uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

// The shape of a pixel's sample grid: columns x rows cells, one sample in each.
struct SampleGrid {
    int columns = 1, rows = 1;
    int samples() const { return columns * rows; }
};

// The grid of `samplesPerPixel` samples: the divisor pair closest to square, columns >=
// rows (16 = 4 x 4, 8 = 4 x 2, 12 = 4 x 3, 7 = 7 x 1). Counts below 1 give one sample.
inline SampleGrid samplesPerAxis(int samplesPerPixel) {
    int samples = samplesPerPixel > 1 ? samplesPerPixel : 1;
    int rows = 1;
    while ((rows + 1) * (rows + 1) <= samples) ++rows;  // floor(sqrt(samples))
    while (samples % rows != 0) --rows;
    return SampleGrid{samples / rows, rows};
}

// Which cell of the grid sample `index` falls in, row by row.
struct Stratum {
    int column, row;
    SampleGrid grid;
    Stratum(int index, SampleGrid grid)
        : column(index % grid.columns), row(index / grid.columns), grid(grid) {}
};

// Offset in [0, 1)^2 of sample `index` (in `stratum`) of pixel (x, y), jittered within
// its cell; one sample per pixel is the pixel's centre.
inline Vec2 stratifiedOffset(int x, int y, int index, const Stratum& stratum) {
    uint32_t seed = hashBits(uint32_t(x) * 73856093u ^ uint32_t(y) * 19349663u ^
                             uint32_t(index) * 83492791u);
    float jitterX = float(seed & 0xffffu) * (1.0f / 65536.0f);
    float jitterY = float(seed >> 16) * (1.0f / 65536.0f);
    bool centre = stratum.grid.samples() == 1;
    float scaleX = 1.0f / float(stratum.grid.columns);
    float scaleY = 1.0f / float(stratum.grid.rows);
    return Vec2(centre ? 0.5f : (float(stratum.column) + jitterX) * scaleX,
                centre ? 0.5f : (float(stratum.row) + jitterY) * scaleY);
}

}  // namespace illum
