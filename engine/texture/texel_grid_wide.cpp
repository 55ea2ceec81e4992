#include "engine/texture/texel_grid_wide.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define ILLUM_WIDE_TEXELS 1
#define ILLUM_AVX512 __attribute__((target("avx512f")))
#define ILLUM_AVX2 __attribute__((target("avx2")))
// GCC 12's AVX-512 intrinsics start many results from an undefined register, which its
// -Wuninitialized then reports in the header (GCC bug 105593, fixed in GCC 13).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#endif

namespace illum {

#ifdef ILLUM_WIDE_TEXELS

namespace {

bool powerOfTwo(int size) { return size > 0 && (size & (size - 1)) == 0; }

bool wrapsWithoutTests(TextureWrap wrap, int size) {
    return wrap == TextureWrap::Clamp ||
           (wrap == TextureWrap::Repeat && powerOfTwo(size));
}

// texelPosition at 16 lanes: the texel below (s, t) less half a texel, the fraction past.
ILLUM_AVX512 inline void positions(__m512 coordinate, int size, __m512i& index,
                                   __m512& fraction) {
    __m512 position = _mm512_sub_ps(
        _mm512_mul_ps(coordinate, _mm512_set1_ps(float(size))), _mm512_set1_ps(0.5f));
    const __mmask16 inRange =
        _mm512_cmp_ps_mask(_mm512_abs_ps(position), _mm512_set1_ps(1e9f), _CMP_LT_OQ);
    position = _mm512_maskz_mov_ps(inRange, position);
    const __m512i truncated = _mm512_cvttps_epi32(position);
    const __mmask16 below =
        _mm512_cmp_ps_mask(position, _mm512_cvtepi32_ps(truncated), _CMP_LT_OQ);
    index = _mm512_mask_sub_epi32(truncated, below, truncated, _mm512_set1_epi32(1));
    fraction = _mm512_sub_ps(position, _mm512_cvtepi32_ps(index));
}

// wrapIndex for Repeat of a power-of-two size or Clamp (wrapsWithoutTests).
ILLUM_AVX512 inline __m512i wrapped(__m512i i, int size, TextureWrap wrap) {
    if (wrap == TextureWrap::Repeat)
        return _mm512_and_si512(i, _mm512_set1_epi32(size - 1));
    return _mm512_min_epi32(_mm512_max_epi32(i, _mm512_setzero_si512()),
                            _mm512_set1_epi32(size - 1));
}

// The first value index of texel (x, y): (y width + x) channels.
ILLUM_AVX512 inline __m512i texelIndex(const TexelGrid& grid, __m512i x, __m512i y) {
    const __m512i row = _mm512_mullo_epi32(y, _mm512_set1_epi32(grid.width));
    return _mm512_mullo_epi32(_mm512_add_epi32(row, x), _mm512_set1_epi32(grid.channels));
}

// The channel that value k reads (a grey image's 0 for 0 to 2), or -1: past the image's.
inline int channelOf(const TexelGrid& grid, int first, int k) {
    int c = first + k;
    if (grid.channels == 1 && c < 3) c = 0;
    return c >= grid.channels ? -1 : c;
}

// Values k in [0, count) of the texels at `texel`, as held (channelOf's channels,
// `missing` past the image's): a code's palette value, or the float. A texel's codes are
// gathered once, as the 32 bits from its first channel read (every channel read lies
// within them: at most 4 from it, TexelGrid::kCodePadding past the last).
ILLUM_AVX512 inline void gathered(const TexelGrid& grid, __mmask16 active, __m512i texel,
                                  int first, int count, float missing, __m512* out) {
    const int firstRead = channelOf(grid, first, 0);  // channels only grow with k
    if (grid.codes.empty() || firstRead < 0) {
        for (int k = 0; k < count; ++k) {
            const int c = channelOf(grid, first, k);
            out[k] = c < 0 ? _mm512_set1_ps(missing)
                           : _mm512_mask_i32gather_ps(
                                 _mm512_setzero_ps(), active,
                                 _mm512_add_epi32(texel, _mm512_set1_epi32(c)),
                                 grid.texels.data(), 4);
        }
        return;
    }
    const __m512i word = _mm512_mask_i32gather_epi32(
        _mm512_setzero_si512(), active,
        _mm512_add_epi32(texel, _mm512_set1_epi32(firstRead)), grid.codes.data(), 1);
    for (int k = 0; k < count; ++k) {
        const int c = channelOf(grid, first, k);
        if (c < 0) {
            out[k] = _mm512_set1_ps(missing);
            continue;
        }
        const __m512i code = _mm512_add_epi32(
            _mm512_and_si512(_mm512_srli_epi32(word, unsigned(8 * (c - firstRead))),
                             _mm512_set1_epi32(0xff)),
            _mm512_set1_epi32(256 * c));
        out[k] = _mm512_mask_i32gather_ps(_mm512_setzero_ps(), active, code,
                                          grid.palette.data(), 4);
    }
}

}  // namespace

bool wideReads(const TexelGrid& grid, TextureWrap wrapS, TextureWrap wrapT,
               WideReads reads) {
    const int64_t values = int64_t(grid.width) * grid.height * grid.channels;
    const bool padded = grid.codes.empty() ||
                        grid.codes.size() >= size_t(values) + TexelGrid::kCodePadding;
    const bool cpuRuns =
        (reads == WideReads::Avx512 && __builtin_cpu_supports("avx512f")) ||
        (reads == WideReads::Avx2 && __builtin_cpu_supports("avx2"));
    return padded && values > 0 && values < (int64_t(1) << 31) - 1024 &&
           wrapsWithoutTests(wrapS, grid.width) &&
           wrapsWithoutTests(wrapT, grid.height) && cpuRuns;
}

ILLUM_AVX512 void closestAvx512(const TexelGrid& grid, const float* s, const float* t,
                                uint16_t active, TextureWrap wrapS, TextureWrap wrapT,
                                int first, int count, float missing, float* values) {
    __m512i x, y;
    __m512 fx, fy;
    positions(_mm512_loadu_ps(s), grid.width, x, fx);
    positions(_mm512_loadu_ps(t), grid.height, y, fy);
    const __m512 half = _mm512_set1_ps(0.5f);
    const __m512i one = _mm512_set1_epi32(1);
    x = _mm512_mask_add_epi32(x, _mm512_cmp_ps_mask(fx, half, _CMP_GT_OQ), x, one);
    y = _mm512_mask_add_epi32(y, _mm512_cmp_ps_mask(fy, half, _CMP_GT_OQ), y, one);
    const __m512i texel =
        texelIndex(grid, wrapped(x, grid.width, wrapS), wrapped(y, grid.height, wrapT));
    __m512 read[4];
    gathered(grid, active, texel, first, count, missing, read);
    for (int k = 0; k < count; ++k)
        _mm512_mask_storeu_ps(values + 16 * k, active, read[k]);
}

// Bilinear at 16 lanes (readBilinear's operations), value k into out[k].
ILLUM_AVX512 inline void bilinearLanes(const TexelGrid& grid, __m512 s, __m512 t,
                                       __mmask16 active, TextureWrap wrapS,
                                       TextureWrap wrapT, int first, int count,
                                       float missing, __m512* out) {
    __m512i x0, y0;
    __m512 fx, fy;
    positions(s, grid.width, x0, fx);
    positions(t, grid.height, y0, fy);
    const __m512i one = _mm512_set1_epi32(1);
    const __m512i x1 = wrapped(_mm512_add_epi32(x0, one), grid.width, wrapS);
    const __m512i y1 = wrapped(_mm512_add_epi32(y0, one), grid.height, wrapT);
    x0 = wrapped(x0, grid.width, wrapS);
    y0 = wrapped(y0, grid.height, wrapT);
    const __m512i i00 = texelIndex(grid, x0, y0), i01 = texelIndex(grid, x1, y0),
                  i10 = texelIndex(grid, x0, y1), i11 = texelIndex(grid, x1, y1);
    const __m512 weightX0 = _mm512_sub_ps(_mm512_set1_ps(1.0f), fx),
                 weightY0 = _mm512_sub_ps(_mm512_set1_ps(1.0f), fy);
    __m512 t00[4], t01[4], t10[4], t11[4];
    gathered(grid, active, i00, first, count, missing, t00);
    gathered(grid, active, i01, first, count, missing, t01);
    gathered(grid, active, i10, first, count, missing, t10);
    gathered(grid, active, i11, first, count, missing, t11);
    for (int k = 0; k < count; ++k) {
        out[k] = _mm512_set1_ps(missing);
        if (channelOf(grid, first, k) < 0) continue;
        const __m512 v00 = t00[k], v01 = t01[k], v10 = t10[k], v11 = t11[k];
        const __m512 row0 =
            _mm512_add_ps(_mm512_mul_ps(weightX0, v00), _mm512_mul_ps(fx, v01));
        const __m512 row1 =
            _mm512_add_ps(_mm512_mul_ps(weightX0, v10), _mm512_mul_ps(fx, v11));
        out[k] = _mm512_add_ps(_mm512_mul_ps(weightY0, row0), _mm512_mul_ps(fy, row1));
    }
}

ILLUM_AVX512 void bilinearAvx512(const TexelGrid& grid, const float* s, const float* t,
                                 uint16_t active, TextureWrap wrapS, TextureWrap wrapT,
                                 int first, int count, float missing, float* values) {
    __m512 out[4];
    bilinearLanes(grid, _mm512_loadu_ps(s), _mm512_loadu_ps(t), active, wrapS, wrapT,
                  first, count, missing, out);
    for (int k = 0; k < count; ++k)
        _mm512_mask_storeu_ps(values + 16 * k, active, out[k]);
}

ILLUM_AVX512 void trilinearAvx512(const TexelPyramid& pyramid, const float* sides,
                                  int levels, const float* s, const float* t,
                                  const float* footprint, uint16_t active,
                                  TextureWrap wrapS, TextureWrap wrapT, int first,
                                  int count, float missing, float* values) {
    const int last = int(pyramid.levels.size()) - 1;
    const __m512 ss = _mm512_loadu_ps(s), ts = _mm512_loadu_ps(t);
    const __m512 one = _mm512_set1_ps(1.0f), zero = _mm512_setzero_ps();
    // trilinearLevels: `coarse` is the count of levels before the first whose side times
    // the footprint is at most 1 (-1 past every level), its weight 2 texels - 1 clamped
    // to [0, 1] (texels finite there, and 2 texels - 1 never -0: min and max clamp
    // alike).
    const __m512 spread = _mm512_loadu_ps(footprint);
    __m512i before = _mm512_setzero_si512();
    for (int m = 0; m < levels; ++m) {
        const __mmask16 past = _mm512_cmp_ps_mask(
            _mm512_mul_ps(spread, _mm512_set1_ps(sides[m])), one, _CMP_NLE_UQ);
        before = _mm512_mask_add_epi32(before, past, before, _mm512_set1_epi32(1));
    }
    const __mmask16 within = _mm512_cmplt_epi32_mask(before, _mm512_set1_epi32(levels));
    const __m512i level = _mm512_mask_mov_epi32(_mm512_set1_epi32(-1), within, before);
    const __m512 side =
        _mm512_mask_i32gather_ps(_mm512_set1_ps(sides[0]), within, before, sides, 4);
    const __m512 twice = _mm512_mul_ps(_mm512_set1_ps(2.0f), _mm512_mul_ps(spread, side));
    const __m512 weight = _mm512_maskz_mov_ps(
        within, _mm512_min_ps(_mm512_max_ps(_mm512_sub_ps(twice, one), zero), one));
    // readTrilinear's cases: one level (coarse <= 0: the finest, or past the coarsest the
    // last), or the level before `coarse` (weight under 1) and `coarse` (weight over 0).
    const __mmask16 alone =
        _mm512_mask_cmp_epi32_mask(active, level, _mm512_setzero_si512(), _MM_CMPINT_LE);
    const __mmask16 pair = __mmask16(active & ~alone);
    const __mmask16 useFine = _mm512_mask_cmp_ps_mask(pair, weight, one, _CMP_LT_OQ);
    const __mmask16 useCoarse = _mm512_mask_cmp_ps_mask(pair, weight, zero, _CMP_GT_OQ);
    const __m512i aloneLevel =
        _mm512_mask_blend_epi32(_mm512_cmpeq_epi32_mask(level, _mm512_setzero_si512()),
                                _mm512_set1_epi32(last), _mm512_setzero_si512());
    const __m512i fineLevel = _mm512_sub_epi32(level, _mm512_set1_epi32(1));
    __m512 single[4], fine[4], coarser[4];
    for (int k = 0; k < count; ++k) single[k] = fine[k] = coarser[k] = zero;
    for (int m = 0; m <= last; ++m) {
        const __m512i mm = _mm512_set1_epi32(m);
        const __mmask16 aloneHere = _mm512_mask_cmpeq_epi32_mask(alone, aloneLevel, mm);
        const __mmask16 fineHere = _mm512_mask_cmpeq_epi32_mask(useFine, fineLevel, mm);
        const __mmask16 coarseHere = _mm512_mask_cmpeq_epi32_mask(useCoarse, level, mm);
        const __mmask16 reading = __mmask16(aloneHere | fineHere | coarseHere);
        if (!reading) continue;
        __m512 read[4];
        bilinearLanes(pyramid.levels[m], ss, ts, reading, wrapS, wrapT, first, count,
                      missing, read);
        for (int k = 0; k < count; ++k) {
            single[k] = _mm512_mask_mov_ps(single[k], aloneHere, read[k]);
            fine[k] = _mm512_mask_mov_ps(fine[k], fineHere, read[k]);
            coarser[k] = _mm512_mask_mov_ps(coarser[k], coarseHere, read[k]);
        }
    }
    const int channels = pyramid.levels[0].channels;
    for (int k = 0; k < count; ++k) {
        // Each level's weighted value from 0, a level of weight 0 left out.
        __m512 sum = zero;
        sum = _mm512_mask_add_ps(sum, useFine, sum,
                                 _mm512_mul_ps(_mm512_sub_ps(one, weight), fine[k]));
        sum = _mm512_mask_add_ps(sum, useCoarse, sum, _mm512_mul_ps(weight, coarser[k]));
        const int c = first + k;
        if (!(channels == 1 && c < 3) && c >= channels) sum = _mm512_set1_ps(missing);
        _mm512_mask_storeu_ps(values + 16 * k, pair, sum);
        _mm512_mask_storeu_ps(values + 16 * k, alone, single[k]);
    }
}

// The AVX2 reads: each 16-lane read as two halves of 8 lanes, a lane's mask all ones
// where it is active, the AVX-512 reads' operations one for one.
namespace {

// Lanes 0 to 7's masks from `bits`' low 8.
ILLUM_AVX2 inline __m256i laneMask(unsigned bits) {
    const __m256i bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
    return _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(int(bits)), bit), bit);
}

