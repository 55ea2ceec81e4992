// Images held whole (engine/texture/texel_grid.h): levels packed as byte codes read the
// values their floats held, bit for bit, and levels that do not pack stay floats.

#include "engine/texture/texel_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "engine/core/isa.h"
#include "engine/image/srgb.h"
#include "engine/texture/texel_grid_wide.h"

namespace illum {
namespace {

// A width x height grid whose channel c at each texel is value(c, code), the codes
// random: 8-bit data as an image reader gives it.
template <typename Value>
TexelGrid gridOfCodes(int width, int height, int channels, Value value, unsigned seed) {
    TexelGrid grid{width, height, channels, {}};
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> code(0, 255);
    for (int i = 0; i < width * height; ++i)
        for (int c = 0; c < channels; ++c) grid.texels.push_back(value(c, code(random)));
    return grid;
}

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Every read of `packed` equals the same read of `floats`, bit for bit: both filters,
// every wrap, points in and out of the unit square, every channel count from each first.
void expectSameReads(const TexelGrid& floats, const TexelGrid& packed) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> coordinate(-1.5f, 2.5f);
    for (TextureWrap wrap : {TextureWrap::Repeat, TextureWrap::Clamp, TextureWrap::Mirror,
                             TextureWrap::Black}) {
        for (int i = 0; i < 3000; ++i) {
            float s = coordinate(random), t = coordinate(random);
            int first = i % 4, count = 1 + i % 3;
            float a[3], b[3], c[3], d[3];
            floats.closest(s, t, wrap, wrap, first, count, 1.0f, a);
            packed.closest(s, t, wrap, wrap, first, count, 1.0f, b);
            floats.bilinear(s, t, wrap, wrap, first, count, 1.0f, c);
            packed.bilinear(s, t, wrap, wrap, first, count, 1.0f, d);
            for (int k = 0; k < count; ++k) {
                ASSERT_TRUE(sameBits(a[k], b[k]))
                    << "closest at " << s << "," << t << ": " << a[k] << " " << b[k];
                ASSERT_TRUE(sameBits(c[k], d[k]))
                    << "bilinear at " << s << "," << t << ": " << c[k] << " " << d[k];
            }
        }
    }
}

TEST(TexelGrid, EightBitLevelsPackToTheSameValues) {
    // Linear codes (a data map), sRGB-decoded colours with a linear alpha (a colour map).
    auto linear = [](int, int code) { return float(code) * (1.0f / 255.0f); };
    auto decoded = [](int c, int code) {
        float encoded = float(code) / 255.0f;
        return c == 3 ? encoded : srgbToLinear(encoded);
    };
    for (int channels : {1, 3, 4}) {
        for (bool srgb : {false, true}) {
            TexelGrid floats = srgb ? gridOfCodes(37, 23, channels, decoded, 3)
                                    : gridOfCodes(37, 23, channels, linear, 3);
            TexelGrid packed = floats;
            ASSERT_TRUE(packed.pack()) << channels << " channels, srgb " << srgb;
            EXPECT_TRUE(packed.texels.empty());
            EXPECT_EQ(packed.codes.size(),
                      floats.texels.size() + TexelGrid::kCodePadding);
            EXPECT_LT(packed.bytes(), floats.bytes() / 3 + 256 * 4 * size_t(channels));
            expectSameReads(floats, packed);
        }
    }
}

TEST(TexelGrid, LevelsOfMoreThan256ValuesStayFloats) {
    // A channel of 257 values (a MIP level's averages, a float image) cannot be codes.
    TexelGrid grid = gridOfCodes(
        40, 40, 3, [](int c, int code) { return c == 1 ? float(code) / 255.0f : 0.5f; },
        5);
    grid.texels[1] = 0.5f / 255.0f;  // between two codes' values: a 257th in channel 1
    TexelGrid before = grid;
    EXPECT_FALSE(grid.pack());
    EXPECT_EQ(grid.texels, before.texels);
    EXPECT_TRUE(grid.codes.empty());
    EXPECT_TRUE(grid.palette.empty());
}

// The 16-lane reads in vector registers (texel_grid_wide.h), AVX2's and AVX-512's, give
// the scalar reads' bits: closest, bilinear and trilinear, codes and floats, every
// channel count and first channel, power-of-two and other sizes (which the wide reads
// leave to the scalar ones under Repeat), every wrap, coordinates far outside and NaN,
// random lane masks. Each ISA this CPU lacks is left out.
TEST(TexelGrid, WideReadsAreTheScalarReadsBits) {
    std::vector<WideReads> kinds;
    if (supported(Isa::Avx2)) kinds.push_back(WideReads::Avx2);
    if (supported(Isa::Avx512)) kinds.push_back(WideReads::Avx512);
    if (kinds.empty()) GTEST_SKIP() << "neither AVX2 nor AVX-512 here";
    std::mt19937 random(23);
    std::uniform_real_distribution<float> coordinate(-3.0f, 4.0f), footprint(0.0f, 0.6f);
    std::uniform_int_distribution<int> mask(1, 0xffff);
    auto linear = [](int, int code) { return float(code) * (1.0f / 255.0f); };
    auto averaged = [](int c, int code) {
        return float(code) * 0.0037f + float(c) * 1e-5f;
    };
    for (auto [width, height] : {std::pair{64, 32}, std::pair{37, 16}}) {
        for (int channels : {1, 3, 4}) {
            for (bool coded : {true, false}) {
                TexelPyramid pyramid;
                for (int w = width, h = height, level = 0; level < 4;
                     ++level, w = std::max(w / 2, 1), h = std::max(h / 2, 1)) {
                    TexelGrid grid =
                        coded ? gridOfCodes(w, h, channels, linear, 9 + level)
                              : gridOfCodes(w, h, channels, averaged, 9 + level);
                    if (coded) {
                        ASSERT_TRUE(grid.pack());
                    }
                    pyramid.levels.push_back(std::move(grid));
                }
                const TexelGrid& finest = pyramid.levels[0];
                for (TextureWrap wrap : {TextureWrap::Repeat, TextureWrap::Clamp,
                                         TextureWrap::Mirror, TextureWrap::Black}) {
                    for (int round = 0; round < 200; ++round) {
                        alignas(64) float s[16], t[16], f[16];
                        for (int l = 0; l < 16; ++l)
                            s[l] = coordinate(random), t[l] = coordinate(random),
                            f[l] = footprint(random);
                        if (round == 0) {  // past int's range, NaN; no footprint, NaN
                            s[3] = NAN, t[5] = 3e9f, s[7] = -5e9f;
                            f[2] = 0.0f, f[9] = NAN, f[11] = INFINITY;
                        }
                        const uint16_t active = uint16_t(mask(random));
                        const int first = round % 4, count = 1 + round % 3;
                        SCOPED_TRACE(
                            std::to_string(width) + "x" + std::to_string(height) +
                            " channels " + std::to_string(channels) + " coded " +
                            std::to_string(coded) + " round " + std::to_string(round));
                        // read(values, kind) as the scalar read(values, None), each kind.
                        auto expectSame = [&](auto read) {
                            float a[64];
                            std::fill(a, a + 64, -7.0f);
                            read(a, WideReads::None);
                            for (WideReads kind : kinds) {
                                float b[64];
                                std::fill(b, b + 64, -7.0f);
                                read(b, kind);
                                for (int i = 0; i < 64; ++i)
                                    ASSERT_TRUE(sameBits(a[i], b[i]))
                                        << (kind == WideReads::Avx2 ? "AVX2" : "AVX-512")
                                        << " value " << i / 16 << " lane " << i % 16
                                        << ": " << a[i] << " " << b[i];
                            }
                        };
                        auto finestReads = [&](WideReads kind) {
                            return wideReads(finest, wrap, wrap, kind) ? kind
                                                                       : WideReads::None;
                        };
                        expectSame([&](float* v, WideReads kind) {
                            finest.closest16(s, t, active, wrap, wrap, first, count, 1.0f,
                                             v, finestReads(kind));
                        });
                        expectSame([&](float* v, WideReads kind) {
                            finest.bilinear16(s, t, active, wrap, wrap, first, count,
                                              1.0f, v, finestReads(kind));
                        });
                        expectSame([&](float* v, WideReads kind) {
                            pyramid.trilinear16(
                                s, t, f, active, wrap, wrap, first, count, 1.0f, v,
                                pyramid.readsWide(wrap, wrap, kind) ? kind
                                                                    : WideReads::None);
                        });
                    }
                }
            }
        }
    }
}

// Under Repeat, a texel's centre moved by whole periods reads that texel, above and
// below the unit square, for power-of-two sizes (a mask) and others (a remainder).
TEST(TexelGrid, RepeatIsPeriodicAtEveryImageSize) {
    for (auto [width, height] : {std::pair{16, 8}, std::pair{15, 7}}) {
        TexelGrid grid{width, height, 1, {}};
        for (int i = 0; i < width * height; ++i) grid.texels.push_back(float(i));
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x)
                for (int period = -3; period <= 3; ++period) {
                    float s = (float(x) + 0.5f) / float(width) + float(period);
                    float t = (float(y) + 0.5f) / float(height) - float(period);
                    float v = -1.0f;
                    grid.closest(s, t, TextureWrap::Repeat, TextureWrap::Repeat, 0, 1,
                                 1.0f, &v);
                    ASSERT_EQ(v, float(y * width + x))
                        << width << "x" << height << " texel " << x << "," << y
                        << " moved by " << period;
                }
    }
}

}  // namespace
}  // namespace illum
