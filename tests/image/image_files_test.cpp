// illum's own image writers and readers (one library per format) against OpenImageIO
// as an independent reader and writer, and the formats' edge cases.

#include "engine/image/image_files.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>

#include "engine/core/error.h"
#include "engine/image/image_io.h"
#include "engine/image/srgb.h"
#include "tests/test_support.h"
#include "tools/compose.h"

namespace illum {
namespace {

// Smooth ramps plus values past the display range and a few out of range entirely.
Image testImage(int width, int height) {
    Image image(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            image.at(x, y) =
                Color(float(x) / float(width - 1), float(y) / float(height - 1),
                      0.5f * float((x * 7 + y * 3) % 11) / 10.0f);
        }
    }
    image.at(1, 1) = Color(3.5f, -0.25f, 1e-6f);
    image.at(2, 1) = Color(70000.0f, 0.001f, 1e-30f);
    return image;
}

struct OiioImage {
    int width = 0, height = 0, channels = 0;
    std::vector<float> values;
    std::map<std::string, std::string> metadata;
};

OiioImage readWithOiio(const std::string& path) {
    auto input = OIIO::ImageInput::open(path);
    EXPECT_TRUE(input) << OIIO::geterror();
    OiioImage image;
    if (!input) return image;
    const OIIO::ImageSpec& spec = input->spec();
    image.width = spec.width;
    image.height = spec.height;
    image.channels = spec.nchannels;
    image.values.resize(size_t(spec.width) * spec.height * spec.nchannels);
    EXPECT_TRUE(input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT,
                                  image.values.data()));
    for (const OIIO::ParamValue& param : spec.extra_attribs)
        image.metadata[param.name().string()] = param.get_string();
    return image;
}

TEST(Srgb8Table, EqualsTheFormulaEverywhere) {
    // Every float within 2^12 ulps of each code's first value, where a table could be off
    // by one, and a stride through all of [0, 1].
    auto formula = [](float v) { return int(std::lround(linearToSrgb(v) * 255.0f)); };
    int checked = 0;
    for (int code = 1; code <= 255; ++code) {
        uint32_t low = 0, high = 0x3F800000u;
        while (high - low > 1) {
            uint32_t middle = low + (high - low) / 2;
            (formula(std::bit_cast<float>(middle)) >= code ? high : low) = middle;
        }
        for (int64_t bits = int64_t(high) - 4096; bits <= int64_t(high) + 4096; ++bits) {
            if (bits < 0 || bits > 0x3F800000) continue;
            float v = std::bit_cast<float>(uint32_t(bits));
            ASSERT_EQ(int(srgbCode8(v)), formula(v)) << "at " << v;
            ++checked;
        }
    }
    for (uint32_t bits = 0; bits <= 0x3F800000u; bits += 4099) {
        float v = std::bit_cast<float>(bits);
        ASSERT_EQ(int(srgbCode8(v)), formula(v)) << "at " << v;
        ++checked;
    }
    EXPECT_GT(checked, 1000000);
    EXPECT_EQ(srgbCode8(-1.0f), 0);
    EXPECT_EQ(srgbCode8(2.0f), 255);
    EXPECT_EQ(srgbCode8(std::numeric_limits<float>::infinity()), 255);
    EXPECT_EQ(srgbCode8(std::numeric_limits<float>::quiet_NaN()), 0);
    // -0 (a product with a zero, say) clamps to itself: its sign bit must not pick a
    // bucket.
    EXPECT_EQ(srgbCode8(-0.0f), 0);
    EXPECT_EQ(srgbCode8(-std::numeric_limits<float>::denorm_min()), 0);
    EXPECT_EQ(srgbCode8(std::numeric_limits<float>::denorm_min()), 0);
}