ILLUM_AVX2 inline bool anyLane(__m256i mask) { return !_mm256_testz_si256(mask, mask); }

// positions, wrapped, texelIndex, gathered and bilinearLanes at 8 lanes.
ILLUM_AVX2 inline void positions(__m256 coordinate, int size, __m256i& index,
                                 __m256& fraction) {
    __m256 position = _mm256_sub_ps(
        _mm256_mul_ps(coordinate, _mm256_set1_ps(float(size))), _mm256_set1_ps(0.5f));
    const __m256 magnitude =
        _mm256_and_ps(position, _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff)));
    const __m256 inRange = _mm256_cmp_ps(magnitude, _mm256_set1_ps(1e9f), _CMP_LT_OQ);
    position = _mm256_and_ps(position, inRange);  // +0 outside, as the k-mask's zeroing
    const __m256i truncated = _mm256_cvttps_epi32(position);
    const __m256 below =
        _mm256_cmp_ps(position, _mm256_cvtepi32_ps(truncated), _CMP_LT_OQ);
    index = _mm256_add_epi32(truncated, _mm256_castps_si256(below));  // -1 below
    fraction = _mm256_sub_ps(position, _mm256_cvtepi32_ps(index));
}

ILLUM_AVX2 inline __m256i wrapped(__m256i i, int size, TextureWrap wrap) {
    if (wrap == TextureWrap::Repeat)
        return _mm256_and_si256(i, _mm256_set1_epi32(size - 1));
    return _mm256_min_epi32(_mm256_max_epi32(i, _mm256_setzero_si256()),
                            _mm256_set1_epi32(size - 1));
}

