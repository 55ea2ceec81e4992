// MIP selection at a distance (issue 31, item 8), through the texture plugin: a plane of
// known texels seen at several distances, rendered at 1 spp with trilinear filtering,
// against a supersampled reference read with closest filtering (each pixel the box
// average of the texels its stratified samples hit). The texture has detail at two
// scales: a one-texel checker, which every pixel here is too large to resolve (the
// reference averages it away, closest at 1 spp aliases it), on coarse blocks that every
// pixel resolves (a level too coarse blurs them away). Only a level chosen by the
// footprint is close to the reference at every distance.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/image/image_io.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene.h"
#include "engine/scene/scene_files.h"
#include "engine/texture/texture_lookup.h"
#include "tests/test_support.h"

namespace illum {
namespace {

constexpr int kTexels = 256;      // the image's side
constexpr int kBlock = 16;        // the coarse blocks' side, in texels
constexpr float kBright = 0.55f;  // the bright blocks' mean; the dark ones' is kDark
constexpr float kDark = 0.2f;
constexpr float kFine = 0.15f;  // the one-texel checker's +- around each block's mean

constexpr int kSide = 48;  // the rendered image's side, in pixels
constexpr float kFov = 60.0f;
constexpr float kRepeat = 2.0f;      // world units the image covers, repeating
constexpr float kHalfSize = 40.0f;   // the plane's half side: it fills the view
constexpr int kReferenceSpp = 64;    // 8 x 8 stratified samples per pixel
constexpr double kTolerance = 0.03;  // trilinear's largest RMSE (see the test)

float texel(int x, int y) {
    bool bright = (x / kBlock + y / kBlock) % 2 == 0;
    float fine = (x + y) % 2 == 0 ? kFine : -kFine;
    return (bright ? kBright : kDark) + fine;
}

// The texels as an sRGB PNG (illum's writer encodes linear values; the plugin decodes),
// a file of each test's own: ctest runs them in processes side by side.
std::string writeTexture(const std::string& name) {
    Image image(kTexels, kTexels);
    for (int y = 0; y < kTexels; ++y)
        for (int x = 0; x < kTexels; ++x) image.at(x, y) = Color(texel(x, y));
    std::string path = testing::freshOutputPath(name);
    writeImage(path, image, WriteOptions{});
    return path;
}

// A pixel's side on the plane seen head-on from `distance`, in texels.
float texelsPerPixel(float distance) {
    float pixel = 2.0f * distance * std::tan(radians(kFov) / 2.0f) / kSide;
    return pixel * kTexels / kRepeat;
}

// The plane z = 0, the image repeating every kRepeat units, seen head-on from
// `distance`: its emission, unlit, is the texture.
Scene planeAt(const std::string& texture, float distance, int spp) {
    Scene scene;
    scene.camera = CameraSettings{Vec3(0.1f, 0.2f, distance),
                                  Vec3(0.1f, 0.2f, 0.0f),
                                  Vec3(0, 1, 0),
                                  kFov,
                                  kSide,
                                  kSide};
    scene.settings.samplesPerPixel = spp;
    Material m;
    m.ambient = m.diffuse = m.specular = Color(0.0f);
    m.textures = 0;
    scene.materials = {m};
    MaterialTextures textures;
    textures.emission = TextureBinding{};
    scene.materialTextures = {textures};
    scene.textures = {
        TextureImage{texture, "mip_selection_test: emission", TextureColorSpace::Srgb}};
    TriangleMesh plane;
    plane.name = "plane";
    const float h = kHalfSize, uv = 2.0f * kHalfSize / kRepeat;
    plane.positions = {Vec3(-h, -h, 0), Vec3(h, -h, 0), Vec3(h, h, 0), Vec3(-h, h, 0)};
    plane.normals.assign(4, Vec3(0, 0, 1));
    plane.triangles = {glm::uvec3(0, 1, 2), glm::uvec3(0, 2, 3)};
    plane.materialIds = {0, 0};
    plane.uvSets = {{Vec2(0, 0), Vec2(uv, 0), Vec2(uv, uv), Vec2(0, uv)}};
    scene.meshes = {plane};
    return scene;
}

// The plugin's lookups with every footprint scaled by `scale`: a level chosen
// log2(scale) too coarse (or, below 1, too fine), which the tolerances must reject.
class ScaledFootprint final : public TextureLookup {
  public:
    ScaledFootprint(const TextureLookup& inner, float scale)
        : inner_(inner), scale_(scale) {}
    void lookup(const TextureBinding& binding, const TextureQuery& q, int channels,
                float* values) const override {
        inner_.lookup(binding, scaled(q), channels, values);
    }
    void lookup16(const TextureBinding& binding, const QueryLanes& queries,
                  uint16_t active, int channels, float* values) const override {
        QueryLanes copies;
        for (int lane = 0; lane < 16; ++lane) copies.set(lane, scaled(queries.at(lane)));
        inner_.lookup16(binding, copies, active, channels, values);
    }

