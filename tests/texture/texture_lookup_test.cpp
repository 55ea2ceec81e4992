// The texture plugin through openTextures: texels of known codes written by illum's own
// PNG writer and read back at their centres, through each wrap mode, the t flip, sRGB
// decoding; the MIP chain's mean; bad images and a missing plugin; lookup16 against
// single lookups; and the image's bytes read from memory (SceneFiles) alone.

#include "engine/texture/texture_lookup.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <random>
#include <thread>

#include "engine/core/error.h"
#include "engine/core/isa.h"
#include "engine/image/image_io.h"
#include "engine/image/srgb.h"
#include "engine/scene/scene.h"
#include "engine/scene/scene_files.h"
#include "engine/texture/texture_plugin.h"
#include "tests/test_support.h"

namespace illum {
namespace {

using testing::freshOutputPath;
using testing::outputPath;

constexpr int kWidth = 4, kHeight = 2;

// The 8-bit code of texel (x, y), y from the image's top row, channel c: all distinct.
int code(int x, int y, int c) { return 20 + 60 * x + 25 * y + 7 * c; }

// A PNG whose texel (x, y) holds code(x, y, c): the linear values illum's writer encodes
// to exactly those codes.
std::string writeTexels(const std::string& name) {
    Image image(kWidth, kHeight);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x)
            image.at(x, y) = Color(srgbToLinear(code(x, y, 0) / 255.0f),
                                   srgbToLinear(code(x, y, 1) / 255.0f),
                                   srgbToLinear(code(x, y, 2) / 255.0f));
    std::string path = freshOutputPath(name);
    writeImage(path, image, WriteOptions{});
    return path;
}

Scene sceneWith(std::vector<TextureImage> images) {
    Scene scene;
    scene.textures = std::move(images);
    return scene;
}

std::unique_ptr<TextureLookup> open(const Scene& scene, TextureFilter filter) {
    return openTextures(scene, SceneFiles(), TextureOptions{filter, 16});
}

// (s, t) of texel (x, y)'s centre: s across, t up the image (its top row at t near 1).
TextureQuery centre(int x, int y) {
    return {(x + 0.5f) / kWidth, 1.0f - (y + 0.5f) / kHeight};
}

std::array<float, 3> read(const TextureLookup& lookup, const TextureBinding& binding,
                          TextureQuery q) {
    std::array<float, 3> v{};
    lookup.lookup(binding, q, 3, v.data());
    return v;
}

class TexelsTest : public ::testing::Test {
  protected:
    void SetUp() override {
        path_ = writeTexels("texels.png");
        scene_ = sceneWith(
            {{path_, "test.json: materials.m.diffuse", TextureColorSpace::Linear},
             {path_, "test.json: materials.m.specular", TextureColorSpace::Srgb}});
        lookup_ = open(scene_, TextureFilter::Closest);
        ASSERT_TRUE(lookup_);
    }

    // Texel (x, y)'s value as a data map: its codes over 255.
    void expectTexel(const std::array<float, 3>& v, int x, int y, const char* what) {
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(v[c], code(x, y, c) / 255.0f, 1e-6f)
                << what << ": texel " << x << "," << y << " channel " << c;
    }

    std::string path_;
    Scene scene_;
    std::unique_ptr<TextureLookup> lookup_;
};

TEST_F(TexelsTest, EachTexelAtItsCentreTIsUpTheImage) {
    TextureBinding linear;  // image 0
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x)
            expectTexel(read(*lookup_, linear, centre(x, y)), x, y, "centre");
    // Near t = 1 is the top row, near t = 0 the bottom one.
    expectTexel(read(*lookup_, linear, {0.1f, 0.95f}), 0, 0, "top");
    expectTexel(read(*lookup_, linear, {0.1f, 0.05f}), 0, kHeight - 1, "bottom");
}