ILLUM_AVX2 inline __m256i texelIndex(const TexelGrid& grid, __m256i x, __m256i y) {
    const __m256i row = _mm256_mullo_epi32(y, _mm256_set1_epi32(grid.width));
    return _mm256_mullo_epi32(_mm256_add_epi32(row, x), _mm256_set1_epi32(grid.channels));
}

ILLUM_AVX2 inline void gathered(const TexelGrid& grid, __m256i active, __m256i texel,
                                int first, int count, float missing, __m256* out) {
    const int firstRead = channelOf(grid, first, 0);
    if (grid.codes.empty() || firstRead < 0) {
        for (int k = 0; k < count; ++k) {
            const int c = channelOf(grid, first, k);
            out[k] = c < 0 ? _mm256_set1_ps(missing)
                           : _mm256_mask_i32gather_ps(
                                 _mm256_setzero_ps(), grid.texels.data(),
                                 _mm256_add_epi32(texel, _mm256_set1_epi32(c)),
                                 _mm256_castsi256_ps(active), 4);
        }
        return;
    }
    // Inactive lanes load nothing (the gathers' masks), and read 0.
    const __m256i word = _mm256_mask_i32gather_epi32(
        _mm256_setzero_si256(), reinterpret_cast<const int*>(grid.codes.data()),
        _mm256_add_epi32(texel, _mm256_set1_epi32(firstRead)), active, 1);
    for (int k = 0; k < count; ++k) {
        const int c = channelOf(grid, first, k);
        if (c < 0) {
            out[k] = _mm256_set1_ps(missing);
            continue;
        }
        const __m256i code = _mm256_add_epi32(
            _mm256_and_si256(_mm256_srli_epi32(word, int(8 * (c - firstRead))),
                             _mm256_set1_epi32(0xff)),
            _mm256_set1_epi32(256 * c));
        out[k] = _mm256_mask_i32gather_ps(_mm256_setzero_ps(), grid.palette.data(), code,
                                          _mm256_castsi256_ps(active), 4);
    }
}

