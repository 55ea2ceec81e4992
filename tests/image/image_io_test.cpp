#include "engine/image/image_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>

#include "engine/core/error.h"
#include "engine/image/compare.h"
#include "engine/image/srgb.h"
#include "tests/test_support.h"

namespace illum {
namespace {

Image gradient(int width, int height) {
    Image image(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            image.at(x, y) =
                Color(float(x) / (width - 1), float(y) / (height - 1), 0.25f);
        }
    }
    return image;
}

TEST(Srgb, TransferFunctionRoundTripsAndHitsKnownValues) {
    EXPECT_FLOAT_EQ(linearToSrgb(0.0f), 0.0f);
    EXPECT_FLOAT_EQ(linearToSrgb(1.0f), 1.0f);
    EXPECT_NEAR(linearToSrgb(0.5f), 0.735357f, 1e-5f);  // IEC 61966-2-1
    EXPECT_NEAR(linearToSrgb(0.002f), 0.002f * 12.92f, 1e-7f);
    EXPECT_FLOAT_EQ(linearToSrgb(7.0f), 1.0f);  // clamped
    for (float v : {0.001f, 0.02f, 0.2f, 0.7f})
        EXPECT_NEAR(srgbToLinear(linearToSrgb(v)), v, 1e-5f);
}

TEST(ImageIo, PngIsSrgbEncodedEightBit) {
    std::string path = testing::freshOutputPath("gradient8.png");
    Image image = gradient(16, 8);
    writeImage(path, image, {});
    Image stored = readImage(path);
    ASSERT_EQ(stored.width(), 16);
    for (int x = 0; x < 16; ++x) {
        float expected = std::round(linearToSrgb(image.at(x, 3).r) * 255.0f) / 255.0f;
        EXPECT_NEAR(stored.at(x, 3).r, expected, 1e-6f);
    }
}

TEST(ImageIo, SixteenBitPngKeepsFinerSteps) {
    std::string path8 = testing::freshOutputPath("gradient8b.png"),
                path16 = testing::freshOutputPath("gradient16.tif");
    Image image = gradient(64, 4);
    writeImage(path8, image, WriteOptions{8, {}});
    writeImage(path16, image, WriteOptions{16, {}});
    Image encoded(64, 4);
    for (int x = 0; x < 64; ++x) {
        for (int y = 0; y < 4; ++y) {
            Color c = image.at(x, y);
            encoded.at(x, y) =
                Color(linearToSrgb(c.r), linearToSrgb(c.g), linearToSrgb(c.b));
        }
    }
    double error8 = compareImages(readImage(path8), encoded).rmse;
    double error16 = compareImages(readImage(path16), encoded).rmse;
    EXPECT_LT(error16, 1.0 / 65535.0);
    EXPECT_GT(error8, 10.0 * error16);
}

TEST(ImageIo, ExrKeepsLinearFloat) {
    std::string path = testing::freshOutputPath("linear.exr");
    Image image = gradient(8, 8);
    image.at(3, 3) = Color(12.5f, 0.001f, 100.0f);  // beyond display range
    writeImage(path, image, {});
    Image stored = readImage(path);
    EXPECT_EQ(stored.at(3, 3), image.at(3, 3));
    EXPECT_EQ(stored.at(7, 2), image.at(7, 2));
}

TEST(ImageIo, MetadataIsStored) {
    for (const char* name : {"meta.png", "meta.exr"}) {
        std::string path = testing::freshOutputPath(name);
        writeImage(path, gradient(4, 4),
                   WriteOptions{0,
                                {{"illum:scene", "scenes/x.json"},
                                 {"illum:sceneHash", "fnv1a64:0123456789abcdef"}}});
        std::map<std::string, std::string> metadata;
        for (const auto& [key, value] : readImageMetadata(path)) metadata[key] = value;
        EXPECT_EQ(metadata["illum:scene"], "scenes/x.json") << name;
        EXPECT_EQ(metadata["illum:sceneHash"], "fnv1a64:0123456789abcdef") << name;
    }
}

TEST(ImageIo, TiffKeepsMetadataInItsDescription) {
    std::string path = testing::freshOutputPath("meta.tif");
    writeImage(path, gradient(4, 4), WriteOptions{16, {{"illum:scene", "a.json"}}});
    std::string description;
    for (const auto& [key, value] : readImageMetadata(path)) {
        if (key == "ImageDescription") description = value;
    }
    EXPECT_EQ(description, "illum:scene=a.json");
}

TEST(ImageIo, UnknownExtensionIsAnErrorAndWritesNothing) {
    std::string path = testing::freshOutputPath("picture.bmpx");
    EXPECT_THROW(writeImage(path, gradient(4, 4), {}), Error);
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_THROW(checkOutputPath(testing::freshOutputPath("x.jpg"), 16), Error);
    EXPECT_THROW(checkOutputPath(testing::freshOutputPath("x.png"), 12), Error);
}

TEST(ImageIo, FailedWriteLeavesNoFileOrTemporary) {
    std::string directory = testing::freshOutputPath("no-such-dir");
    std::string path = directory + "/out.png";
    EXPECT_THROW(writeImage(path, gradient(4, 4), {}), Error);
    EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(ImageIo, NonFiniteValuesNeverReachAFile) {
    std::string path = testing::freshOutputPath("nan.png");
    Image image(2, 1);
    image.at(0, 0) = Color(std::numeric_limits<float>::quiet_NaN(), 1.0f, -1.0f);
    image.at(1, 0) = Color(std::numeric_limits<float>::infinity());
    writeImage(path, image, {});
    Image stored = readImage(path);
    EXPECT_EQ(stored.at(0, 0), Color(0.0f, 1.0f, 0.0f));
    EXPECT_EQ(stored.at(1, 0), Color(1.0f));
}

TEST(ImageIo, NamedChannelsRoundTrip) {
    std::string path = testing::freshOutputPath("channels.exr");
    writeNamedChannels(path, 2, 1, {"secondaryRays", "depthCutoffs"}, {1, 2, 3, 4},
                       {{"illum:scene", "a.json"}});
    std::vector<std::string> names = readChannelNames(path);
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"depthCutoffs", "secondaryRays"}));
    EXPECT_THROW(writeNamedChannels(testing::freshOutputPath("channels.png"), 1, 1, {"a"},
                                    {0}, {}),
                 Error);
}

TEST(Compare, IdenticalPassesAndDifferentFails) {
    Image a = gradient(10, 10), b = gradient(10, 10);
    CompareResult same = compareImages(a, b);
    EXPECT_TRUE(same.passed());
    EXPECT_EQ(same.verdict, CompareVerdict::Pass);
    EXPECT_EQ(same.rmse, 0.0);
    for (int x = 0; x < 10; ++x) b.at(x, 0) += Color(0.1f);
    CompareResult different = compareImages(a, b);
    EXPECT_FALSE(different.passed());
    EXPECT_NEAR(different.maxError, 0.1, 1e-6);
    EXPECT_NEAR(different.fractionOverFail, 0.1, 1e-9);
    EXPECT_FALSE(compareImages(a, gradient(10, 9)).sameSize);
}

}  // namespace
}  // namespace illum
