#include "engine/texture/texel_grid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "engine/texture/texel_grid_wide.h"

namespace illum {

namespace {

// Texel index `i` of a row or column of `size` under `wrap`; false when it is outside
// and the wrap is Black.
bool wrapOutside(int& i, int size, TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::Repeat:
            if ((size & (size - 1)) == 0) return i &= size - 1, true;  // a power of two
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

inline bool wrapIndex(int& i, int size, TextureWrap wrap) {
    return unsigned(i) < unsigned(size) || wrapOutside(i, size, wrap);  // inside: kept
}

// The position in texels of (s, t) less half a texel: its texel below and the fraction
// past it.
void texelPosition(float coordinate, int size, int& index, float& fraction) {
    float position = coordinate * float(size) - 0.5f;
    // Past int's range (or NaN): texel 0, as any far-off texel of a periodic image.
    position = std::abs(position) < 1e9f ? position : 0.0f;
    // floor(position), exactly, without a call: truncated, less 1 below a negative
    // fraction (a position past 2^23 is whole, and converts back to itself).
    const int truncated = int(position);
    index = truncated - int(position < float(truncated));
    fraction = position - float(index);
}

// Value c of texel `texel` (its index times the channel count), from floats or codes.
struct FloatValues {
    const float* values;
    float operator()(size_t texel, int c) const { return values[texel + size_t(c)]; }
};
struct CodedValues {
    const uint8_t* codes;
    const float* palette;
    float operator()(size_t texel, int c) const {
        return palette[256 * size_t(c) + codes[texel + size_t(c)]];
    }
};

// read(values) with the grid's values as they are held: floats or codes.
template <typename Read>
void withValues(const TexelGrid& grid, const Read& read) {
    if (grid.codes.empty()) {
        read(FloatValues{grid.texels.data()});
    } else {
        read(CodedValues{grid.codes.data(), grid.palette.data()});
    }
}

// The texel nearest (s, t), before wrapping.
inline void nearestTexel(const TexelGrid& grid, float s, float t, int& x, int& y) {
    float fx, fy;
    texelPosition(s, grid.width, x, fx);
    texelPosition(t, grid.height, y, fy);
    x += int(fx > 0.5f);  // the nearer texel, without a branch on the data
    y += int(fy > 0.5f);
}

// `count` values from channel `first` of texel (x, y) under the wraps. Inline:
// closest16's loop over the lanes keeps the grid's layout in registers.
template <typename Values>
__attribute__((always_inline)) inline void readTexel(const TexelGrid& grid,
                                                     const Values& value, int x, int y,
                                                     TextureWrap wrapS, TextureWrap wrapT,
                                                     int first, int count, float missing,
                                                     float* values) {
    const bool inside =
        wrapIndex(x, grid.width, wrapS) & wrapIndex(y, grid.height, wrapT);
    if (!inside) x = y = 0;  // read as 0 below
    const size_t texel =
        (size_t(y) * size_t(grid.width) + size_t(x)) * size_t(grid.channels);
    for (int k = 0; k < count; ++k) {
        int c = first + k;
        if (grid.channels == 1 && c < 3) c = 0;
        values[k] = c >= grid.channels ? missing : (inside ? value(texel, c) : 0.0f);
    }
}

template <typename Values>
void readClosest(const TexelGrid& grid, const Values& value, float s, float t,
                 TextureWrap wrapS, TextureWrap wrapT, int first, int count,
                 float missing, float* values) {
    int x, y;
    nearestTexel(grid, s, t, x, y);
    readTexel(grid, value, x, y, wrapS, wrapT, first, count, missing, values);
}

template <typename Values>
__attribute__((always_inline)) inline void readBilinear(
    const TexelGrid& grid, const Values& value, float s, float t, TextureWrap wrapS,
    TextureWrap wrapT, int first, int count, float missing, float* values) {
    int x0, y0;
    float fx, fy;
    texelPosition(s, grid.width, x0, fx);
    texelPosition(t, grid.height, y0, fy);
    int x1 = x0 + 1, y1 = y0 + 1;
    const bool inX0 = wrapIndex(x0, grid.width, wrapS),
               inX1 = wrapIndex(x1, grid.width, wrapS);
    const bool inY0 = wrapIndex(y0, grid.height, wrapT),
               inY1 = wrapIndex(y1, grid.height, wrapT);
    // The four texels' indices; one outside under Black reads 0 (and is index 0).
    const size_t stride = size_t(grid.channels), width = size_t(grid.width);
    auto index = [&](bool inside, int x, int y) {
        return inside ? (size_t(y) * width + size_t(x)) * stride : 0;
    };
    const bool in00 = inY0 && inX0, in01 = inY0 && inX1, in10 = inY1 && inX0,
               in11 = inY1 && inX1;
    const size_t i00 = index(in00, x0, y0), i01 = index(in01, x1, y0),
                 i10 = index(in10, x0, y1), i11 = index(in11, x1, y1);
    const bool inside = in00 && in01 && in10 && in11;
    const float weightX0 = 1.0f - fx, weightY0 = 1.0f - fy;
    for (int k = 0; k < count; ++k) {
        int c = first + k;
        if (grid.channels == 1 && c < 3) c = 0;
        if (c >= grid.channels) {
            values[k] = missing;
            continue;
        }
        float v00, v01, v10, v11;
        if (inside) {
            v00 = value(i00, c), v01 = value(i01, c), v10 = value(i10, c),
            v11 = value(i11, c);
        } else {
            v00 = in00 ? value(i00, c) : 0.0f;
            v01 = in01 ? value(i01, c) : 0.0f;
            v10 = in10 ? value(i10, c) : 0.0f;
            v11 = in11 ? value(i11, c) : 0.0f;
        }
        const float row0 = weightX0 * v00 + fx * v01, row1 = weightX0 * v10 + fx * v11;
        values[k] = weightY0 * row0 + fy * row1;
    }
}

uint32_t bitsOf(float v) {
    uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    return bits;
}

// Channel c's values as codes into `palette`, numbered as they first appear (a
// hash of their bits): false past 256 different values. The palette holds the values
// themselves, bit for bit.
bool packChannel(const TexelGrid& grid, int c, float* palette, uint8_t* codes) {
    constexpr uint32_t kSlots = 1024;  // a power of two, four times the codes
    std::array<uint32_t, kSlots> keys;
    std::array<int16_t, kSlots> slotCode;
    slotCode.fill(-1);
    int distinct = 0;
    const size_t stride = size_t(grid.channels), count = grid.texels.size() / stride;
    for (size_t i = 0; i < count; ++i) {
        const float v = grid.texels[i * stride + size_t(c)];
        const uint32_t bits = bitsOf(v);
        uint32_t slot = (bits * 2654435761u) >> 22;  // the top 10 bits
        while (slotCode[slot] >= 0 && keys[slot] != bits)
            slot = (slot + 1) & (kSlots - 1);
        if (slotCode[slot] < 0) {
            if (distinct == 256) return false;
            keys[slot] = bits;
            slotCode[slot] = int16_t(distinct);
            palette[distinct++] = v;
        }
        codes[i * stride + size_t(c)] = uint8_t(slotCode[slot]);
    }
    return true;
}

}  // namespace

bool TexelGrid::pack() {
    if (texels.empty() || channels <= 0 || !codes.empty()) return false;
    std::vector<float> table(size_t(channels) * 256, 0.0f);
    std::vector<uint8_t> packed(texels.size() + kCodePadding);
    for (int c = 0; c < channels; ++c) {
        if (!packChannel(*this, c, table.data() + 256 * size_t(c), packed.data()))
            return false;
    }
    codes = std::move(packed);
    palette = std::move(table);
    std::vector<float>().swap(texels);
    return true;
}

void TexelGrid::closest(float s, float t, TextureWrap wrapS, TextureWrap wrapT, int first,
                        int count, float missing, float* values) const {
    withValues(*this, [&](const auto& value) {
        readClosest(*this, value, s, t, wrapS, wrapT, first, count, missing, values);
    });
}

void TexelGrid::bilinear(float s, float t, TextureWrap wrapS, TextureWrap wrapT,
                         int first, int count, float missing, float* values) const {
    withValues(*this, [&](const auto& value) {
        readBilinear(*this, value, s, t, wrapS, wrapT, first, count, missing, values);
    });
}

namespace {

// read(s, t, one) at each active lane, scattered into values[k * 16 + lane].
template <typename Read>
void forLanes16(const float* s, const float* t, uint16_t active, int count, float* values,
                const Read& read) {
    float one[4];
    for (int lane = 0; lane < 16; ++lane) {
        if (!(active >> lane & 1)) continue;
        read(s[lane], t[lane], one);
        for (int k = 0; k < count; ++k) values[k * 16 + lane] = one[k];
    }
}

}  // namespace

void TexelGrid::closest16(const float* s, const float* t, uint16_t active,
                          TextureWrap wrapS, TextureWrap wrapT, int first, int count,
                          float missing, float* values, WideReads wide) const {
    if (wide == WideReads::Avx512)
        return closestAvx512(*this, s, t, active, wrapS, wrapT, first, count, missing,
                             values);
    if (wide == WideReads::Avx2)
        return closestAvx2(*this, s, t, active, wrapS, wrapT, first, count, missing,
                           values);
    alignas(64) int x[16], y[16];  // every lane's texel in one vector loop, then reads
    for (int lane = 0; lane < 16; ++lane)
        nearestTexel(*this, s[lane], t[lane], x[lane], y[lane]);
    withValues(*this, [&](const auto& value) {
        float one[4];
        for (int lane = 0; lane < 16; ++lane) {
            if (!(active >> lane & 1)) continue;
            readTexel(*this, value, x[lane], y[lane], wrapS, wrapT, first, count, missing,
                      one);
            for (int k = 0; k < count; ++k) values[k * 16 + lane] = one[k];
        }
    });
}

void TexelGrid::bilinear16(const float* s, const float* t, uint16_t active,
                           TextureWrap wrapS, TextureWrap wrapT, int first, int count,
                           float missing, float* values, WideReads wide) const {
    if (wide == WideReads::Avx512)
        return bilinearAvx512(*this, s, t, active, wrapS, wrapT, first, count, missing,
                              values);
    if (wide == WideReads::Avx2)
        return bilinearAvx2(*this, s, t, active, wrapS, wrapT, first, count, missing,
                            values);
    withValues(*this, [&](const auto& value) {
        forLanes16(s, t, active, count, values, [&](float si, float ti, float* one) {
            readBilinear(*this, value, si, ti, wrapS, wrapT, first, count, missing, one);
        });
    });
}

namespace {

// The shorter side of each of the pyramid's levels (at most kMostLevels), as floats.
constexpr int kMostLevels = 32;  // a 2^31-texel side has 32 levels
int levelSides(const TexelPyramid& pyramid, float* sides) {
    const int levels = std::min(int(pyramid.levels.size()), kMostLevels);
    for (int m = 0; m < levels; ++m)
        sides[m] = float(std::min(pyramid.levels[m].width, pyramid.levels[m].height));
    return levels;
}

// The level pair trilinear reads at `footprint` (TexelPyramid::trilinear): `coarse`, the
// first level m where footprint x sides[m] <= 1 (-1 past every level), and the weight
// towards it. The sides shrink with m, so m is the count of levels before it: no
// branch, and NaN is past every level, as the first-level search finds.
inline void trilinearLevels(const float* sides, int levels, float footprint, int& coarse,
                            float& blend) {
    int before = 0;
    for (int m = 0; m < levels; ++m) before += int(!(footprint * sides[m] <= 1.0f));
    coarse = before < levels ? before : -1;
    const float texels = footprint * sides[coarse < 0 ? 0 : coarse];
    blend = coarse < 0 ? 0.0f : std::clamp(2.0f * texels - 1.0f, 0.0f, 1.0f);
}

// Trilinear at one point between levels `coarse` and the one before it (trilinearLevels),
// each level read by bilinear(level, values).
template <typename Bilinear>
__attribute__((always_inline)) inline void readTrilinear(const TexelPyramid& pyramid,
                                                         int coarse, float blend,
                                                         int first, int count,
                                                         float missing, float* values,
                                                         const Bilinear& bilinear) {
    const std::vector<TexelGrid>& levels = pyramid.levels;
    const int last = int(levels.size()) - 1;
    if (coarse <= 0) {  // under a texel of the finest level, or past the coarsest
        bilinear(levels[coarse == 0 ? 0 : last], values);
        return;
    }
    float fine[4] = {}, coarser[4] = {};
    if (blend < 1.0f) bilinear(levels[coarse - 1], fine);
    if (blend > 0.0f) bilinear(levels[coarse], coarser);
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

}  // namespace

void TexelPyramid::trilinear(float s, float t, float footprint, TextureWrap wrapS,
                             TextureWrap wrapT, int first, int count, float missing,
                             float* values) const {
    float sides[kMostLevels];
    const int levels = levelSides(*this, sides);
    int coarse;
    float blend;
    trilinearLevels(sides, levels, footprint, coarse, blend);
    readTrilinear(*this, coarse, blend, first, count, missing, values,
                  [&](const TexelGrid& level, float* out) {
                      level.bilinear(s, t, wrapS, wrapT, first, count, missing, out);
                  });
}

bool TexelPyramid::readsWide(TextureWrap wrapS, TextureWrap wrapT,
                             WideReads reads) const {
    return !levels.empty() &&
           std::all_of(levels.begin(), levels.end(), [&](const TexelGrid& level) {
               return wideReads(level, wrapS, wrapT, reads);
           });
}

void TexelPyramid::trilinear16(const float* s, const float* t, const float* footprint,
                               uint16_t active, TextureWrap wrapS, TextureWrap wrapT,
                               int first, int count, float missing, float* values,
                               WideReads wide) const {
    float sides[kMostLevels];
    const int levels = levelSides(*this, sides);
    if (wide == WideReads::Avx512)
        return trilinearAvx512(*this, sides, levels, s, t, footprint, active, wrapS,
                               wrapT, first, count, missing, values);
    if (wide == WideReads::Avx2)
        return trilinearAvx2(*this, sides, levels, s, t, footprint, active, wrapS, wrapT,
                             first, count, missing, values);
    alignas(64) int coarse[16];
    alignas(64) float blend[16];
    for (int lane = 0; lane < 16; ++lane)
        trilinearLevels(sides, levels, footprint[lane], coarse[lane], blend[lane]);
    float one[4];
    for (int lane = 0; lane < 16; ++lane) {
        if (!(active >> lane & 1)) continue;
        readTrilinear(*this, coarse[lane], blend[lane], first, count, missing, one,
                      [&](const TexelGrid& level, float* out) {
                          withValues(level, [&](const auto& value) {
                              readBilinear(level, value, s[lane], t[lane], wrapS, wrapT,
                                           first, count, missing, out);
                          });
                      });
        for (int k = 0; k < count; ++k) values[k * 16 + lane] = one[k];
    }
}

}  // namespace illum