ILLUM_AVX2 inline void bilinearLanes(const TexelGrid& grid, __m256 s, __m256 t,
                                     __m256i active, TextureWrap wrapS, TextureWrap wrapT,
                                     int first, int count, float missing, __m256* out) {
    __m256i x0, y0;
    __m256 fx, fy;
    positions(s, grid.width, x0, fx);
    positions(t, grid.height, y0, fy);
    const __m256i one = _mm256_set1_epi32(1);
    const __m256i x1 = wrapped(_mm256_add_epi32(x0, one), grid.width, wrapS);
    const __m256i y1 = wrapped(_mm256_add_epi32(y0, one), grid.height, wrapT);
    x0 = wrapped(x0, grid.width, wrapS);
    y0 = wrapped(y0, grid.height, wrapT);
    const __m256i i00 = texelIndex(grid, x0, y0), i01 = texelIndex(grid, x1, y0),
                  i10 = texelIndex(grid, x0, y1), i11 = texelIndex(grid, x1, y1);
    const __m256 weightX0 = _mm256_sub_ps(_mm256_set1_ps(1.0f), fx),
                 weightY0 = _mm256_sub_ps(_mm256_set1_ps(1.0f), fy);
    __m256 t00[4], t01[4], t10[4], t11[4];
    gathered(grid, active, i00, first, count, missing, t00);
    gathered(grid, active, i01, first, count, missing, t01);
    gathered(grid, active, i10, first, count, missing, t10);
    gathered(grid, active, i11, first, count, missing, t11);
    for (int k = 0; k < count; ++k) {
        out[k] = _mm256_set1_ps(missing);
        if (channelOf(grid, first, k) < 0) continue;
        const __m256 row0 =
            _mm256_add_ps(_mm256_mul_ps(weightX0, t00[k]), _mm256_mul_ps(fx, t01[k]));
        const __m256 row1 =
            _mm256_add_ps(_mm256_mul_ps(weightX0, t10[k]), _mm256_mul_ps(fx, t11[k]));
        out[k] = _mm256_add_ps(_mm256_mul_ps(weightY0, row0), _mm256_mul_ps(fy, row1));
    }
}

}  // namespace

