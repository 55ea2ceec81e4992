#include "engine/image/halftone.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <numeric>
#include <set>
#include <string>
#include <vector>

#include "engine/image/image_io.h"
#include "engine/image/srgb.h"
#include "tests/test_support.h"

namespace illum {
namespace {

using Codes = std::vector<uint8_t>;

HalftoneSettings method(HalftoneMethod m, int levels = 2) {
    HalftoneSettings s;
    s.method = m;
    s.levels = levels;
    return s;
}

std::vector<HalftoneSettings> everyMethod(int levels) {
    HalftoneSettings dots = method(HalftoneMethod::Dots, levels);
    HalftoneSettings greyDots = dots;
    greyDots.grey = true;
    HalftoneSettings bayer4 = method(HalftoneMethod::Bayer, levels);
    bayer4.matrix = 4;
    return {dots,
            greyDots,
            method(HalftoneMethod::Bayer, levels),
            bayer4,
            method(HalftoneMethod::FloydSteinberg, levels),
            method(HalftoneMethod::BlueNoise, levels)};
}

Codes constant(int width, int height, uint8_t code) {
    return Codes(size_t(width) * size_t(height) * 3, code);
}

// A smooth colour field with some structure, as a render's codes.
Codes field(int width, int height) {
    Codes codes(size_t(width) * size_t(height) * 3);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            uint8_t* p = &codes[(size_t(y) * size_t(width) + size_t(x)) * 3];
            p[0] = uint8_t(255 * x / (width - 1));
            p[1] = uint8_t(255 * y / (height - 1));
            p[2] = uint8_t(127.5 + 127.5 * std::sin(0.11 * x) * std::cos(0.07 * y));
        }
    }
    return codes;
}

Codes halftoned(Codes codes, int width, int height, const HalftoneSettings& s,
                int threads = 0) {
    halftoneCodes(codes.data(), width, height, s, threads);
    return codes;
}

// The share of channel 0's samples at white in the block [x0, x0+w) x [y0, y0+h).
double whiteShare(const Codes& codes, int width, int x0, int y0, int w, int h) {
    int white = 0;
    for (int y = y0; y < y0 + h; ++y) {
        for (int x = x0; x < x0 + w; ++x)
            white += codes[(size_t(y) * size_t(width) + size_t(x)) * 3] == 255;
    }
    return double(white) / double(w * h);
}

const std::vector<double> kGreys = {0.0, 0.1, 0.25, 0.37, 0.5, 0.71, 0.9, 0.98, 1.0};

uint8_t codeOf(double grey) { return uint8_t(std::lround(grey * 255.0)); }

// The rational-tangent screen's period and cell pixels, as halftone.h defines them.
void screenOf(int cell, double degrees, long& period, long& pixels) {
    double radians = degrees * 3.14159265358979323846 / 180.0;
    long p = std::lround(cell * std::cos(radians)),
         q = std::lround(cell * std::sin(radians));
    pixels = p * p + q * q;
    period = pixels / std::gcd(std::labs(p), std::labs(q));
}

TEST(Halftone, DotsGiveTheGreysShareOfWhiteInEveryCell) {
    for (int cell : {4, 6, 9}) {
        for (double angle : {0.0, 15.0, 45.0, 75.0}) {
            long period = 0, pixels = 0;
            screenOf(cell, angle, period, pixels);
            HalftoneSettings s = method(HalftoneMethod::Dots);
            s.cell = cell;
            s.angle = angle + 30.0;  // channel 0 (R) is screened at angle - 30
            int side = int(period) * 3;
            for (double grey : kGreys) {
                Codes out = halftoned(constant(side, side, codeOf(grey)), side, side, s);
                double share = codeOf(grey) / 255.0;
                // Every tile of the period holds period^2 / pixels whole cells.
                for (int y = 0; y < side; y += int(period)) {
                    for (int x = 0; x < side; x += int(period)) {
                        EXPECT_NEAR(whiteShare(out, side, x, y, int(period), int(period)),
                                    share, 1.0 / double(pixels))
                            << "cell " << cell << " angle " << angle << " grey " << grey;
                    }
                }
            }
        }
    }
}

TEST(Halftone, UnrotatedDotsAreCellsOfSideCell) {
    HalftoneSettings s = method(HalftoneMethod::Dots);
    s.cell = 6;
    s.angle = 30.0;  // channel 0 at 0 degrees: cells are the 6x6 blocks
    for (double grey : kGreys) {
        Codes out = halftoned(constant(36, 24, codeOf(grey)), 36, 24, s);
        for (int y = 0; y < 24; y += 6) {
            for (int x = 0; x < 36; x += 6)
                EXPECT_NEAR(whiteShare(out, 36, x, y, 6, 6), codeOf(grey) / 255.0,
                            1.0 / 36);
        }
    }
}