// Each quantized format, read back by illum and by OpenImageIO: the same codes, and
// the codes of the sRGB formula.
TEST(ImageFiles, QuantizedFormatsReadTheSameByOpenImageIO) {
    Image busy = testImage(37, 19), smooth = busy;
    for (int y = 0; y < 19; ++y)
        for (int x = 0; x < 37; ++x) smooth.at(x, y).b = 0.25f;
    struct Case {
        const char* name;
        int bits;
        double tolerance;  // in code units of the format's range
    };
    for (Case c :
         {Case{"q8.png", 8, 0.0}, Case{"q16.png", 16, 0.0}, Case{"q8.tif", 8, 0.0},
          Case{"q16.tif", 16, 0.0}, Case{"q8.jpg", 8, 0.0}}) {
        std::string path = testing::freshOutputPath(c.name);
        bool lossy = std::string(c.name).ends_with(".jpg");
        // JPEG halves the chroma resolution: a smooth card for it.
        const Image& image = lossy ? smooth : busy;
        writeImage(path, image, WriteOptions{c.bits, {{"illum:scene", "x.json"}}});
        Image ours = readImage(path);
        OiioImage theirs = readWithOiio(path);
        ASSERT_EQ(theirs.width, 37) << c.name;
        ASSERT_EQ(theirs.height, 19) << c.name;
        ASSERT_EQ(theirs.channels, 3) << c.name;
        float maxCode = c.bits == 16 ? 65535.0f : 255.0f;
        double worstToFormula = 0.0, squaredToFormula = 0.0;
        for (int y = 0; y < 19; ++y) {
            for (int x = 0; x < 37; ++x) {
                for (int k = 0; k < 3; ++k) {
                    float mine = ours.at(x, y)[k];
                    float other = theirs.values[(size_t(y) * 37 + x) * 3 + k];
                    // OIIO converts codes to float its own way: within rounding.
                    ASSERT_NEAR(mine, other, 1e-6f) << c.name << " at " << x << "," << y;
                    float formula =
                        std::round(linearToSrgb(image.at(x, y)[k]) * maxCode) / maxCode;
                    worstToFormula =
                        std::max(worstToFormula, double(std::abs(mine - formula)));
                    squaredToFormula += double(mine - formula) * double(mine - formula);
                }
            }
        }
        if (lossy) {
            // No worse than OpenImageIO's own JPEG of the same codes.
            std::string theirsPath = testing::freshOutputPath("oiio.jpg");
            auto output = OIIO::ImageOutput::create(theirsPath);
            ASSERT_TRUE(output);
            ASSERT_TRUE(output->open(theirsPath,
                                     OIIO::ImageSpec(37, 19, 3, OIIO::TypeDesc::UINT8)));
            std::vector<uint8_t> codes;
            for (const Color& pixel : image.pixels())
                for (int k = 0; k < 3; ++k) codes.push_back(srgbCode8(pixel[k]));
            ASSERT_TRUE(output->write_image(OIIO::TypeDesc::UINT8, codes.data()));
            output->close();
            OiioImage oiioJpeg = readWithOiio(theirsPath);
            double oiioSquared = 0.0;
            for (size_t i = 0; i < codes.size(); ++i) {
                double d = oiioJpeg.values[i] - codes[i] / 255.0;
                oiioSquared += d * d;
            }
            EXPECT_LE(squaredToFormula, oiioSquared * 1.1 + 1e-6) << c.name;
        } else {
            EXPECT_EQ(worstToFormula, 0.0) << c.name;
        }
    }
}

TEST(ImageFiles, PngSaysItIsSrgbAndKeepsItsText) {
    std::string path = testing::freshOutputPath("srgb.png");
    writeImage(path, testImage(4, 4), WriteOptions{0, {{"illum:settings", "spp=4 a=b"}}});
    OiioImage theirs = readWithOiio(path);
    EXPECT_EQ(theirs.metadata["oiio:ColorSpace"], "sRGB");
    EXPECT_EQ(theirs.metadata["illum:settings"], "spp=4 a=b");
    EXPECT_EQ(theirs.metadata["Software"], "illum");
}