TEST_F(TexelsTest, WrapModesOutsideTheUnitSquare) {
    TextureBinding binding;
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            TextureQuery q = centre(x, y);
            binding.wrapS = binding.wrapT = TextureWrap::Repeat;
            expectTexel(read(*lookup_, binding, {q.s + 1.0f, q.t - 2.0f}), x, y,
                        "repeat");
            expectTexel(read(*lookup_, binding, {q.s - 3.0f, q.t + 1.0f}), x, y,
                        "repeat");
            binding.wrapS = binding.wrapT = TextureWrap::Mirror;
            // Mirrored across s = 1 and across t = 0 (the bottom edge).
            expectTexel(read(*lookup_, binding, {2.0f - q.s, q.t}), x, y, "mirror s");
            expectTexel(read(*lookup_, binding, {q.s, -q.t}), x, y, "mirror t");
            binding.wrapS = binding.wrapT = TextureWrap::Clamp;
            expectTexel(read(*lookup_, binding, {1.7f, q.t}), kWidth - 1, y,
                        "clamp s > 1");
            expectTexel(read(*lookup_, binding, {-0.4f, q.t}), 0, y, "clamp s < 0");
            // Beyond t = 1 is beyond the top row; below t = 0 beyond the bottom one.
            expectTexel(read(*lookup_, binding, {q.s, 1.3f}), x, 0, "clamp t > 1");
            expectTexel(read(*lookup_, binding, {q.s, -0.3f}), x, kHeight - 1,
                        "clamp t < 0");
            binding.wrapS = binding.wrapT = TextureWrap::Black;
            for (TextureQuery outside :
                 {TextureQuery{q.s + 1.0f, q.t}, TextureQuery{q.s, q.t - 1.0f}})
                for (float v : read(*lookup_, binding, outside)) EXPECT_EQ(v, 0.0f);
            expectTexel(read(*lookup_, binding, q), x, y, "black, inside");
        }
    }
    // Each axis its own mode: s repeats while t clamps.
    binding.wrapS = TextureWrap::Repeat;
    binding.wrapT = TextureWrap::Clamp;
    expectTexel(read(*lookup_, binding, {centre(1, 0).s + 2.0f, 5.0f}), 1, 0,
                "repeat, clamp");
}

TEST_F(TexelsTest, ColourMapsAreDecodedFromSrgbDataMapsReadAsStored) {
    TextureBinding srgb;
    srgb.image = 1;
    TextureBinding linear;
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            std::array<float, 3> decoded = read(*lookup_, srgb, centre(x, y));
            for (int c = 0; c < 3; ++c)  // half floats: 11 bits
                EXPECT_NEAR(decoded[c], srgbToLinear(code(x, y, c) / 255.0f),
                            1e-3f * srgbToLinear(code(x, y, c) / 255.0f));
        }
    }
}

// Code 188 is about 0.5 linear (IEC 61966-2-1's curve, image/srgb.h) as a colour map,
// 188/255 as a data map.
TEST(TextureLookup, Code188DecodesToAboutOneHalf) {
    Image image(1, 1, Color(srgbToLinear(188 / 255.0f)));
    const std::string path = freshOutputPath("code188.png");
    writeImage(path, image, WriteOptions{});
    Scene scene = sceneWith({{path, "colour", TextureColorSpace::Srgb},
                             {path, "data", TextureColorSpace::Linear}});
    for (TextureFilter filter : {TextureFilter::Closest, TextureFilter::Trilinear}) {
        auto lookup = open(scene, filter);
        TextureBinding colour, data;
        data.image = 1;
        std::array<float, 3> decoded = read(*lookup, colour, {0.3f, 0.6f});
        std::array<float, 3> stored = read(*lookup, data, {0.3f, 0.6f});
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(decoded[c], srgbToLinear(188 / 255.0f), 5e-4f);
            EXPECT_NEAR(decoded[c], 0.5f, 0.005f);
            EXPECT_NEAR(stored[c], 188 / 255.0f, 1e-6f);
        }
    }
}