ILLUM_AVX2 void closestAvx2(const TexelGrid& grid, const float* s, const float* t,
                            uint16_t active, TextureWrap wrapS, TextureWrap wrapT,
                            int first, int count, float missing, float* values) {
    for (int half = 0; half < 16; half += 8) {
        const __m256i on = laneMask(unsigned(active) >> half);
        if (!anyLane(on)) continue;
        __m256i x, y;
        __m256 fx, fy;
        positions(_mm256_loadu_ps(s + half), grid.width, x, fx);
        positions(_mm256_loadu_ps(t + half), grid.height, y, fy);
        const __m256 halfTexel = _mm256_set1_ps(0.5f);  // the nearer: +1 past a half
        x = _mm256_sub_epi32(
            x, _mm256_castps_si256(_mm256_cmp_ps(fx, halfTexel, _CMP_GT_OQ)));
        y = _mm256_sub_epi32(
            y, _mm256_castps_si256(_mm256_cmp_ps(fy, halfTexel, _CMP_GT_OQ)));
        const __m256i texel = texelIndex(grid, wrapped(x, grid.width, wrapS),
                                         wrapped(y, grid.height, wrapT));
        __m256 read[4];
        gathered(grid, on, texel, first, count, missing, read);
        for (int k = 0; k < count; ++k)
            _mm256_maskstore_ps(values + 16 * k + half, on, read[k]);
    }
}