TEST(Halftone, DotsGrowFromTheCellCentre) {
    HalftoneSettings s = method(HalftoneMethod::Dots);
    s.cell = 6;
    s.angle = 30.0;  // channel 0 unrotated
    // 32 of 36 white: the 4 dark pixels of each cell are its 2x2 centre.
    Codes out =
        halftoned(constant(12, 12, uint8_t(std::lround(255.0 * 32 / 36))), 12, 12, s);
    for (int y = 0; y < 12; ++y) {
        for (int x = 0; x < 12; ++x) {
            bool centre = (x % 6 == 2 || x % 6 == 3) && (y % 6 == 2 || y % 6 == 3);
            EXPECT_EQ(out[(size_t(y) * 12 + size_t(x)) * 3], centre ? 0 : 255)
                << x << "," << y;
        }
    }
}

TEST(Halftone, BayerGivesTheGreysShareInEveryMatrixBlock) {
    for (int n : {2, 4, 8, 16}) {
        HalftoneSettings s = method(HalftoneMethod::Bayer);
        s.matrix = n;
        for (double grey : kGreys) {
            Codes out = halftoned(constant(48, 48, codeOf(grey)), 48, 48, s);
            for (int y = 0; y + n <= 48; y += n) {
                for (int x = 0; x + n <= 48; x += n)
                    EXPECT_NEAR(whiteShare(out, 48, x, y, n, n), codeOf(grey) / 255.0,
                                1.0 / (n * n))
                        << "matrix " << n << " grey " << grey;
            }
        }
    }
}

TEST(Halftone, ErrorDiffusionAndBlueNoiseGiveTheGreysShareOverTheImage) {
    // Blue noise: exact within half a rank per 64x64 tile. Error diffusion: what leaves
    // the image at its edges is lost, at most half a tone per edge pixel, so over 128x128
    // the share may be off by up to (128 + 128) / 2 / 128^2 = 1/128; the bound asked is
    // 1/36, one pixel of a 6x6 cell.
    for (HalftoneMethod m : {HalftoneMethod::FloydSteinberg, HalftoneMethod::BlueNoise}) {
        for (double grey : kGreys) {
            Codes out = halftoned(constant(128, 128, codeOf(grey)), 128, 128, method(m));
            double share = codeOf(grey) / 255.0;
            EXPECT_NEAR(whiteShare(out, 128, 0, 0, 128, 128), share,
                        m == HalftoneMethod::BlueNoise ? 1.0 / 4096 : 1.0 / 36)
                << int(m) << " grey " << grey;
        }
    }
}

TEST(Halftone, SameBytesTwiceAndAtAnyThreadCount) {
    int width = 301, height = 203;  // not a multiple of any screen or tile
    Codes input = field(width, height);
    for (int levels : {2, 5}) {
        for (const HalftoneSettings& s : everyMethod(levels)) {
            Codes first = halftoned(input, width, height, s, 1);
            EXPECT_NE(first, input);
            EXPECT_EQ(halftoned(input, width, height, s, 1), first);
            EXPECT_EQ(halftoned(input, width, height, s, 2), first);
            EXPECT_EQ(halftoned(input, width, height, s, 0), first);
        }
    }
}

TEST(Halftone, OutputHoldsOnlyTheLevels) {
    int width = 97, height = 61;
    Codes input = field(width, height);
    for (int levels : {2, 3, 4, 8, 17}) {
        std::set<int> tones;
        for (int k = 0; k < levels; ++k)
            tones.insert(int(std::lround(255.0 * k / (levels - 1))));
        for (const HalftoneSettings& s : everyMethod(levels)) {
            Codes out = halftoned(input, width, height, s);
            std::set<int> seen(out.begin(), out.end());
            for (int code : seen)
                EXPECT_TRUE(tones.count(code)) << code << " of " << levels;
            EXPECT_EQ(seen.size(), tones.size()) << "every level used on the field";
        }
    }
}