TEST(ImageFiles, ExrCompressionsAreLosslessExceptDwa) {
    Image image = testImage(40, 33);
    std::map<std::string, uintmax_t> sizes;
    for (ExrCompression compression :
         {ExrCompression::None, ExrCompression::Rle, ExrCompression::Zips,
          ExrCompression::Zip, ExrCompression::Piz, ExrCompression::Dwaa,
          ExrCompression::Dwab}) {
        std::string name = "c" + std::to_string(int(compression)) + ".exr";
        std::string path = testing::freshOutputPath(name);
        WriteOptions options{0, {{"illum:scene", "x.json"}}};
        options.exrCompression = compression;
        writeImage(path, image, options);
        Image ours = readImage(path);
        OiioImage theirs = readWithOiio(path);
        ASSERT_EQ(theirs.channels, 3);
        EXPECT_EQ(theirs.metadata["illum:scene"], "x.json") << name;
        bool lossy =
            compression == ExrCompression::Dwaa || compression == ExrCompression::Dwab;
        double worst = 0.0;
        for (int y = 0; y < 33; ++y) {
            for (int x = 0; x < 40; ++x) {
                for (int k = 0; k < 3; ++k) {
                    float mine = ours.at(x, y)[k];
                    ASSERT_EQ(mine, theirs.values[(size_t(y) * 40 + x) * 3 + k]) << name;
                    float original = image.at(x, y)[k];
                    if (!lossy) {
                        ASSERT_EQ(mine, original) << name << " at " << x << "," << y;
                    } else if (std::abs(original) <= 1.0f) {
                        worst = std::max(worst, double(std::abs(mine - original)));
                    }
                }
            }
        }
        if (lossy) {
            EXPECT_LT(worst, 0.05) << name;
        }
        sizes[name] = std::filesystem::file_size(path);
    }
    EXPECT_LT(sizes["c3.exr"], sizes["c0.exr"]);  // zip stores less than none
}

TEST(ImageFiles, HalfExrIsWithinHalfPrecisionAndFinite) {
    Image image = testImage(16, 8);
    std::string path = testing::freshOutputPath("half.exr");
    writeImage(path, image, WriteOptions{16, {}});
    Image stored = readImage(path);
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 16; ++x) {
            for (int k = 0; k < 3; ++k) {
                float original = image.at(x, y)[k], half = stored.at(x, y)[k];
                ASSERT_TRUE(std::isfinite(half));
                if (std::abs(original) <= 65504.0f && std::abs(original) >= 6.2e-5f) {
                    // 11 significant bits: half an ulp is 2^-11 of the value.
                    EXPECT_LE(std::abs(half - original), std::abs(original) * 0x1p-11f);
                }
            }
        }
    }
    EXPECT_EQ(stored.at(2, 1).r, 65504.0f);  // 70000 clamped to half's largest
    OiioImage theirs = readWithOiio(path);
    auto input = OIIO::ImageInput::open(path);
    ASSERT_TRUE(input);
    EXPECT_EQ(input->spec().format, OIIO::TypeDesc::HALF);
    EXPECT_LT(std::filesystem::file_size(path),
              size_t(16 * 8 * 3 * 4));  // half the float payload, plus a header
}

// A header past what illum reads is refused before anything is allocated for it (a
// hostile file cannot make a reader allocate gigabytes): by side, pixels, channels.
// readImage(path) refuses the file with an Error naming it and saying `reason`.
void expectReadErrorNaming(const std::string& path, const std::string& reason) {
    try {
        readImage(path);
        ADD_FAILURE() << "no error for " << path;
    } catch (const Error& error) {
        std::string message = error.what();
        EXPECT_NE(message.find(path), std::string::npos) << message;
        EXPECT_NE(message.find(reason), std::string::npos) << message;
    }
}

