#pragma once
// Deterministic n x n stratified sample positions inside a pixel: the same pixel and
// sample index give the same offset on any thread.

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

// Which stratum of the n x n grid sample `index` falls in.
struct Stratum {
    int column, row, samplesPerAxis;
    Stratum(int index, int samplesPerAxis)
        : column(index % samplesPerAxis),
          row(index / samplesPerAxis),
          samplesPerAxis(samplesPerAxis) {}
};

// Offset in [0, 1)^2 of sample `index` (in `stratum`) of pixel (x, y), jittered within
// its stratum; one sample per pixel is the pixel's centre.
inline Vec2 stratifiedOffset(int x, int y, int index, const Stratum& stratum) {
    uint32_t seed = hashBits(uint32_t(x) * 73856093u ^ uint32_t(y) * 19349663u ^
                             uint32_t(index) * 83492791u);
    float jitterX = float(seed & 0xffffu) * (1.0f / 65536.0f);
    float jitterY = float(seed >> 16) * (1.0f / 65536.0f);
    bool centre = stratum.samplesPerAxis == 1;
    float scale = 1.0f / float(stratum.samplesPerAxis);
    return Vec2(centre ? 0.5f : (float(stratum.column) + jitterX) * scale,
                centre ? 0.5f : (float(stratum.row) + jitterY) * scale);
}

}  // namespace illum