ILLUM_AVX2 void bilinearAvx2(const TexelGrid& grid, const float* s, const float* t,
                             uint16_t active, TextureWrap wrapS, TextureWrap wrapT,
                             int first, int count, float missing, float* values) {
    for (int half = 0; half < 16; half += 8) {
        const __m256i on = laneMask(unsigned(active) >> half);
        if (!anyLane(on)) continue;
        __m256 out[4];
        bilinearLanes(grid, _mm256_loadu_ps(s + half), _mm256_loadu_ps(t + half), on,
                      wrapS, wrapT, first, count, missing, out);
        for (int k = 0; k < count; ++k)
            _mm256_maskstore_ps(values + 16 * k + half, on, out[k]);
    }
}

ILLUM_AVX2 void trilinearAvx2(const TexelPyramid& pyramid, const float* sides, int levels,
                              const float* s, const float* t, const float* footprint,
                              uint16_t active, TextureWrap wrapS, TextureWrap wrapT,
                              int first, int count, float missing, float* values) {
    const int last = int(pyramid.levels.size()) - 1;
    const int channels = pyramid.levels[0].channels;
    const __m256 one = _mm256_set1_ps(1.0f), zero = _mm256_setzero_ps();
    const __m256i zeroes = _mm256_setzero_si256();
    for (int half = 0; half < 16; half += 8) {
        const __m256i on = laneMask(unsigned(active) >> half);
        if (!anyLane(on)) continue;
        const __m256 ss = _mm256_loadu_ps(s + half), ts = _mm256_loadu_ps(t + half);
        // trilinearAvx512's level pair and weight.
        const __m256 spread = _mm256_loadu_ps(footprint + half);
        __m256i before = zeroes;
        for (int m = 0; m < levels; ++m) {
            const __m256 past = _mm256_cmp_ps(
                _mm256_mul_ps(spread, _mm256_set1_ps(sides[m])), one, _CMP_NLE_UQ);
            before = _mm256_sub_epi32(before, _mm256_castps_si256(past));  // +1 past
        }
        const __m256i within = _mm256_cmpgt_epi32(_mm256_set1_epi32(levels), before);
        const __m256i level = _mm256_blendv_epi8(_mm256_set1_epi32(-1), before, within);
        const __m256 side = _mm256_mask_i32gather_ps(
            _mm256_set1_ps(sides[0]), sides, before, _mm256_castsi256_ps(within), 4);
        const __m256 twice =
            _mm256_mul_ps(_mm256_set1_ps(2.0f), _mm256_mul_ps(spread, side));
        const __m256 weight = _mm256_and_ps(
            _mm256_castsi256_ps(within),
            _mm256_min_ps(_mm256_max_ps(_mm256_sub_ps(twice, one), zero), one));
        // readTrilinear's cases, as trilinearAvx512's.
        const __m256i alone = _mm256_andnot_si256(_mm256_cmpgt_epi32(level, zeroes), on);
        const __m256i pair = _mm256_andnot_si256(alone, on);
        const __m256i useFine = _mm256_and_si256(
            pair, _mm256_castps_si256(_mm256_cmp_ps(weight, one, _CMP_LT_OQ)));
        const __m256i useCoarse = _mm256_and_si256(
            pair, _mm256_castps_si256(_mm256_cmp_ps(weight, zero, _CMP_GT_OQ)));
        const __m256i aloneLevel = _mm256_blendv_epi8(_mm256_set1_epi32(last), zeroes,
                                                      _mm256_cmpeq_epi32(level, zeroes));
        const __m256i fineLevel = _mm256_sub_epi32(level, _mm256_set1_epi32(1));
        __m256 single[4], fine[4], coarser[4];
        for (int k = 0; k < count; ++k) single[k] = fine[k] = coarser[k] = zero;
        for (int m = 0; m <= last; ++m) {
            const __m256i mm = _mm256_set1_epi32(m);
            const __m256i aloneHere =
                _mm256_and_si256(alone, _mm256_cmpeq_epi32(aloneLevel, mm));
            const __m256i fineHere =
                _mm256_and_si256(useFine, _mm256_cmpeq_epi32(fineLevel, mm));
            const __m256i coarseHere =
                _mm256_and_si256(useCoarse, _mm256_cmpeq_epi32(level, mm));
            const __m256i reading =
                _mm256_or_si256(aloneHere, _mm256_or_si256(fineHere, coarseHere));
            if (!anyLane(reading)) continue;
            __m256 read[4];
            bilinearLanes(pyramid.levels[m], ss, ts, reading, wrapS, wrapT, first, count,
                          missing, read);
            for (int k = 0; k < count; ++k) {
                single[k] =
                    _mm256_blendv_ps(single[k], read[k], _mm256_castsi256_ps(aloneHere));
                fine[k] =
                    _mm256_blendv_ps(fine[k], read[k], _mm256_castsi256_ps(fineHere));
                coarser[k] = _mm256_blendv_ps(coarser[k], read[k],
                                              _mm256_castsi256_ps(coarseHere));
            }
        }
        for (int k = 0; k < count; ++k) {
            __m256 sum = zero;  // each level's weighted value from 0, weight 0 left out
            sum = _mm256_blendv_ps(
                sum,
                _mm256_add_ps(sum, _mm256_mul_ps(_mm256_sub_ps(one, weight), fine[k])),
                _mm256_castsi256_ps(useFine));
            sum = _mm256_blendv_ps(sum,
                                   _mm256_add_ps(sum, _mm256_mul_ps(weight, coarser[k])),
                                   _mm256_castsi256_ps(useCoarse));
            const int c = first + k;
            if (!(channels == 1 && c < 3) && c >= channels) sum = _mm256_set1_ps(missing);
            _mm256_maskstore_ps(values + 16 * k + half, pair, sum);
            _mm256_maskstore_ps(values + 16 * k + half, alone, single[k]);
        }
    }
}

#else

bool wideReads(const TexelGrid&, TextureWrap, TextureWrap, WideReads) { return false; }
void closestAvx512(const TexelGrid&, const float*, const float*, uint16_t, TextureWrap,
                   TextureWrap, int, int, float, float*) {}
void bilinearAvx512(const TexelGrid&, const float*, const float*, uint16_t, TextureWrap,
                    TextureWrap, int, int, float, float*) {}
void trilinearAvx512(const TexelPyramid&, const float*, int, const float*, const float*,
                     const float*, uint16_t, TextureWrap, TextureWrap, int, int, float,
                     float*) {}
void closestAvx2(const TexelGrid&, const float*, const float*, uint16_t, TextureWrap,
                 TextureWrap, int, int, float, float*) {}
void bilinearAvx2(const TexelGrid&, const float*, const float*, uint16_t, TextureWrap,
                  TextureWrap, int, int, float, float*) {}
void trilinearAvx2(const TexelPyramid&, const float*, int, const float*, const float*,
                   const float*, uint16_t, TextureWrap, TextureWrap, int, int, float,
                   float*) {}

#endif

}  // namespace illum