TEST(ImageFiles, RefusesSizesPastWhatIllumReads) {
    EXPECT_EQ(imageSizeProblem(16384, 4096, 3), "");
    EXPECT_EQ(imageSizeProblem(16385, 1, 3),
              "a 16385 x 1 image is past the 16384-pixel side illum reads");
    EXPECT_EQ(imageSizeProblem(9000, 9000, 3),
              "a 9000 x 9000 image is past the 67108864 pixels illum reads");
    EXPECT_EQ(imageSizeProblem(2, 2, 65),
              "a 2 x 2 image of 65 channels is past the 64 channels illum reads");
    EXPECT_EQ(imageSizeProblem(0, 2, 3), "a 0 x 2 image is empty");
    EXPECT_EQ(imageSizeProblem(8192, 8192, 4), "");
    EXPECT_EQ(
        imageSizeProblem(8192, 8192, 5),
        "a 8192 x 8192 image of 5 channels is past the 268435456 values illum reads");
    // Files of every format, 20000 pixels wide, written by another program.
    std::vector<float> row(20000 * 3, 0.5f);
    for (const char* extension : {".png", ".tif", ".exr", ".jpg"}) {
        std::string path = testing::freshOutputPath(std::string("wide") + extension);
        auto output = OIIO::ImageOutput::create(path);
        ASSERT_TRUE(output);
        OIIO::ImageSpec spec(20000, 1, 3, OIIO::TypeDesc::UINT8);
        ASSERT_TRUE(output->open(path, spec)) << path;
        ASSERT_TRUE(output->write_image(OIIO::TypeDesc::FLOAT, row.data()));
        output->close();
        expectReadErrorNaming(path, "20000");
    }
}

// A length in a file's header that claims more bytes than the file holds (found by
// image_fuzzer: a 1 KB EXR whose string attribute claimed 2 GB, a 229-byte PNG whose
// tEXt chunk claimed 738 MB, each of which its library allocates before reading).
TEST(ImageFiles, RefusesLengthsPastTheFileEnd) {
    struct Case {
        const char* name;
        std::string field;  // the bytes before the length, written big- or little-endian
        const char* length;
        const char* expected;
    };
    const Case cases[] = {
        {"claims.exr", std::string("illum:settings") + '\0' + "string" + '\0',
         "\xff\xff\xff\x7f", "'illum:settings' claims 2147483647 bytes"},
        {"claims.png", "", "\x2c\x00\x00\x0f", "chunk 'tEXt' claims 738197519 bytes"},
    };
    for (const Case& c : cases) {
        std::string path = testing::freshOutputPath(c.name);
        writeImage(path, testImage(4, 4), WriteOptions{0, {{"illum:settings", "spp=4"}}});
        std::string bytes;
        {
            std::ifstream in(path, std::ios::binary);
            bytes.assign(std::istreambuf_iterator<char>(in), {});
        }
        // The file reads as it is, and not with the length made far past its end.
        EXPECT_EQ(readImage(path).width(), 4) << path;
        size_t at = c.field.empty() ? bytes.find("tEXt") - 4 : bytes.find(c.field);
        ASSERT_LT(at, bytes.size()) << path;
        bytes.replace(at + c.field.size(), 4, std::string(c.length, 4));
        std::ofstream(path, std::ios::binary) << bytes;
        expectReadErrorNaming(path, c.expected);
    }
}

// Files written by another program: grey, alpha, palette PNGs and an EXR with extra
// channels, read by illum's readers.
TEST(ImageFiles, ReadsWhatOthersWrite) {
    std::vector<float> grey(6 * 4);
    for (size_t i = 0; i < grey.size(); ++i) grey[i] = float(i) / float(grey.size() - 1);
    {
        std::string path = testing::freshOutputPath("grey.png");
        auto output = OIIO::ImageOutput::create(path);
        ASSERT_TRUE(output);
        OIIO::ImageSpec spec(6, 4, 1, OIIO::TypeDesc::UINT8);
        ASSERT_TRUE(output->open(path, spec));
        ASSERT_TRUE(output->write_image(OIIO::TypeDesc::FLOAT, grey.data()));
        output->close();
        Image image = readImage(path);
        EXPECT_EQ(image.width(), 6);
        EXPECT_FLOAT_EQ(image.at(5, 3).g, 1.0f);
        EXPECT_EQ(image.at(2, 1).r, image.at(2, 1).b);
        EXPECT_NEAR(image.at(2, 1).r, grey[8], 0.5f / 255.0f);
    }
    {
        std::string path = testing::freshOutputPath("rgba.png");
        auto output = OIIO::ImageOutput::create(path);
        OIIO::ImageSpec spec(2, 1, 4, OIIO::TypeDesc::UINT16);
        ASSERT_TRUE(output->open(path, spec));
        // Opaque: OIIO would divide colours by a partial alpha (it takes them as
        // premultiplied) before storing them in a PNG.
        float values[8] = {1.0f, 0.0f, 0.5f, 1.0f, 0.0f, 1.0f, 0.0f, 1.0f};
        ASSERT_TRUE(output->write_image(OIIO::TypeDesc::FLOAT, values));
        output->close();
        Image image = readImage(path);
        EXPECT_NEAR(image.at(0, 0).b, 0.5f, 1e-4f);
        EXPECT_EQ(image.at(1, 0).g, 1.0f);
        std::vector<std::string> names = readChannelNames(path);
        EXPECT_EQ(names.size(), 4u);
    }
    {
        std::string path = testing::freshOutputPath("extra.exr");
        auto output = OIIO::ImageOutput::create(path);
        OIIO::ImageSpec spec(2, 1, 4, OIIO::TypeDesc::FLOAT);
        spec.channelnames = {"A", "B", "G", "R"};
        ASSERT_TRUE(output->open(path, spec));
        float values[8] = {9.0f, 3.0f, 2.0f, 1.0f, 9.0f, 6.0f, 5.0f, 4.0f};
        ASSERT_TRUE(output->write_image(OIIO::TypeDesc::FLOAT, values));
        output->close();
        Image image = readImage(path);  // by name, not by position
        EXPECT_EQ(image.at(0, 0), Color(1.0f, 2.0f, 3.0f));
        EXPECT_EQ(image.at(1, 0), Color(4.0f, 5.0f, 6.0f));
    }
}

