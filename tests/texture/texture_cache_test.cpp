// render.textureCacheMB against an image far past it: a 16384 x 16384 PNG (256 MB of
// 8-bit grey texels; a few MB on disk, written here once). PNG is untiled, so without
// OpenImageIO's autotile the cache would hold it as one 256 MB tile whatever the bound.
// The cache's own count of the bytes its tiles hold (OpenImageIO's
// "stat:cache_memory_used", the process's one shared cache) is read after every lookup.

#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/image/image_io.h"
#include "engine/scene/scene.h"
#include "engine/scene/scene_files.h"
#include "engine/texture/texture_lookup.h"
#include "tests/test_support.h"

namespace illum {
namespace {

constexpr int kSide = 16384;
constexpr int kBoundMegabytes = 16;
constexpr size_t kTile = 64 * 64;  // one autotiled tile of the grey image, in bytes

// Texel (x, y)'s code, y from the top row: distinct from tile to tile, varying within
// one, and cheap to compress.
int codeAt(int x, int y) { return ((x >> 6) * 5 + (y >> 6) * 3 + (x & 3)) & 255; }

// The image's path, written on first use (to a name of this process's, then renamed, so
// that a file left by an earlier or a parallel run is whole).
const std::string& bigImage() {
    static const std::string path = [] {
        std::filesystem::create_directories(ILLUM_TEST_OUTPUT_DIR);
        std::string final = testing::outputPath("cache-16k.png");
        if (std::filesystem::exists(final)) return final;
        std::string partial = final + "." + std::to_string(getpid()) + ".part.png";
        auto out = OIIO::ImageOutput::create(partial);
        OIIO::ImageSpec spec(kSide, kSide, 1, OIIO::TypeDesc::UINT8);
        spec.attribute("png:compressionLevel", 1);
        if (!out || !out->open(partial, spec)) throw Error("cannot write " + partial);
        std::vector<uint8_t> row(kSide);
        for (int y = 0; y < kSide; ++y) {
            for (int x = 0; x < kSide; ++x) row[size_t(x)] = uint8_t(codeAt(x, y));
            if (!out->write_scanline(y, 0, OIIO::TypeDesc::UINT8, row.data()))
                throw Error("cannot write " + partial);
        }
        out->close();
        std::filesystem::rename(partial, final);
        return final;
    }();
    return path;
}

Scene sceneWithBigImage() {
    Scene scene;
    scene.textures.push_back(
        {bigImage(), "cache.json: materials.m.diffuse", TextureColorSpace::Linear});
    return scene;
}

int64_t cacheBytesUsed() {
    int64_t used = 0;
    OIIO::ImageCache::create(true)->getattribute("stat:cache_memory_used",
                                                 OIIO::TypeDesc::INT64, &used);
    return used;
}

// Every band of rows read, top to bottom, and the cache never past the bound by more
// than the few tiles a thread's lookups still point at.
TEST(TextureCache, A16kImageStaysWithinTheBound) {
    auto lookup = openTextures(sceneWithBigImage(), SceneFiles(),
                               TextureOptions{TextureFilter::Closest, kBoundMegabytes});
    int64_t most = 0;
    TextureBinding binding;
    // 20 tiles of every band: 20 MB of tiles in all, more than the bound holds.
    for (int y = 7; y < kSide; y += 64) {
        for (int x = 3; x < kSide; x += kSide / 20 + 1) {
            const TextureQuery q{(x + 0.5f) / kSide, 1.0f - (y + 0.5f) / kSide};
            float value = -1.0f;
            lookup->lookup(binding, q, 1, &value);
            ASSERT_NEAR(value, codeAt(x, y) / 255.0f, 1e-6f) << "texel " << x << "," << y;
            most = std::max(most, cacheBytesUsed());
        }
    }
    const int64_t bound = int64_t(kBoundMegabytes) << 20;
    EXPECT_LE(most, bound + int64_t(4 * (kTile + 64)));
    EXPECT_GT(most, bound / 2);  // it did fill, and let tiles go
    float boundSet = 0.0f;
    OIIO::ImageCache::create(true)->getattribute("max_memory_MB", OIIO::TypeDesc::FLOAT,
                                                 &boundSet);
    EXPECT_EQ(boundSet, float(kBoundMegabytes));
}

// The files of this process's tiled copies (tiled_copy.h) in the temporary folder.
std::vector<std::string> tiledCopies() {
    std::vector<std::string> found;
    const std::string prefix = "illum-texture-" + std::to_string(getpid()) + "-";
    for (const auto& entry :
         std::filesystem::directory_iterator(std::filesystem::temp_directory_path())) {
        const std::string file = entry.path().filename().string();
        if (file.rfind(prefix, 0) == 0) found.push_back(entry.path().string());
    }
    return found;
}

// Read from the bottom row up, the order in which an untiled PNG's evicted bands would
// each be decoded again from its top: the image is read from a tiled copy instead, made
// once at open and removed with the lookup, every texel as before, within the bound.
TEST(TextureCache, AnUntiledImagePastTheBoundIsReadFromATiledCopy) {
    ASSERT_TRUE(tiledCopies().empty());
    auto lookup = openTextures(sceneWithBigImage(), SceneFiles(),
                               TextureOptions{TextureFilter::Closest, kBoundMegabytes});
    const std::vector<std::string> copies = tiledCopies();
    ASSERT_EQ(copies.size(), 1u);
    EXPECT_EQ(std::filesystem::path(copies[0]).extension(), ".tif");  // 8-bit codes
    int64_t most = 0;
    TextureBinding binding;
    for (int y = kSide - 9; y >= 0; y -= 64) {
        for (int x : {kSide - 2, kSide / 2 + 1, 5}) {
            const TextureQuery q{(x + 0.5f) / kSide, 1.0f - (y + 0.5f) / kSide};
            float value = -1.0f;
            lookup->lookup(binding, q, 1, &value);
            ASSERT_NEAR(value, codeAt(x, y) / 255.0f, 1e-6f) << "texel " << x << "," << y;
            most = std::max(most, cacheBytesUsed());
        }
    }
    EXPECT_LE(most, (int64_t(kBoundMegabytes) << 20) + int64_t(4 * (kTile + 64)));
    lookup.reset();
    EXPECT_TRUE(tiledCopies().empty());
}

// A colour map's copy holds its texels decoded from sRGB (half floats, in an OpenEXR):
// closest and bilinear reads of the copy, under a bound the image is past, are the
// reads of the same image held whole under a bound it fits, bit for bit.
TEST(TextureCache, ATiledCopyOfAColourMapReadsAsTheImageHeldWhole) {
    constexpr int kColourSide = 2048;  // 48 MB as floats: past 16 MB, within 256 MB
    const std::string path = testing::outputPath("cache-colour-2k.png");
    Image image(kColourSide, kColourSide);
    for (int y = 0; y < kColourSide; ++y)
        for (int x = 0; x < kColourSide; ++x)
            image.at(x, y) =
                Color(float((x * 7 + y) & 255) / 255.0f, float((x ^ y) & 255) / 255.0f,
                      float((x * y) & 255) / 255.0f);
    writeImage(path, image, WriteOptions{});
    Scene scene;
    scene.textures.push_back(
        {path, "colour.json: materials.m.diffuse", TextureColorSpace::Srgb});
    std::mt19937 random(5);
    std::uniform_real_distribution<float> coordinate(-0.5f, 1.5f);
    for (TextureFilter filter : {TextureFilter::Closest, TextureFilter::Bilinear}) {
        auto copied = openTextures(scene, SceneFiles(), TextureOptions{filter, 16});
        const std::vector<std::string> copies = tiledCopies();
        ASSERT_EQ(copies.size(), 1u);
        EXPECT_EQ(std::filesystem::path(copies[0]).extension(), ".exr");  // halves
        auto held = openTextures(scene, SceneFiles(), TextureOptions{filter, 256});
        EXPECT_EQ(tiledCopies().size(), 1u);  // held whole: no copy of its own
        TextureBinding binding;
        for (int i = 0; i < 2000; ++i) {
            const TextureQuery q{coordinate(random), coordinate(random)};
            float a[3], b[3];
            copied->lookup(binding, q, 3, a);
            held->lookup(binding, q, 3, b);
            for (int c = 0; c < 3; ++c)
                ASSERT_EQ(a[c], b[c]) << "at " << q.s << "," << q.t << " channel " << c;
        }
    }
}

// Trilinear needs MIP levels the image does not store; OpenImageIO would make them in a
// cache twice the image's 256 MB: refused, with what would do.
TEST(TextureCache, MipLevelsPastTheBoundAreRefusedNamingWhatWouldDo) {
    try {
        openTextures(sceneWithBigImage(), SceneFiles(),
                     TextureOptions{TextureFilter::Trilinear, kBoundMegabytes});
        FAIL() << "a 16k image without MIP levels opened under trilinear at 16 MB";
    } catch (const SceneError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("cache.json"), std::string::npos) << message;
        EXPECT_NE(message.find(bigImage()), std::string::npos) << message;
        EXPECT_NE(message.find("16384 x 16384, stored without MIP levels"),
                  std::string::npos)
            << message;
        EXPECT_NE(message.find("raise it to 512 MB"), std::string::npos) << message;
    }
}

}  // namespace
}  // namespace illum
