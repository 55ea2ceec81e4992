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

// Offset in [0, 1)^2 of sample `index` of pixel (x, y), jittered within its stratum;
// one sample per pixel is the pixel's centre.
inline Vec2 stratifiedOffset(int x, int y, int index, int samplesPerAxis) {
    if (samplesPerAxis == 1) return Vec2(0.5f);
    uint32_t seed = hashBits(uint32_t(x) * 73856093u ^ uint32_t(y) * 19349663u ^
                             uint32_t(index) * 83492791u);
    float jitterX = float(seed & 0xffffu) / 65536.0f;
    float jitterY = float(seed >> 16) / 65536.0f;
    int column = index % samplesPerAxis, row = index / samplesPerAxis;
    return Vec2((float(column) + jitterX) / float(samplesPerAxis),
                (float(row) + jitterY) / float(samplesPerAxis));
}

}  // namespace illum
