// Exposure and the tone curves (image/tone_map.h): each curve against its closed form,
// computed here in double from the published formula; their invariants; the exposure's
// doubling per stop; which outputs each reaches; and the automatic exposure's key.

#include "engine/image/tone_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/image/image_io.h"
#include "engine/image/srgb.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "tests/test_support.h"

namespace illum {
namespace {

constexpr double kF90 = 0.04, kKs = 0.8 - kF90, kKd = 0.15;  // PBR Neutral's constants

// Khronos PBR Neutral as its specification writes it (g, not 1 - g).
std::vector<double> pbrNeutralSpec(double r, double g, double b) {
    double x = std::min({r, g, b});
    double f = x <= 2 * kF90 ? x - x * x / (4 * kF90) : kF90;
    double p = std::max({r - f, g - f, b - f});
    std::vector<double> out{r - f, g - f, b - f};
    if (p <= kKs) return out;
    double pn = 1 - (1 - kKs) * (1 - kKs) / (p + 1 - 2 * kKs);
    double gain = 1 / (kKd * (p - pn) + 1);
    for (double& c : out) c = c * pn / p * gain + pn * (1 - gain);
    return out;
}

double reinhardSpec(double l, double white) {
    return l * (1 + l / (white * white)) / (1 + l);
}

double acesSpec(double x) {
    return std::clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

void expectColor(const Color& c, double r, double g, double b, double tolerance) {
    EXPECT_NEAR(c.r, r, tolerance);
    EXPECT_NEAR(c.g, g, tolerance);
    EXPECT_NEAR(c.b, b, tolerance);
}

TEST(ToneCurves, PbrNeutralIsItsSpecification) {
    // The value: grey 4.0 becomes 1 - 0.24^2 / (3.96 + 0.24 - 0.76) = 0.983256.
    expectColor(pbrNeutral(Color(4.0f)), 0.983256, 0.983256, 0.983256, 1e-5);
    EXPECT_NEAR(pbrNeutralSpec(4, 4, 4)[0], 0.983256, 1e-6);
    // Base colours in [0.08, 0.8] come out less F_90, exactly as the spec notes.
    expectColor(pbrNeutral(Color(0.08f, 0.5f, 0.8f)), 0.04, 0.46, 0.76, 1e-6);
    for (const Color& c : {Color(0.02f, 0.5f, 0.3f), Color(0.0f, 0.0f, 0.0f),
                           Color(3.0f, 1.0f, 0.2f), Color(0.9f, 0.85f, 0.7f),
                           Color(50.0f, 20.0f, 0.01f), Color(0.05f, 0.07f, 1.5f)}) {
        std::vector<double> expected = pbrNeutralSpec(c.r, c.g, c.b);
        expectColor(pbrNeutral(c), expected[0], expected[1], expected[2], 2e-6);
    }
}

TEST(ToneCurves, ReinhardIsTheExtendedFormOnLuminance) {
    for (float white : {1.0f, 2.0f, kDefaultWhitePoint, 16.0f}) {
        for (float grey : {0.01f, 0.18f, 0.5f, 1.0f, 3.0f, 10.0f}) {
            double expected = reinhardSpec(grey, white);
            expectColor(reinhard(Color(grey), white), expected, expected, expected, 2e-6);
        }
        EXPECT_NEAR(reinhard(Color(white), white).g, 1.0f, 1e-6f);  // white becomes 1
    }
    // A colour keeps its chromaticity; its luminance follows the curve.
    Color c(2.0f, 0.5f, 0.1f);
    double l = 0.2126 * 2.0 + 0.7152 * 0.5 + 0.0722 * 0.1;
    double scale = reinhardSpec(l, 4.0) / l;
    expectColor(reinhard(c, 4.0f), 2.0 * scale, 0.5 * scale, 0.1 * scale, 2e-6);
}

TEST(ToneCurves, AcesIsNarkowiczsFit) {
    for (float x : {0.0f, 0.01f, 0.18f, 0.5f, 1.0f, 2.0f, 8.0f, 100.0f})
        EXPECT_NEAR(acesFit(x), acesSpec(x), 1e-6) << x;
    EXPECT_NEAR(acesFit(1.0f), 2.54 / 3.16, 1e-6);  // pre-exposed: 1 gives about 0.8
    expectColor(aces(Color(0.2f, 1.0f, 4.0f)), acesSpec(0.2), acesSpec(1.0),
                acesSpec(4.0), 1e-6);
}

TEST(ToneCurves, MonotoneFromZeroAndClipIsTheIdentity) {
    for (ToneCurve curve :
         {ToneCurve::Clip, ToneCurve::Reinhard, ToneCurve::Aces, ToneCurve::PbrNeutral}) {
        ToneSettings tone;
        tone.curve = curve;
        EXPECT_EQ(toneMapped(Color(0.0f), tone), Color(0.0f)) << int(curve);
        float previous = 0.0f;
        for (float x = 0.001f; x < 1000.0f; x *= 1.05f) {
            float y = toneMapped(Color(x), tone).g;
            EXPECT_GE(y, previous) << int(curve) << " at " << x;
            if (curve != ToneCurve::Clip && curve != ToneCurve::Reinhard) {
                EXPECT_LE(y, 1.0f) << int(curve) << " at " << x;
            }
            previous = y;
        }
    }
    ToneSettings clip;
    for (float x : {0.0f, 0.001f, 0.5f, 0.999f, 1.0f})
        EXPECT_EQ(toneMapped(Color(x, x * 0.5f, 1.0f - x), clip),
                  Color(x, x * 0.5f, 1.0f - x));
}

Image ramp() {
    Image image(8, 2);
    for (int x = 0; x < 8; ++x) {
        image.at(x, 0) = Color(0.05f * float(x), 0.3f, 2.0f);
        image.at(x, 1) = Color(float(x), 0.01f, 0.0f);
    }
    return image;
}

TEST(ToneOutput, TheDefaultTouchesNothing) {
    Image image = ramp(), storage;
    for (OutputKind kind : {OutputKind::Display, OutputKind::Linear})
        EXPECT_EQ(&forOutput(image, ToneSettings{}, kind, storage), &image);
    ToneSettings aces;
    aces.curve = ToneCurve::Aces;
    EXPECT_EQ(&forOutput(image, aces, OutputKind::Linear, storage), &image);  // EXR
    EXPECT_EQ(storage.width(), 0);  // no pass, no copy
}

TEST(ToneOutput, EachStopDoublesEveryOutput) {
    Image image = ramp();
    for (float stops : {-2.0f, -1.0f, 1.0f, 2.0f, 3.0f}) {
        ToneSettings tone;
        tone.exposure = stops;
        tone.curve = ToneCurve::PbrNeutral;  // not for the linear output
        Image storage;
        const Image& exposed = forOutput(image, tone, OutputKind::Linear, storage);
        for (int y = 0; y < 2; ++y) {
            for (int x = 0; x < 8; ++x)
                EXPECT_EQ(exposed.at(x, y), image.at(x, y) * std::exp2(stops));
        }
        Image display;
        const Image& shown = forOutput(image, tone, OutputKind::Display, display);
        EXPECT_EQ(shown.at(3, 0), pbrNeutral(image.at(3, 0) * std::exp2(stops)));
    }
}

TEST(ToneOutput, ExrStaysLinearPngIsToneMapped) {
    Image image = ramp();
    WriteOptions options;
    options.tone.exposure = 1.0f;
    options.tone.curve = ToneCurve::Aces;
    std::string exr = testing::freshOutputPath("tone-aces.exr");
    writeImage(exr, image, options);
    Image stored = readImage(exr);
    for (int x = 0; x < 8; ++x) EXPECT_EQ(stored.at(x, 1), image.at(x, 1) * 2.0f);

    std::string png = testing::freshOutputPath("tone-aces.png");
    std::string clipped = testing::freshOutputPath("tone-clip.png");
    writeImage(png, image, options);
    writeImage(clipped, image, {});
    Image mapped = readImage(png), plain = readImage(clipped);
    bool differs = false;
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 8; ++x) {
            Color expected = aces(image.at(x, y) * 2.0f);
            for (int c = 0; c < 3; ++c)
                EXPECT_FLOAT_EQ(mapped.at(x, y)[c], srgbCode8(expected[c]) / 255.0f);
            differs = differs || !(mapped.at(x, y) == plain.at(x, y));
        }
    }
    EXPECT_TRUE(differs);