TEST(Halftone, SixteenBitCodesGetTheLevelsToo) {
    std::vector<uint16_t> codes(64 * 64 * 3);
    for (size_t i = 0; i < codes.size(); ++i) codes[i] = uint16_t((i * 7919) % 65536);
    HalftoneSettings s = method(HalftoneMethod::Bayer, 4);
    halftoneCodes(codes.data(), 64, 64, s);
    for (uint16_t code : codes)
        EXPECT_TRUE(code == 0 || code == 21845 || code == 43690 || code == 65535) << code;
}

TEST(Halftone, PreservesTheMeanOfAGradient) {
    // A horizontal ramp over every code; each method's mean over the image and over each
    // 32-column strip against the input's. Ordered methods are exact within half a
    // threshold step per pixel; error diffusion loses what leaves the edges.
    int width = 256, height = 64;
    Codes ramp(size_t(width) * size_t(height) * 3);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            for (int c = 0; c < 3; ++c)
                ramp[(size_t(y) * size_t(width) + size_t(x)) * 3 + size_t(c)] =
                    uint8_t(x);
        }
    }
    auto mean = [&](const Codes& codes, int x0, int x1) {
        double sum = 0;
        for (int y = 0; y < height; ++y) {
            for (int x = x0; x < x1; ++x)
                sum += codes[(size_t(y) * size_t(width) + size_t(x)) * 3];
        }
        return sum / (255.0 * height * (x1 - x0));
    };
    for (int levels : {2, 4, 8}) {
        for (const HalftoneSettings& s : everyMethod(levels)) {
            Codes out = halftoned(ramp, width, height, s);
            EXPECT_NEAR(mean(out, 0, width), mean(ramp, 0, width), 0.005)
                << int(s.method) << " levels " << levels;
            for (int x = 0; x < width; x += 32) {
                EXPECT_NEAR(mean(out, x, x + 32), mean(ramp, x, x + 32), 0.02)
                    << int(s.method) << " levels " << levels << " strip " << x;
            }
        }
    }
}

TEST(Halftone, GreyPutsOneToneInAllChannels) {
    Codes input = field(64, 48);
    for (HalftoneSettings s : everyMethod(2)) {
        s.grey = true;
        Codes out = halftoned(input, 64, 48, s);
        for (size_t i = 0; i < out.size(); i += 3) {
            EXPECT_EQ(out[i], out[i + 1]);
            EXPECT_EQ(out[i], out[i + 2]);
        }
    }
}

std::string fileBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

Image linearField(int width, int height) {
    Image image(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            image.at(x, y) =
                Color(float(x) / float(width - 1), float(y) / float(height - 1),
                      0.5f + 0.5f * std::sin(0.2f * float(x + y)));
        }
    }
    return image;
}

TEST(Halftone, AsManyLevelsAsCodesWritesTheOrdinaryImage) {
    Image image = linearField(83, 47);
    for (int bits : {8, 16}) {
        std::string plain = testing::freshOutputPath("halftone-plain.png");
        WriteOptions options;
        options.bitsPerChannel = bits;
        writeImage(plain, image, options);
        for (HalftoneSettings s : everyMethod(bits == 8 ? 256 : 65536)) {
            if (s.grey) continue;  // grey makes a colour image grey at any levels
            options.halftone = s;
            std::string path = testing::freshOutputPath("halftone-all-levels.png");
            writeImage(path, image, options);
            EXPECT_TRUE(fileBytes(path) == fileBytes(plain))
                << bits << " bits, method " << int(s.method);
        }
        if (bits == 16) {  // 256 levels in 16 bits do change it: the test can fail
            options.halftone = method(HalftoneMethod::Bayer, 256);
            std::string path = testing::freshOutputPath("halftone-256-of-16.png");
            writeImage(path, image, options);
            EXPECT_FALSE(fileBytes(path) == fileBytes(plain));
        }
    }
}

TEST(Halftone, ExrStoresTheTonesDecodedToLinear) {
    Image image = linearField(40, 30);
    WriteOptions options;
    options.halftone = method(HalftoneMethod::FloydSteinberg, 3);
    std::string path = testing::freshOutputPath("halftone.exr");
    writeImage(path, image, options);
    Image stored = readImage(path);
    float middle = srgbToLinear(32768.0f / 65535.0f);  // tone 1 of 3, as a 16-bit code
    std::set<float> seen;
    for (const Color& c : stored.pixels()) {
        for (int i = 0; i < 3; ++i) {
            EXPECT_TRUE(c[i] == 0.0f || c[i] == 1.0f || std::abs(c[i] - middle) < 1e-6f)
                << c[i];
            seen.insert(c[i]);
        }
    }
    EXPECT_GE(seen.size(), 3u);
}