// A footprint wider than the image reads its coarsest MIP level: the mean of its texels.
TEST(TextureLookup, TrilinearAtALargeFootprintIsTheImagesMean) {
    constexpr int kSide = 64;
    Image image(kSide, kSide);
    double sum[3] = {0.0, 0.0, 0.0};
    for (int y = 0; y < kSide; ++y) {
        for (int x = 0; x < kSide; ++x) {
            // A ramp across, a checker, and a sine: means 0.5 - 1/128, 0.25 and about 0.
            Color c(float(x) / kSide, ((x + y) % 2) * 0.5f,
                    0.5f + 0.4f * std::sin(0.3f * float(x * y)));
            image.at(x, y) = c;
            for (int i = 0; i < 3; ++i) sum[i] += c[i];
        }
    }
    const std::string path = freshOutputPath("mean.exr");  // float: averages stay exact
    writeImage(path, image, WriteOptions{});
    Scene scene = sceneWith({{path, "mean", TextureColorSpace::Linear}});
    auto lookup = open(scene, TextureFilter::Trilinear);
    TextureBinding binding;
    std::array<float, 3> mean =
        read(*lookup, binding, {0.4f, 0.7f, 2.0f, 0.0f, 0.0f, 2.0f});
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean[c], sum[c] / (kSide * kSide), 1e-4);
    EXPECT_NEAR(mean[0], 0.5 - 0.5 / kSide, 1e-4);
    EXPECT_NEAR(mean[1], 0.25, 1e-4);
    // The same point with no footprint reads near its texel, far from the mean.
    std::array<float, 3> texel = read(*lookup, binding, {0.4f, 0.7f});
    EXPECT_NEAR(texel[0], 0.4f, 1.0f / kSide);
}

// The message names the image's `where` and its path.
void expectSceneError(const Scene& scene, const std::string& where,
                      const std::string& path) {
    try {
        open(scene, TextureFilter::Trilinear);
        ADD_FAILURE() << "no error for " << path;
    } catch (const SceneError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(where), std::string::npos) << message;
        EXPECT_NE(message.find(path), std::string::npos) << message;
        // One line, naming the path once (not again under the cache's name for it).
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        EXPECT_EQ(message.find(path, message.find(path) + 1), std::string::npos)
            << message;
    }
}

TEST(TextureLookup, AMissingImageIsASceneErrorNamingWhereAndPath) {
    const std::string path = outputPath("no-such-texture.png");
    expectSceneError(sceneWith({{path, "room.json: materials.floor.diffuse"}}),
                     "room.json: materials.floor.diffuse", path);
}

TEST(TextureLookup, ACorruptImageIsASceneErrorNamingWhereAndPath) {
    std::mt19937 random(31);
    for (const char* name : {"corrupt.png", "corrupt.jpg", "corrupt.exr", "corrupt"}) {
        const std::string path = freshOutputPath(name);
        std::ofstream file(path, std::ios::binary);
        for (int i = 0; i < 64; ++i) file.put(char(random()));
        file.close();
        // After a good image, so that the failing one is named, not the first.
        const std::string good = writeTexels("good.png");
        expectSceneError(
            sceneWith({{good, "chair.mtl:3: map_Kd"}, {path, "chair.mtl:12: map_Kd"}}),
            "chair.mtl:12: map_Kd", path);
    }
    // A PNG cut short: in its header, and in its pixels (the header whole).
    Image noise(64, 64);
    std::uniform_real_distribution<float> value(0.0f, 1.0f);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            noise.at(x, y) = Color(value(random), value(random), value(random));
    const std::string whole = freshOutputPath("whole.png");
    writeImage(whole, noise, WriteOptions{});
    std::ifstream file(whole, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(file)),
                      std::istreambuf_iterator<char>());
    for (double kept : {0.02, 0.8}) {
        const std::string path = freshOutputPath("truncated.png");
        std::ofstream(path, std::ios::binary)
            << bytes.substr(0, size_t(bytes.size() * kept));
        expectSceneError(sceneWith({{path, "model.glb: images[3]"}}),
                         "model.glb: images[3]", path);
    }
    // The whole one reads.
    EXPECT_TRUE(open(sceneWith({{whole, "whole"}}), TextureFilter::Trilinear));
}

// The bytes come from SceneFiles, as an MPI rank gets them: a path on no disk.
TEST(TextureLookup, ReadsTheImagesBytesFromSceneFiles) {
    std::ifstream file(writeTexels("memory.png"), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(file)),
                      std::istreambuf_iterator<char>());
    // No extension either: the reader is chosen by the bytes.
    const std::string path = "/nowhere/on/disk/texels";
    SceneFiles files(std::map<std::string, std::string>{{path, bytes}});
    Scene scene = sceneWith({{path, "given", TextureColorSpace::Linear}});
    auto lookup = openTextures(scene, files, TextureOptions{TextureFilter::Closest, 16});
    std::array<float, 3> v = read(*lookup, TextureBinding{}, centre(2, 1));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(v[c], code(2, 1, c) / 255.0f, 1e-6f);
}