    // TIFF and the halftoned codes get the same curve: a TIFF holds the PNG's pixels, and
    // 256 levels (a tone per 8-bit code) leave the toned codes as they are.
    std::string tiff = testing::freshOutputPath("tone-aces.tif");
    writeImage(tiff, image, options);
    Image tiffStored = readImage(tiff);
    EXPECT_TRUE(std::equal(tiffStored.pixels().begin(), tiffStored.pixels().end(),
                           mapped.pixels().begin()));
    options.halftone.method = HalftoneMethod::Bayer;
    options.halftone.levels = 256;
    std::string halftoned = testing::freshOutputPath("tone-aces-bayer.png");
    writeImage(halftoned, image, options);
    Image halftoneStored = readImage(halftoned);
    EXPECT_TRUE(std::equal(halftoneStored.pixels().begin(), halftoneStored.pixels().end(),
                           mapped.pixels().begin()));
}

TEST(AutoExposure, TakesTheLogAverageToTheKey) {
    Image image(4, 4);  // two luminances, and black pixels that do not count
    for (int i = 0; i < 16; ++i)
        image.at(i % 4, i / 4) = Color(i < 4 ? 0.0f : i < 10 ? 0.5f : 2.0f);
    double expected =
        std::exp((6 * std::log(1e-4 + 0.5) + 6 * std::log(1e-4 + 2.0)) / 12);
    EXPECT_NEAR(logAverageLuminance(image), expected, 1e-6);
    EXPECT_NEAR(autoExposure(image), std::log2(0.18 / expected), 0.0005);
    EXPECT_EQ(autoExposure(Image(4, 4)), 0.0f);  // nothing lit: nothing to expose
    Image bright(2, 2, Color(1e9f));
    EXPECT_EQ(autoExposure(bright), -kMaxExposureStops);  // kept within the limits
}

// A scene's render, exposed as `--exposure auto` chooses, has the log-average luminance
// 0.18: within 0.2% (rounding to 1/1000 stop moves it by 0.035% at most, delta less).
TEST(AutoExposure, ARenderComesOutAtMiddleGrey) {
    Scene scene = parseSceneFile(testing::sourcePath("scenes/cornell-box.json"));
    scene.camera.width = 64;
    scene.camera.height = 48;
    Image render = renderRaycast(scene, RenderOptions{}).image;
    ToneSettings tone;
    tone.autoExposure = true;
    ToneSettings chosen = tone.resolved(render);
    EXPECT_FALSE(chosen.autoExposure);
    EXPECT_NE(chosen.exposure, 0.0f);
    Image storage;
    const Image& exposed = forOutput(render, tone, OutputKind::Linear, storage);
    EXPECT_NEAR(logAverageLuminance(exposed), 0.18, 0.18 * 0.002);
    Image fixedStorage;  // the chosen value, given back, gives the same values
    const Image& fixed = forOutput(render, chosen, OutputKind::Linear, fixedStorage);
    EXPECT_TRUE(std::equal(exposed.pixels().begin(), exposed.pixels().end(),
                           fixed.pixels().begin()));
}

}  // namespace
}  // namespace illum