  private:
    TextureQuery scaled(TextureQuery q) const {
        q.dsdx *= scale_, q.dtdx *= scale_, q.dsdy *= scale_, q.dtdy *= scale_;
        return q;
    }
    const TextureLookup& inner_;
    float scale_;
};

Image render(const Scene& scene, TextureFilter filter, float footprintScale = 1.0f) {
    auto lookup = openTextures(scene, SceneFiles(), TextureOptions{filter});
    EXPECT_TRUE(lookup);
    ScaledFootprint scaled(*lookup, footprintScale);
    RenderOptions options;
    options.textures = &scaled;
    return renderRaycast(scene, options).image;
}

// The RMSE of the first channel (the texture is grey) between two images.
double rmse(const Image& a, const Image& b) {
    double sum = 0.0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            double d = double(a.at(x, y).r) - double(b.at(x, y).r);
            sum += d * d;
        }
    return std::sqrt(sum / double(a.width() * a.height()));
}

// Every pixel the image's mean: what a level too coarse to keep the blocks gives.
Image flat(const Image& image) {
    double sum = 0.0;
    for (const Color& c : image.pixels()) sum += double(c.r);
    float mean = float(sum / double(image.pixels().size()));
    return Image(image.width(), image.height(), Color(mean));
}

class MipSelection : public ::testing::TestWithParam<float> {};

// Tolerances: the blocks' contrast is kBright - kDark = 0.35, and the flat image is 0.1
// to 0.16 from the reference in RMSE (less as the blocks shrink to 2 pixels). Trilinear's
// filter is not the pixel's box (OpenImageIO blends two levels' bilinear taps, each a
// little wider or narrower than the footprint), which shows along the blocks' edges:
// allowed kTolerance = 0.03, and a quarter of the flat image's error. A level two off
// either way must not pass: footprints a quarter (the fine checker's beats left in) or
// four times (the blocks' edges washed out) the true one exceed kTolerance. Closest at 1
// spp reads one texel of the fine checker, +-kFine off its block's mean: an RMSE near
// kFine, at least three times trilinear's.
TEST_P(MipSelection, TrilinearAtOneSampleIsCloseToTheSupersampledReference) {
    const float texels = GetParam();  // the footprint, in texels of the finest level
    const float distance = texels / texelsPerPixel(1.0f);
    const std::string texture =
        writeTexture("mip_selection_" + std::to_string(int(texels)) + ".png");
    Image reference =
        render(planeAt(texture, distance, kReferenceSpp), TextureFilter::Closest);
    Image trilinear = render(planeAt(texture, distance, 1), TextureFilter::Trilinear);
    Image closest = render(planeAt(texture, distance, 1), TextureFilter::Closest);
    ASSERT_TRUE(testing::allFinite(trilinear));

    double trilinearError = rmse(trilinear, reference);
    double closestError = rmse(closest, reference);
    double flatError = rmse(flat(reference), reference);
    EXPECT_LT(trilinearError, kTolerance) << texels << " texels per pixel";
    EXPECT_LT(trilinearError, flatError / 4.0) << "the blocks blurred away";
    EXPECT_GT(closestError, 3.0 * trilinearError) << "closest does not alias";
    EXPECT_GT(closestError, kFine / 2.0);
    for (float scale : {0.25f, 4.0f})
        EXPECT_GT(
            rmse(render(planeAt(texture, distance, 1), TextureFilter::Trilinear, scale),
                 reference),
            kTolerance)
            << "footprints " << scale << " x theirs pass too";
}

// More samples per pixel, finer footprints: each sample filters its own cell of the
// pixel's grid. At 4 texels per pixel and 64 spp (8 x 8) a cell is half a texel, finer
// than the finest level, so trilinear reads level 0 alone, as bilinear does: the same
// image. Were each sample to filter the whole pixel (4 texels, level 2), the two would
// differ by about the 1-spp error.
TEST(MipSelection, SupersampledFootprintsAreTheSamplesCells) {
    const float distance = 4.0f / texelsPerPixel(1.0f);
    const std::string texture = writeTexture("mip_selection_supersampled.png");
    Scene scene = planeAt(texture, distance, kReferenceSpp);
    Image trilinear = render(scene, TextureFilter::Trilinear);
    Image bilinear = render(scene, TextureFilter::Bilinear);
    float largest = 0.0f;
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x)
            largest =
                std::max(largest, std::abs(trilinear.at(x, y).r - bilinear.at(x, y).r));
    EXPECT_LT(largest, 1e-4f);
}

// From the footprint of 2 texels (level 1) to 8 (level 3), where a block is 2 pixels.
INSTANTIATE_TEST_SUITE_P(Distances, MipSelection, ::testing::Values(2.0f, 4.0f, 8.0f));

}  // namespace
}  // namespace illum