TEST(TextureLookup, NoTexturesNoLookup) {
    // Nothing is read or loaded: even a plugin path that does not exist is not tried.
    setenv(kTexturePluginVariable, "/nowhere/libillum_textures.so", 1);
    EXPECT_EQ(openTextures(Scene{}, SceneFiles(), TextureOptions{}), nullptr);
    unsetenv(kTexturePluginVariable);
}

TEST(TextureLookup, APluginThatCannotBeLoadedIsOneClearError) {
    const std::string image = writeTexels("plugin.png");
    setenv(kTexturePluginVariable, "/nowhere/libillum_textures.so", 1);
    try {
        open(sceneWith({{image, "room.json: materials.floor.diffuse"}, {image, "b"}}),
             TextureFilter::Closest);
        ADD_FAILURE() << "no error";
    } catch (const SceneError& e) {
        ADD_FAILURE() << "a scene error: " << e.what();
    } catch (const Error& e) {
        const std::string text = e.what();
        EXPECT_NE(text.find("this scene uses textures (2 images, first: room.json: "
                            "materials.floor.diffuse), but illum cannot load its texture "
                            "plugin libillum_textures.so"),
                  std::string::npos)
            << text;
        EXPECT_NE(text.find("/nowhere/libillum_textures.so"), std::string::npos) << text;
    }
    unsetenv(kTexturePluginVariable);
}

// A packet's lookups of held images are the same bits under every instruction set (the
// AVX-512 reads, texel_grid_wide.h, against the scalar ones), at every filter and wrap.
TEST(TextureLookup, Lookup16IsTheSameBitsUnderEveryInstructionSet) {
    const std::string path = freshOutputPath("packet-isa.png");
    Image image(32, 16);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 32; ++x)
            image.at(x, y) = Color(float(x) / 32, float(y) / 16, float((x * y) % 7) / 7);
    writeImage(path, image, WriteOptions{});
    Scene scene = sceneWith({{path, "packet", TextureColorSpace::Srgb}});
    testing::ActiveIsa restore;
    for (TextureFilter filter :
         {TextureFilter::Closest, TextureFilter::Bilinear, TextureFilter::Trilinear}) {
        auto lookup = open(scene, filter);
        for (TextureWrap wrap : {TextureWrap::Repeat, TextureWrap::Clamp,
                                 TextureWrap::Mirror, TextureWrap::Black}) {
            TextureBinding binding;
            binding.wrapS = binding.wrapT = wrap;
            std::mt19937 random(17);
            std::uniform_real_distribution<float> coordinate(-1.5f, 2.5f),
                derivative(-0.1f, 0.1f);
            for (int round = 0; round < 50; ++round) {
                QueryLanes queries;
                for (int lane = 0; lane < 16; ++lane)
                    queries.set(lane, {coordinate(random), coordinate(random),
                                       derivative(random), derivative(random),
                                       derivative(random), derivative(random)});
                std::optional<std::array<float, 48>> first;
                for (Isa isa : testing::supportedIsas()) {
                    setIsa(isa);
                    std::array<float, 48> values{};
                    lookup->lookup16(binding, queries, 0xffff, 3, values.data());
                    if (!first) {
                        first = values;
                        continue;
                    }
                    for (int i = 0; i < 48; ++i)
                        ASSERT_EQ(std::memcmp(&values[i], &(*first)[i], sizeof(float)), 0)
                            << name(isa) << " value " << i << ": " << values[i] << " "
                            << (*first)[i];
                }
            }
        }
    }
}

