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
#include <string>
#include <vector>

#include "engine/core/error.h"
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

// Every band of rows read, top to bottom (the order a PNG decodes in), and the cache
// never past the bound by more than the few tiles a thread's lookups still point at.
TEST(TextureCache, A16kImageStaysWithinTheBound) {
    auto lookup = openTextures(sceneWithBigImage(), SceneFiles(),
                               TextureOptions{TextureFilter::Closest, kBoundMegabytes});
    int64_t most = 0;
    TextureBinding binding;
    for (int y = 7; y < kSide; y += 64) {
        for (int x : {3, kSide / 3, kSide / 2 + 1, kSide - 2}) {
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
