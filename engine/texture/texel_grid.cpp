#include "engine/texture/texel_grid.h"

#include <algorithm>
#include <cmath>

namespace illum {

namespace {

// Texel index `i` of a row or column of `size` under `wrap`; false when it is outside
// and the wrap is Black.
bool wrapIndex(int& i, int size, TextureWrap wrap) {
    if (unsigned(i) < unsigned(size)) return true;  // inside: every wrap keeps it
    switch (wrap) {
        case TextureWrap::Repeat:
            i %= size;
            if (i < 0) i += size;
            return true;
        case TextureWrap::Clamp:
            i = i < 0 ? 0 : (i >= size ? size - 1 : i);
            return true;
        case TextureWrap::Mirror: {
            if (i < 0) i = -i - 1;
            int period = i / size;
            i -= period * size;
            if (period & 1) i = size - 1 - i;
            return true;
        }
        case TextureWrap::Black:
            return i >= 0 && i < size;
    }
    return true;
}

// The position in texels of (s, t) less half a texel: its texel below and the fraction
// past it.
void texelPosition(float coordinate, int size, int& index, float& fraction) {
    float position = coordinate * float(size) - 0.5f;
    // Past int's range (or NaN): texel 0, as any far-off texel of a periodic image.
    if (!(std::abs(position) < 1e9f)) position = 0.0f;
    float below = std::floor(position);
    index = int(below);
    fraction = position - below;
}

}  // namespace

void TexelGrid::closest(float s, float t, TextureWrap wrapS, TextureWrap wrapT, int first,
                        int count, float missing, float* values) const {
    int x, y;
    float fx, fy;
    texelPosition(s, width, x, fx);
    texelPosition(t, height, y, fy);
    if (fx > 0.5f) ++x;
    if (fy > 0.5f) ++y;
    const bool inside = wrapIndex(x, width, wrapS) & wrapIndex(y, height, wrapT);
    if (!inside) x = y = 0;  // read as 0 below
    const float* texel =
        texels.data() + (size_t(y) * size_t(width) + size_t(x)) * channels;
    for (int k = 0; k < count; ++k) {
        int c = first + k;
        if (channels == 1 && c < 3) c = 0;
        values[k] = c >= channels ? missing : (inside ? texel[c] : 0.0f);
    }
}

void TexelGrid::bilinear(float s, float t, TextureWrap wrapS, TextureWrap wrapT,
                         int first, int count, float missing, float* values) const {
    int x, y;
    float fx, fy;
    texelPosition(s, width, x, fx);
    texelPosition(t, height, y, fy);
    int xs[2] = {x, x + 1}, ys[2] = {y, y + 1};
    bool insideX[2], insideY[2];
    for (int i = 0; i < 2; ++i) {
        insideX[i] = wrapIndex(xs[i], width, wrapS);
        insideY[i] = wrapIndex(ys[i], height, wrapT);
        if (!insideX[i]) xs[i] = 0;  // read as 0 below
        if (!insideY[i]) ys[i] = 0;
    }
    const float weightX[2] = {1.0f - fx, fx}, weightY[2] = {1.0f - fy, fy};
    // The four texels' first values, or null for one outside under Black.
    const float* corner[2][2];
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i)
            corner[j][i] =
                insideX[i] && insideY[j]
                    ? texels.data() + (size_t(ys[j]) * size_t(width) + size_t(xs[i])) *
                                          size_t(channels)
                    : nullptr;
    for (int k = 0; k < count; ++k) {
        int c = first + k;
        if (channels == 1 && c < 3) c = 0;
        if (c >= channels) {
            values[k] = missing;
            continue;
        }
        float rows[2];
        for (int j = 0; j < 2; ++j) {
            float left = corner[j][0] ? corner[j][0][c] : 0.0f;
            float right = corner[j][1] ? corner[j][1][c] : 0.0f;
            rows[j] = weightX[0] * left + weightX[1] * right;
        }
        values[k] = weightY[0] * rows[0] + weightY[1] * rows[1];
    }
}

void TexelPyramid::trilinear(float s, float t, float footprint, TextureWrap wrapS,
                             TextureWrap wrapT, int first, int count, float missing,
                             float* values) const {
    const int last = int(levels.size()) - 1;
    int coarse = -1;
    float blend = 0.0f;  // towards `coarse`
    for (int m = 0; m <= last; ++m) {
        float texels = footprint * float(std::min(levels[m].width, levels[m].height));
        if (texels <= 1.0f) {
            coarse = m;
            blend = std::clamp(2.0f * texels - 1.0f, 0.0f, 1.0f);
            break;
        }
    }
    if (coarse <= 0) {  // under a texel of the finest level, or past the coarsest
        levels[coarse == 0 ? 0 : last].bilinear(s, t, wrapS, wrapT, first, count, missing,
                                                values);
        return;
    }
    float fine[4] = {}, coarser[4] = {};
    if (blend < 1.0f)
        levels[coarse - 1].bilinear(s, t, wrapS, wrapT, first, count, missing, fine);
    if (blend > 0.0f)
        levels[coarse].bilinear(s, t, wrapS, wrapT, first, count, missing, coarser);
    for (int k = 0; k < count; ++k) {
        float sum = 0.0f;  // each level's weighted value, a level of weight 0 left out
        if (blend < 1.0f) sum += (1.0f - blend) * fine[k];
        if (blend > 0.0f) sum += blend * coarser[k];
        values[k] = sum;
    }
    // A channel past the image's is `missing` whatever the weights sum to.
    const int channels = levels[0].channels;
    for (int k = 0; k < count; ++k) {
        int c = first + k;
        if (!(channels == 1 && c < 3) && c >= channels) values[k] = missing;
    }
}

}  // namespace illum