// A packet's lookups are its lanes' single lookups, inactive lanes untouched.
TEST(TextureLookup, Lookup16IsSixteenSingleLookups) {
    const std::string path = freshOutputPath("packet.png");
    Image image(16, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x)
            image.at(x, y) = Color(float(x) / 16, float(y) / 8, float((x * y) % 5) / 5);
    writeImage(path, image, WriteOptions{});
    Scene scene = sceneWith({{path, "packet", TextureColorSpace::Srgb}});
    std::mt19937 random(16);
    std::uniform_real_distribution<float> coordinate(-1.5f, 2.5f),
        derivative(-0.2f, 0.2f);
    for (TextureFilter filter : {TextureFilter::Closest, TextureFilter::Bilinear,
                                 TextureFilter::Trilinear, TextureFilter::Anisotropic}) {
        auto lookup = open(scene, filter);
        for (TextureWrap wrap : {TextureWrap::Repeat, TextureWrap::Clamp,
                                 TextureWrap::Mirror, TextureWrap::Black}) {
            TextureBinding binding;
            binding.wrapS = wrap;
            binding.wrapT = wrap == TextureWrap::Black ? TextureWrap::Repeat : wrap;
            QueryLanes queries;
            for (int lane = 0; lane < 16; ++lane)
                queries.set(lane,
                            {coordinate(random), coordinate(random), derivative(random),
                             derivative(random), derivative(random), derivative(random)});
            const uint16_t active = 0xb7ed;
            float packet[3 * 16];
            std::fill(std::begin(packet), std::end(packet), -7.0f);
            lookup->lookup16(binding, queries, active, 3, packet);
            for (int lane = 0; lane < 16; ++lane) {
                std::array<float, 3> single = read(*lookup, binding, queries.at(lane));
                for (int c = 0; c < 3; ++c) {
                    if (active >> lane & 1)
                        EXPECT_NEAR(packet[c * 16 + lane], single[c], 1e-6f)
                            << "lane " << lane << " channel " << c;
                    else
                        EXPECT_EQ(packet[c * 16 + lane], -7.0f)
                            << "inactive lane " << lane;
                }
            }
        }
    }
}

// Closest, bilinear and trilinear read an image held whole (TexelPyramid) while the
// images fit render.textureCacheMB, and through OpenImageIO's cache when they do not:
// the same values either way, for every wrap, at points inside and outside the unit
// square, and for trilinear at footprints from under a texel to past the image.
TEST(TextureLookup, HeldImagesReadAsTheCacheReadsThem) {
    constexpr int kImageWidth = 400, kImageHeight = 300;  // 1.4 MB as floats: past 1 MB
    const std::string path = freshOutputPath("held.png");
    Image image(kImageWidth, kImageHeight);
    std::mt19937 random(31);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int y = 0; y < kImageHeight; ++y)
        for (int x = 0; x < kImageWidth; ++x)
            image.at(x, y) = Color(unit(random), unit(random), unit(random));
    writeImage(path, image, WriteOptions{});
    Scene scene = sceneWith({{path, "held", TextureColorSpace::Srgb}});
    std::uniform_real_distribution<float> coordinate(-1.5f, 2.5f), exponent(-12.0f, 1.0f);
    auto derivative = [&] {  // 2^-12 to 2 in size, either sign
        float size = std::exp2(exponent(random));
        return unit(random) < 0.5f ? -size : size;
    };
    for (TextureFilter filter :
         {TextureFilter::Closest, TextureFilter::Bilinear, TextureFilter::Trilinear}) {
        auto held = openTextures(scene, SceneFiles(), TextureOptions{filter, 64});
        auto cached = openTextures(scene, SceneFiles(), TextureOptions{filter, 1});
        for (TextureWrap wrap : {TextureWrap::Repeat, TextureWrap::Clamp,
                                 TextureWrap::Mirror, TextureWrap::Black}) {
            TextureBinding binding;
            binding.wrapS = binding.wrapT = wrap;
            for (int i = 0; i < 2000; ++i) {
                TextureQuery q{coordinate(random), coordinate(random)};
                if (filter == TextureFilter::Trilinear && i % 4 != 0)
                    q = {q.s,          q.t,          derivative(),
                         derivative(), derivative(), derivative()};
                std::array<float, 3> a = read(*held, binding, q),
                                     b = read(*cached, binding, q);
                for (int c = 0; c < 3; ++c)
                    ASSERT_NEAR(a[c], b[c], 2e-6f)
                        << "filter " << int(filter) << " wrap " << int(wrap) << " at "
                        << q.s << "," << q.t << " derivatives " << q.dsdx << "," << q.dtdx
                        << "," << q.dsdy << "," << q.dtdy << " channel " << c;
            }
            // A channel past the image's three reads 1, as the cache's fill.
            binding.channel = 3;
            float alpha = 0.0f;
            held->lookup(binding, {0.3f, 0.6f}, 1, &alpha);
            EXPECT_EQ(alpha, 1.0f);
        }
    }
}