TEST(ImageFiles, CorruptOrMissingFilesAreErrorsNamingTheFile) {
    Image image = testImage(32, 32);
    for (const char* name : {"cut.png", "cut.exr", "cut.tif", "cut.jpg"}) {
        std::string path = testing::freshOutputPath(name);
        writeImage(path, image, {});
        uintmax_t size = std::filesystem::file_size(path);
        std::filesystem::resize_file(path, size / 2);
        try {
            readImage(path);
            ADD_FAILURE() << name << ": a truncated file was read";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        }
        std::ofstream(path, std::ios::trunc) << "not an image at all";
        EXPECT_THROW(readImage(path), Error) << name;
        std::filesystem::remove(path);
        EXPECT_THROW(readImage(path), Error) << name;
    }
    EXPECT_THROW(readImage(testing::freshOutputPath("x.bmp")), Error);
}

TEST(ImageFiles, ExrBitDepthsAreFloatOrHalf) {
    EXPECT_EQ(bitsPerChannelFor("a.exr", 0), 32);
    EXPECT_EQ(bitsPerChannelFor("a.png", 0), 8);
    EXPECT_THROW(checkOutputPath(testing::freshOutputPath("x.exr"), 8), Error);
    EXPECT_THROW(checkOutputPath(testing::freshOutputPath("x.png"), 32), Error);
    EXPECT_NO_THROW(checkOutputPath(testing::freshOutputPath("x.exr"), 16));
}

TEST(Compose, LabelsAreDrawnOverTheStripAndPanelsCopied) {
    Image panel(60, 20, Color(0.25f, 0.5f, 0.75f));
    bool drawn = false;
    Image sheet = composePanels({{panel, "Wg"}, {panel, ""}}, 8, &drawn, 18);
    ASSERT_TRUE(drawn)
        << "DejaVu Sans (fonts-dejavu-core, installed by scripts/setup.sh)";
    int strip = sheet.height() - 20;
    float brightest = 0.0f;
    for (int y = 0; y < strip; ++y)
        for (int x = 0; x < 60; ++x) brightest = std::max(brightest, sheet.at(x, y).r);
    EXPECT_GT(brightest, 0.9f);  // white glyphs over the dark strip
    float secondLabel = 0.0f;
    for (int y = 0; y < strip; ++y)
        for (int x = 68; x < 128; ++x)
            secondLabel = std::max(secondLabel, sheet.at(x, y).r);
    EXPECT_LT(secondLabel, 0.03f);  // an empty label draws nothing
    EXPECT_EQ(sheet.at(10, strip + 5), panel.at(10, 5));
    EXPECT_EQ(sheet.at(70, strip + 5), panel.at(2, 5));
}

}  // namespace
}  // namespace illum