TEST(Halftone, EncodedTonesAreThe8BitCodes) {
    Image image = linearField(50, 20);
    Image tones = halftoneEncoded(image, method(HalftoneMethod::BlueNoise), 8);
    for (const Color& c : tones.pixels()) {
        for (int i = 0; i < 3; ++i) EXPECT_TRUE(c[i] == 0.0f || c[i] == 1.0f) << c[i];
    }
}

TEST(Halftone, BlueNoiseMaskIsAPermutationWithSpreadMinorityPixels) {
    const uint16_t* ranks = blueNoiseRanks();
    int side = kBlueNoiseSide, count = side * side;
    std::vector<int> seen(size_t(count), 0);
    for (int i = 0; i < count; ++i) ++seen[ranks[i]];
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
    // The darkest 10% of thresholds: no two touch (8-neighbours, on the torus), as they
    // would in white noise (about 8 * 0.1 neighbours each).
    int touching = 0;
    for (int y = 0; y < side; ++y) {
        for (int x = 0; x < side; ++x) {
            if (ranks[y * side + x] >= count / 10) continue;
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    int n = ((y + dy + side) % side) * side + (x + dx + side) % side;
                    if ((dx || dy) && ranks[n] < count / 10) ++touching;
                }
            }
        }
    }
    EXPECT_EQ(touching, 0);
}

TEST(Halftone, LimitsAreCheckedWithTheFieldNamed) {
    HalftoneSettings s = method(HalftoneMethod::Dots);
    EXPECT_FALSE(validate(s));
    auto problem = [&](HalftoneField field, const std::string& text) {
        HalftoneSettings changed = s;
        return setHalftoneField(changed, field, text).value_or("accepted");
    };
    EXPECT_EQ(problem(HalftoneField::Levels, "1"),
              "expected an integer from 2 to 65536, got '1'");
    EXPECT_EQ(problem(HalftoneField::Levels, "65537"),
              "expected an integer from 2 to 65536, got '65537'");
    EXPECT_EQ(problem(HalftoneField::Levels, "4x"),
              "expected an integer from 2 to 65536, got '4x'");
    EXPECT_EQ(problem(HalftoneField::Levels, "99999999999999999999"),
              "expected an integer from 2 to 65536, got '99999999999999999999'");
    EXPECT_EQ(problem(HalftoneField::Levels, "65536"), "accepted");
    EXPECT_EQ(problem(HalftoneField::Cell, "1"),
              "expected an integer from 2 to 32, got '1'");
    EXPECT_EQ(problem(HalftoneField::Cell, "33"),
              "expected an integer from 2 to 32, got '33'");
    EXPECT_EQ(problem(HalftoneField::Angle, "400"),
              "expected degrees in [-360, 360], got '400'");
    EXPECT_EQ(problem(HalftoneField::Angle, "nan"),
              "expected degrees in [-360, 360], got 'nan'");
    EXPECT_EQ(problem(HalftoneField::Angle, "-22.5"), "accepted");
    EXPECT_EQ(problem(HalftoneField::Matrix, "6"), "expected 2, 4, 8 or 16, got '6'");
    EXPECT_EQ(problem(HalftoneField::Matrix, "32"), "expected 2, 4, 8 or 16, got '32'");
    EXPECT_EQ(problem(HalftoneField::Matrix, "16"), "accepted");
    s.levels = 1;
    ASSERT_TRUE(validate(s));
    EXPECT_EQ(validate(s)->field, HalftoneField::Levels);
    // writeImage refuses settings out of their limits, naming the file.
    WriteOptions options;
    options.halftone = s;
    std::string path = testing::freshOutputPath("halftone-bad.png");
    EXPECT_THROW(writeImage(path, Image(4, 4), options), std::exception);
}

TEST(Halftone, SummaryNamesTheMethodsOwnSettings) {
    EXPECT_EQ(halftoneSummary(HalftoneSettings{}), "");
    EXPECT_EQ(halftoneSummary(method(HalftoneMethod::Dots)),
              "halftone=dots levels=2 cell=6 angle=45 channels=rgb");
    HalftoneSettings bayer = method(HalftoneMethod::Bayer, 4);
    bayer.grey = true;
    EXPECT_EQ(halftoneSummary(bayer), "halftone=bayer levels=4 matrix=8 channels=grey");
    EXPECT_EQ(halftoneSummary(method(HalftoneMethod::FloydSteinberg)),
              "halftone=floyd-steinberg levels=2 channels=rgb");
}

}  // namespace
}  // namespace illum