// A single channel from binding.channel on.
TEST_F(TexelsTest, OneChannelFromTheBindingsChannel) {
    TextureBinding binding;
    binding.channel = 2;
    float v = -1.0f;
    lookup_->lookup(binding, centre(3, 1), 1, &v);
    EXPECT_NEAR(v, code(3, 1, 2) / 255.0f, 1e-6f);
    // An RGB image's missing alpha reads opaque.
    binding.channel = 3;
    lookup_->lookup(binding, centre(3, 1), 1, &v);
    EXPECT_EQ(v, 1.0f);
}

// A binding's own filter (a glTF sampler's NEAREST magFilter) wins over the render's:
// Closest reads the texel under (s, t) itself under every render filter, the images held
// or in the cache alone; without one, bilinear there blends neighbours. A binding's own
// trilinear, under a render filter that holds only the finest level, reads as the
// trilinear render does.
TEST(TextureLookup, ABindingsOwnFilterWinsOverTheRenders) {
    const std::string path = writeTexels("own_filter.png");
    Scene scene = sceneWith({{path, "own filter", TextureColorSpace::Linear}});
    TextureBinding own;
    own.filter = TextureFilter::Closest;
    const TextureQuery offCentre{(1 + 0.8f) / kWidth, 1.0f - (0 + 0.3f) / kHeight};
    for (TextureFilter filter : {TextureFilter::Closest, TextureFilter::Bilinear,
                                 TextureFilter::Trilinear, TextureFilter::Anisotropic}) {
        for (int megabytes : {16, 0}) {  // held, and (0) through the cache alone
            auto lookup =
                openTextures(scene, SceneFiles(), TextureOptions{filter, megabytes});
            ASSERT_TRUE(lookup);
            std::array<float, 3> v = read(*lookup, own, offCentre);
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(v[c], code(1, 0, c) / 255.0f, 1e-6f)
                    << "filter " << int(filter) << ", " << megabytes << " MB";
            if (filter != TextureFilter::Bilinear) continue;
            std::array<float, 3> blended = read(*lookup, TextureBinding{}, offCentre);
            EXPECT_GT(std::abs(blended[0] - v[0]), 1e-3f);
        }
    }
    TextureBinding trilinear;
    trilinear.filter = TextureFilter::Trilinear;
    const TextureQuery wide{0.4f, 0.6f, 0.3f, 0.0f, 0.0f, 0.3f};
    std::array<float, 3> expected =
        read(*open(scene, TextureFilter::Trilinear), TextureBinding{}, wide);
    std::array<float, 3> got =
        read(*open(scene, TextureFilter::Closest), trilinear, wide);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 1e-6f);
    std::array<float, 3> closest =
        read(*open(scene, TextureFilter::Closest), TextureBinding{}, wide);
    EXPECT_GT(std::abs(closest[0] - expected[0]), 1e-3f);
}

// Every render thread looks up at once: the same values as one thread's.
TEST(TextureLookup, ThreadsReadWhatOneThreadReads) {
    Image image(32, 32);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x)
            image.at(x, y) = Color(float(x ^ y) / 32, 0.5f, 0.25f);
    const std::string path = freshOutputPath("threads.png");
    writeImage(path, image, WriteOptions{});
    auto lookup = open(sceneWith({{path, "threads"}}), TextureFilter::Trilinear);
    constexpr int kThreads = 4, kLookups = 2000;
    auto query = [](int i) {
        float f = float(i);
        return TextureQuery{0.37f * f, 0.11f * f, 0.001f * (i % 17),
                            0.0f,      0.0f,      0.002f * (i % 5)};
    };
    std::vector<float> serial(kLookups), parallel(kThreads * kLookups);
    for (int i = 0; i < kLookups; ++i)
        lookup->lookup(TextureBinding{}, query(i), 1, &serial[size_t(i)]);
    std::vector<std::thread> threads;
    for (int k = 0; k < kThreads; ++k)
        threads.emplace_back([&, k] {
            for (int i = 0; i < kLookups; ++i)
                lookup->lookup(TextureBinding{}, query(i), 1,
                               &parallel[size_t(k * kLookups + i)]);
        });
    for (std::thread& thread : threads) thread.join();
    for (int k = 0; k < kThreads; ++k)
        for (int i = 0; i < kLookups; ++i)
            ASSERT_EQ(parallel[size_t(k * kLookups + i)], serial[size_t(i)])
                << k << " " << i;
}

}  // namespace
}  // namespace illum
