// Textured terms at the surface points of both renderers (issue 31): texture coordinates
// at hits, their footprints, and the terms factor x texel, with test lookups of known
// values standing in for the texture plugin (TextureLookup is the renderers' only view
// of it). A head-on quad under a known camera gives every pixel's (s, t) and footprint in
// closed form.

#include <gtest/gtest.h>

#include <cmath>

#include "engine/raster/render_raster.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/gltf_mapping.h"
#include "engine/scene/mesh.h"
#include "engine/texture/surface_terms.h"

namespace illum {
namespace {

// What a lookup returns: the query itself, or a grid of known texels.
// (Invariants: |d(s,t)/dx|^2, |d(s,t)/dy|^2 and the Jacobian's determinant, whatever
// axes the footprint has.)
enum class Probe { Coordinates, Footprint, Invariants, Texels, NormalMap, Height };

constexpr int kTexels = 4;  // kTexels x kTexels grid, texel (i, j) from the bottom left

Color texelColor(int i, int j) {
    return Color(0.1f + 0.2f * float(i), 0.1f + 0.2f * float(j), 0.5f);
}

// A plane bumped along s, of height h(s) = -(0.8 / 2 pi) cos(2 pi s) in texture units:
// its normal leans along +s by the slope h'(s) = 0.8 sin(2 pi s), which the map stores.
float bumpSlope(float s) { return 0.8f * std::sin(2.0f * kPi * s); }

class TestLookup final : public TextureLookup {
  public:
    explicit TestLookup(Probe probe) : probe_(probe) {}
    void lookup(const TextureBinding&, const TextureQuery& q, int channels,
                float* values) const override {
        float rgb[3];
        switch (probe_) {
            case Probe::Coordinates:
                rgb[0] = q.s, rgb[1] = q.t, rgb[2] = 0.0f;
                break;
            case Probe::Footprint:
                rgb[0] = q.dsdx, rgb[1] = q.dtdy,
                rgb[2] = std::abs(q.dtdx) + std::abs(q.dsdy);
                break;
            case Probe::Invariants:
                rgb[0] = q.dsdx * q.dsdx + q.dtdx * q.dtdx;
                rgb[1] = q.dsdy * q.dsdy + q.dtdy * q.dtdy;
                rgb[2] = q.dsdx * q.dtdy - q.dtdx * q.dsdy;
                break;
            case Probe::NormalMap:  // tangent-space n = (bump(s), 0, 1), stored as (n +
                                    // 1) / 2
                rgb[0] = (bumpSlope(q.s) + 1.0f) / 2.0f, rgb[1] = 0.5f, rgb[2] = 1.0f;
                break;
            case Probe::Height:  // a height map h(s) = 0.1 cos(2 pi s)
                rgb[0] = rgb[1] = rgb[2] = 0.1f * std::cos(2.0f * kPi * q.s);
                break;
            case Probe::Texels: {  // the nearest texel, repeating
                auto cell = [](float x) {
                    int k = int(std::floor(x * kTexels)) % kTexels;
                    return k < 0 ? k + kTexels : k;
                };
                Color c = texelColor(cell(q.s), cell(q.t));
                rgb[0] = c.r, rgb[1] = c.g, rgb[2] = c.b;
                break;
            }
        }
        for (int k = 0; k < channels; ++k) values[k] = rgb[k < 3 ? k : 2];
    }

  private:
    Probe probe_;
};

constexpr float kDistance = 3.0f;
constexpr int kSide = 64;
constexpr float kFov = 60.0f;

// The square x, y in [-1, 1] at z = 0, (u, v) = ((x + 1) / 2, (y + 1) / 2), seen
// head-on from (0, 0, kDistance): its emission, unlit, is the bound texture.
Scene texturedQuad(ShadingMode shading) {
    Scene scene;
    scene.camera = CameraSettings{
        Vec3(0, 0, kDistance), Vec3(0.0f), Vec3(0, 1, 0), kFov, kSide, kSide};
    scene.settings.shading = shading;
    scene.background = Color(-1.0f);
    Material m;
    m.ambient = m.diffuse = m.specular = Color(0.0f);
    m.textures = 0;
    scene.materials = {m};
    MaterialTextures textures;
    textures.emission = TextureBinding{};
    scene.materialTextures = {textures};
    scene.textures = {TextureImage{"test", "test", TextureColorSpace::Linear}};
    TriangleMesh quad;
    quad.name = "quad";
    quad.positions = {Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(1, 1, 0), Vec3(-1, 1, 0)};
    quad.normals.assign(4, Vec3(0, 0, 1));
    quad.triangles = {glm::uvec3(0, 1, 2), glm::uvec3(0, 2, 3)};
    quad.materialIds = {0, 0};
    quad.uvSets = {{Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}};
    scene.meshes = {quad};
    return scene;
}

// Where pixel (x, y)'s centre ray meets z = 0: the quad's (u, v) there.
float halfHeight() { return kDistance * std::tan(radians(kFov) / 2.0f); }
Vec2 uvAtPixel(int x, int y) {
    float px = halfHeight() * (2.0f * (float(x) + 0.5f) / kSide - 1.0f);
    float py = halfHeight() * (1.0f - 2.0f * (float(y) + 0.5f) / kSide);
    return Vec2((px + 1.0f) / 2.0f, (py + 1.0f) / 2.0f);
}
// The pixel a point of the plane z = 0 projects into.
glm::ivec2 pixelOf(Vec2 point) {
    return glm::ivec2(int(std::floor((point.x / halfHeight() + 1.0f) / 2.0f * kSide)),
                      int(std::floor((1.0f - point.y / halfHeight()) / 2.0f * kSide)));
}

RenderResult render(const Scene& scene, const TextureLookup& lookup, bool raster,
                    int threads = 0) {
    RenderOptions options;
    options.textures = &lookup;
    options.threads = threads;
    if (raster) return renderRaster(scene, RasterOptions{options});
    return renderRaycast(scene, options);
}

// Pixels whose centre lies on the quad, a margin from its edges.
bool onQuad(Vec2 uv, float margin = 0.01f) {
    return uv.x > margin && uv.x < 1 - margin && uv.y > margin && uv.y < 1 - margin;
}

class TexturedQuad : public ::testing::TestWithParam<std::tuple<bool, ShadingMode>> {};

TEST_P(TexturedQuad, EachPixelReadsTheCoordinatesItsCentreMapsTo) {
    auto [raster, shading] = GetParam();
    Scene scene = texturedQuad(shading);
    TestLookup lookup(Probe::Coordinates);
    RenderResult result = render(scene, lookup, raster);
    int checked = 0;
    for (int y = 0; y < kSide; ++y) {
        for (int x = 0; x < kSide; ++x) {
            Vec2 uv = uvAtPixel(x, y);
            if (!onQuad(uv)) continue;
            Color c = result.image.at(x, y);
            if (shading == ShadingMode::Flat) {  // the seen triangle's centroid
                if (std::abs(uv.x - uv.y) < 0.01f) continue;  // on the diagonal
                bool lower = uv.x > uv.y;                     // triangle (0, 1, 2)
                Vec2 centroid =
                    lower ? Vec2(2.0f / 3, 1.0f / 3) : Vec2(1.0f / 3, 2.0f / 3);
                EXPECT_NEAR(c.r, centroid.x, 1e-5f) << x << "," << y;
                EXPECT_NEAR(c.g, centroid.y, 1e-5f) << x << "," << y;
            } else {  // Gouraud: linear in (s, t), so its vertices' values interpolate
                EXPECT_NEAR(c.r, uv.x, 2e-4f) << x << "," << y;
                EXPECT_NEAR(c.g, uv.y, 2e-4f) << x << "," << y;
            }
            ++checked;
        }
    }
    EXPECT_GT(checked, kSide * kSide / 4);  // the quad covers a third of the image
}

TEST_P(TexturedQuad, EachTexelsColourAppearsAtThePixelItsCentreProjectsTo) {
    auto [raster, shading] = GetParam();
    if (shading == ShadingMode::Flat || shading == ShadingMode::Gouraud) return;
    TestLookup lookup(Probe::Texels);
    RenderResult result = render(texturedQuad(shading), lookup, raster);
    for (int j = 0; j < kTexels; ++j) {
        for (int i = 0; i < kTexels; ++i) {
            Vec2 centre((float(i) + 0.5f) / kTexels, (float(j) + 0.5f) / kTexels);
            glm::ivec2 pixel = pixelOf(2.0f * centre - 1.0f);
            Color c = result.image.at(pixel.x, pixel.y), expected = texelColor(i, j);
            EXPECT_EQ(c, expected) << "texel " << i << "," << j;
        }
    }
}

// A plane seen head-on at distance d moves by the pixel's size 2 d tan(fov / 2) / H per
// pixel, everywhere: (s, t) by that over the quad's size 2, t falling as y grows.
TEST_P(TexturedQuad, FootprintOfAPixelIsThePixelsSizeOverTheQuads) {
    auto [raster, shading] = GetParam();
    if (shading == ShadingMode::Flat || shading == ShadingMode::Gouraud) return;
    TestLookup lookup(Probe::Footprint);
    RenderResult result = render(texturedQuad(shading), lookup, raster);
    float expected = 2.0f * halfHeight() / kSide / 2.0f;
    for (int y = 0; y < kSide; y += 3) {
        for (int x = 0; x < kSide; x += 3) {
            if (!onQuad(uvAtPixel(x, y))) continue;
            Color c = result.image.at(x, y);
            EXPECT_NEAR(c.r, expected, 1e-5f) << x << "," << y;   // ds/dx
            EXPECT_NEAR(c.g, -expected, 1e-5f) << x << "," << y;  // dt/dy
            EXPECT_NEAR(c.b, 0.0f, 1e-5f) << x << "," << y;       // dt/dx, ds/dy
        }
    }
}

// With render.spp 8, a 4 x 2 grid, each sample filters its own cell of the pixel: a
// quarter of the pixel across and half of it down; the pixel averages its samples' equal
// footprints.
TEST_P(TexturedQuad, FootprintOfASampleIsItsCellOfThePixel) {
    auto [raster, shading] = GetParam();
    if (shading == ShadingMode::Flat || shading == ShadingMode::Gouraud) return;
    Scene scene = texturedQuad(shading);
    scene.settings.samplesPerPixel = 8;
    TestLookup lookup(Probe::Footprint);
    RenderResult result = render(scene, lookup, raster);
    float pixel = 2.0f * halfHeight() / kSide / 2.0f;
    for (int y = 0; y < kSide; y += 3) {
        for (int x = 0; x < kSide; x += 3) {
            if (!onQuad(uvAtPixel(x, y), 0.05f)) continue;  // every sample on the quad
            Color c = result.image.at(x, y);
            EXPECT_NEAR(c.r, pixel / 4.0f, 1e-5f) << x << "," << y;   // ds/dx
            EXPECT_NEAR(c.g, -pixel / 2.0f, 1e-5f) << x << "," << y;  // dt/dy
            EXPECT_NEAR(c.b, 0.0f, 1e-5f) << x << "," << y;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(
    BothRenderers, TexturedQuad,
    ::testing::Combine(::testing::Bool(),
                       ::testing::Values(ShadingMode::Flat, ShadingMode::Gouraud,
                                         ShadingMode::FastPhong, ShadingMode::Phong)));

// The project's cross-check: a lit, diffuse-textured quad from both paths.
TEST(TexturedShading, RaycastAndRasterAgreeOnALitTexturedQuad) {
    Scene scene = texturedQuad(ShadingMode::Phong);
    scene.camera.eye = Vec3(0.4f, 0.3f, kDistance);  // at an angle: perspective matters
    Material& m = scene.materials[0];
    m.ambient = Color(0.1f);
    m.specular = Color(0.3f);
    m.shininess = 20.0f;
    MaterialTextures& textures = scene.materialTextures[0];
    textures.emission.reset();
    textures.diffuse = TextureBinding{};
    scene.ambientIntensity = Color(0.2f);
    scene.lights = {PointLight{Color(1.0f), Vec3(1, 2, 3), Attenuation{}}};
    TestLookup lookup(Probe::Texels);
    Image a = render(scene, lookup, false).image, b = render(scene, lookup, true).image;
    int same = 0, covered = 0;
    for (int y = 0; y < kSide; ++y) {
        for (int x = 0; x < kSide; ++x) {
            if (a.at(x, y).r < 0.0f && b.at(x, y).r < 0.0f) continue;
            ++covered;
            Color d = a.at(x, y) - b.at(x, y);
            same += std::abs(d.r) + std::abs(d.g) + std::abs(d.b) < 1e-3f;
        }
    }
    // Pixels on a texel's edge may read either neighbour; nearly all others agree.
    EXPECT_GT(covered, kSide * kSide / 4);
    EXPECT_GT(double(same) / covered, 0.97);
}

TEST(TexturedShading, SameBytesAtAnyThreadCount) {
    for (bool raster : {false, true}) {
        Scene scene = texturedQuad(ShadingMode::Phong);
        TestLookup lookup(Probe::Texels);
        Image one = render(scene, lookup, raster, 1).image;
        Image two = render(scene, lookup, raster, 2).image;
        for (int y = 0; y < kSide; ++y)
            for (int x = 0; x < kSide; ++x) ASSERT_EQ(one.at(x, y), two.at(x, y));
    }
}

// A binding on UV set 1 reads each point's set 1, both ways a packet's lanes get their
// coordinates: lanes on one mesh, and packets across two meshes (a seam off the packets'
// 4-pixel grid), the second without set 1 (its points read (0, 0) there, as a
// SurfaceUv's sets past its mesh's).
TEST(TexturedShading, EachPointReadsItsBindingsUvSetOnEveryMesh) {
    Scene scene = texturedQuad(ShadingMode::Phong);
    scene.materialTextures[0].emission->uvSet = 1;
    constexpr float kSeam = 0.1f;
    // The quad's part x0 <= x <= x1: set 0 its (u, v), set 1 (1 - u, v) if `second`.
    auto part = [](float x0, float x1, bool second) {
        TriangleMesh mesh;
        mesh.name = second ? "left" : "right";
        mesh.positions = {Vec3(x0, -1, 0), Vec3(x1, -1, 0), Vec3(x1, 1, 0),
                          Vec3(x0, 1, 0)};
        mesh.normals.assign(4, Vec3(0, 0, 1));
        mesh.triangles = {glm::uvec3(0, 1, 2), glm::uvec3(0, 2, 3)};
        mesh.materialIds = {0, 0};
        std::vector<Vec2> set0, set1;
        for (const Vec3& p : mesh.positions) {
            const Vec2 uv((p.x + 1.0f) / 2.0f, (p.y + 1.0f) / 2.0f);
            set0.push_back(uv);
            set1.push_back(Vec2(1.0f - uv.x, uv.y));
        }
        mesh.uvSets = {set0};
        if (second) mesh.uvSets.push_back(set1);
        return mesh;
    };
    scene.meshes = {part(-1.0f, kSeam, true), part(kSeam, 1.0f, false)};
    ASSERT_EQ(pixelOf(Vec2(kSeam, 0.0f)).x % 4, 1);  // packets of 4 x 4 straddle it
    TestLookup lookup(Probe::Coordinates);
    Image image = render(scene, lookup, false).image;
    int left = 0, right = 0;
    for (int y = 0; y < kSide; ++y) {
        for (int x = 0; x < kSide; ++x) {
            const Vec2 uv = uvAtPixel(x, y);
            const float across = 2.0f * uv.x - 1.0f;
            if (!onQuad(uv) || std::abs(across - kSeam) < 0.02f) continue;
            const Color c = image.at(x, y);
            if (across < kSeam) {
                EXPECT_NEAR(c.r, 1.0f - uv.x, 2e-4f) << x << "," << y;
                EXPECT_NEAR(c.g, uv.y, 2e-4f) << x << "," << y;
                ++left;
            } else {
                EXPECT_EQ(c.r, 0.0f) << x << "," << y;
                EXPECT_EQ(c.g, 0.0f) << x << "," << y;
                ++right;
            }
        }
    }
    EXPECT_GT(left, kSide * kSide / 8);
    EXPECT_GT(right, kSide * kSide / 16);
}

// Without a lookup a textured scene renders its constants (the emission 0 here): the
// same image as with no texture at all.
TEST(TexturedShading, NoLookupRendersTheConstants) {
    Scene scene = texturedQuad(ShadingMode::Phong);
    Scene plain = scene;
    plain.materials[0].textures = Material::kNoTextures;
    Image a = renderRaycast(scene).image, b = renderRaycast(plain).image;
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) ASSERT_EQ(a.at(x, y), b.at(x, y));
}

// The cone rule: a ray straight on through a clear thin sheet keeps the pixel's spread
// angle 2 tan(fov / 2) / H, and its footprint on the quad is that angle times the whole
// path's length, kDistance at the image's centre: there the same footprint as the quad
// seen directly, up to the footprint's axes (the cone is isotropic).
TEST(TexturedShading, SecondaryRaysFootprintGrowsWithThePathsLength) {
    Scene scene = texturedQuad(ShadingMode::Phong);
    Material sheet;
    sheet.ambient = sheet.diffuse = Color(0.0f);
    sheet.transparency = 1.0f;
    sheet.thin = true;
    scene.materials.push_back(sheet);
    TriangleMesh front;
    front.name = "sheet";
    front.positions = {Vec3(-3, -3, 1), Vec3(3, -3, 1), Vec3(3, 3, 1), Vec3(-3, 3, 1)};
    front.normals.assign(4, Vec3(0, 0, 1));
    front.triangles = {glm::uvec3(0, 1, 2), glm::uvec3(0, 2, 3)};
    front.materialIds = {1, 1};
    scene.meshes.push_back(front);
    TestLookup lookup(Probe::Invariants);
    float footprint = halfHeight() / kSide;  // pixel size over the quad's size
    float expected = footprint * footprint;
    Color direct = render(texturedQuad(ShadingMode::Phong), lookup, false)
                       .image.at(kSide / 2, kSide / 2);
    EXPECT_NEAR(direct.r, expected, 1e-4f * expected);
    EXPECT_NEAR(direct.g, expected, 1e-4f * expected);
    EXPECT_NEAR(direct.b, -expected, 1e-4f * expected);  // t up, y down
    Color through = render(scene, lookup, false).image.at(kSide / 2, kSide / 2);
    EXPECT_NEAR(through.r, expected, 1e-3f * expected);
    EXPECT_NEAR(through.g, expected, 1e-3f * expected);
    EXPECT_NEAR(std::abs(through.b), expected, 1e-3f * expected);
    // At 4 spp each sample's cone is a quarter of the pixel's (the angle over 2): every
    // invariant a quarter.
    scene.settings.samplesPerPixel = 4;
    Color sampled = render(scene, lookup, false).image.at(kSide / 2, kSide / 2);
    EXPECT_NEAR(sampled.r, expected / 4, 2e-3f * expected);
    EXPECT_NEAR(sampled.g, expected / 4, 2e-3f * expected);
    EXPECT_NEAR(std::abs(sampled.b), expected / 4, 2e-3f * expected);
}

// One place for the terms: factor x texel at uvTransform (u, v, 1), derivatives by the
// transform's linear part; glTF's model through gltf_mapping.h.
class ConstantLookup final : public TextureLookup {
  public:
    void lookup(const TextureBinding&, const TextureQuery&, int channels,
                float* values) const override {
        const float texel[4] = {0.5f, 0.25f, 0.8f, 1.0f};
        for (int k = 0; k < channels; ++k) values[k] = texel[k];
    }
};

TEST(TexturedShading, QueryAppliesTheUvTransform) {
    TextureBinding binding;
    binding.uvTransform = Mat3(Vec3(2, 0, 0), Vec3(0, 3, 0), Vec3(0.25f, 0.5f, 1));
    SurfaceUv uv;
    uv.uv[0] = Vec2(0.1f, 0.2f);
    uv.perPixelX[0] = Vec2(0.01f, 0.0f);
    uv.perPixelY[0] = Vec2(0.0f, -0.02f);
    TextureQuery q = textureQuery(binding, uv);
    EXPECT_NEAR(q.s, 2 * 0.1f + 0.25f, 1e-6f);
    EXPECT_NEAR(q.t, 3 * 0.2f + 0.5f, 1e-6f);
    EXPECT_NEAR(q.dsdx, 0.02f, 1e-7f);
    EXPECT_NEAR(q.dtdy, -0.06f, 1e-7f);
    EXPECT_EQ(q.dtdx, 0.0f);
    EXPECT_EQ(q.dsdy, 0.0f);
}

TEST(TexturedShading, TermsAreFactorTimesTexel) {
    Material m;
    m.shininess = 7.0f;
    MaterialTextures textures;
    TextureBinding binding;
    binding.factor = Color(2.0f, 1.0f, 0.5f);
    textures.diffuse = binding;
    textures.emission = binding;
    textures.shininess = binding;
    ConstantLookup lookup;
    SurfaceTerms terms = texturedTerms(m, textures, lookup, SurfaceUv{});
    EXPECT_EQ(terms.diffuse, Color(1.0f, 0.25f, 0.4f));
    EXPECT_EQ(terms.emission, Color(1.0f, 0.25f, 0.4f));
    EXPECT_EQ(terms.ambient, m.ambient);  // unbound: the constant
    EXPECT_EQ(terms.shininess, 1.0f);     // 2 x 0.5, n_s >= 1
}

// A lookup whose texel is its image and channel, counting the calls.
class CountingLookup final : public TextureLookup {
  public:
    void lookup(const TextureBinding& binding, const TextureQuery&, int channels,
                float* values) const override {
        ++calls;
        for (int k = 0; k < channels; ++k)
            values[k] = texel(binding.image, binding.channel + k);
    }
    static float texel(uint32_t image, int channel) {
        return 0.1f * float(image + 1) + 0.01f * float(channel);
    }
    mutable int calls = 0;
};

// Terms that read the same texels (MTL's map_Ka and map_Kd of one file) share one read,
// each with its own factor; another image, channel or transform is a read of its own.
TEST(TexturedShading, TermsOfOneImageShareItsRead) {
    Material m;
    MaterialTextures textures;
    TextureBinding shared;
    textures.diffuse = shared;
    shared.factor = Color(0.5f);
    textures.ambient = shared;
    CountingLookup lookup;
    SurfaceTerms terms = texturedTerms(m, textures, lookup, SurfaceUv{});
    EXPECT_EQ(lookup.calls, 1);
    EXPECT_EQ(terms.ambient, 0.5f * terms.diffuse);
    TextureBinding other;
    other.image = 1;
    textures.specular = other;
    other.image = 0;
    other.uvTransform[2][0] = 0.5f;  // an offset
    textures.emission = other;
    TextureBinding channel;
    channel.channel = 2;
    textures.shininess = channel;  // one number, channel 2 of image 0
    lookup.calls = 0;
    terms = texturedTerms(m, textures, lookup, SurfaceUv{});
    EXPECT_EQ(lookup.calls, 4);
    auto texels = [](uint32_t image) {
        return Color(CountingLookup::texel(image, 0), CountingLookup::texel(image, 1),
                     CountingLookup::texel(image, 2));
    };
    EXPECT_EQ(terms.specular, texels(1));
    EXPECT_EQ(terms.diffuse, texels(0));
    EXPECT_EQ(terms.shininess, 1.0f);  // n_s >= 1
}

// The same texels under another filter (a glTF sampler's NEAREST) are another read.
TEST(TexturedShading, AnotherFilterIsAReadOfItsOwn) {
    Material m;
    MaterialTextures textures;
    TextureBinding binding;
    textures.diffuse = binding;
    binding.filter = TextureFilter::Closest;
    textures.ambient = binding;
    CountingLookup lookup;
    texturedTerms(m, textures, lookup, SurfaceUv{});
    EXPECT_EQ(lookup.calls, 2);
    textures.diffuse->filter = TextureFilter::Closest;  // now the same read again
    lookup.calls = 0;
    texturedTerms(m, textures, lookup, SurfaceUv{});
    EXPECT_EQ(lookup.calls, 1);
}

// glTF BLEND: K_t = max(the K_t term, 1 - factor x alpha) at the point; the lookup's
// one-channel texel is 0.5. A cut-out's coverage (no blend) leaves K_t alone.
TEST(TexturedShading, BlendAlphaGivesKtAtThePoint) {
    Material m;
    m.transparency = 0.1f;
    MaterialTextures textures;
    textures.coverage = TextureBinding{};
    textures.coverage->channel = 3;
    textures.coverage->factor = Color(0.8f);
    EXPECT_FALSE(textures.shades());  // a cut-out alone
    EXPECT_FALSE(textures.transmits());
    ConstantLookup lookup;
    EXPECT_FLOAT_EQ(texturedTerms(m, textures, lookup, SurfaceUv{}).transparency, 0.1f);
    textures.blend = true;
    EXPECT_TRUE(textures.shades());
    EXPECT_TRUE(textures.transmits());
    auto kt = [&] {
        float terms = texturedTerms(m, textures, lookup, SurfaceUv{}).transparency;
        EXPECT_EQ(terms, texturedTransparency(m, textures, lookup, SurfaceUv{}));
        return terms;
    };
    EXPECT_FLOAT_EQ(kt(), 1.0f - 0.8f * 0.5f);
    m.transparency = 0.7f;  // the larger: the constant (glTF's transmission)
    EXPECT_FLOAT_EQ(kt(), 0.7f);
    textures.transparency = TextureBinding{};  // a K_t map: 0.9 x 0.5 < 0.6
    textures.transparency->factor = Color(0.9f);
    EXPECT_FLOAT_EQ(kt(), 0.6f);
    textures.transparency->factor = Color(1.8f);  // 0.9 > 0.6
    EXPECT_FLOAT_EQ(kt(), 0.9f);
    // The transparent path takes it though its constant K_t is 0.
    m.transparency = 0.0f;
    m.textures = 0;
    textures.transparency.reset();
    EXPECT_TRUE(mayTransmit(m, {textures}));
    textures.blend = false;
    EXPECT_FALSE(mayTransmit(m, {textures}));
}

// glTF's occlusion = 1 + strength (R - 1) scales k_a (R alone: the lookup's texel is
// (0.5, 0.25, 0.8), and an ORM texture's G and B are roughness and metallic).
TEST(TexturedShading, OcclusionScalesTheAmbientTermByItsStrength) {
    Material m;
    m.ambient = Color(0.2f, 0.4f, 0.6f);
    MaterialTextures textures;
    textures.occlusion = TextureBinding{};
    EXPECT_TRUE(textures.shades());
    ConstantLookup lookup;
    for (float strength : {1.0f, 0.25f, 0.0f}) {
        textures.occlusionStrength = strength;
        SurfaceTerms terms = texturedTerms(m, textures, lookup, SurfaceUv{});
        Color expected = m.ambient * (1.0f + strength * (0.5f - 1.0f));
        for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(terms.ambient[c], expected[c]);
        EXPECT_EQ(terms.diffuse, m.diffuse);
    }
}

TEST(TexturedShading, MetallicRoughnessGoesThroughTheGltfMapping) {
    Material m;
    MaterialTextures textures;
    textures.baseColor = TextureBinding{};
    textures.metallicRoughness = TextureBinding{};
    textures.metallicRoughness->channel = 1;
    textures.baseColorFactor = Color(1.0f, 0.5f, 1.0f);
    textures.metallicFactor = 0.5f;
    ConstantLookup lookup;  // roughness reads 0.5, metallic 0.25 (its first two values)
    SurfaceTerms terms = texturedTerms(m, textures, lookup, SurfaceUv{});
    GltfSurface expected = surfaceFromMetallicRoughness(
        Color(0.5f, 0.125f, 0.8f), 0.5f * 0.25f, 1.5f, 1.0f, Color(1.0f));
    EXPECT_EQ(terms.diffuse, expected.diffuse);
    EXPECT_EQ(terms.specular, expected.specular);
    EXPECT_EQ(terms.shininess, shininessFromRoughness(0.5f));
}

// A diffuse white quad lit by a distant light from L = normalize(1, 0, 1), its shading
// normal changed by `bind` (a normal or a bump map read from `probe`): each pixel shows
// max(N.L, 0) with N = normalize(slope(s), 0, 1), within `tolerance`, in both paths,
// Phong and fast Phong.
template <typename Bind, typename Slope>
void expectTiltedNormal(Bind bind, Probe probe, Slope slope, float tolerance) {
    for (bool raster : {false, true}) {
        for (ShadingMode shading : {ShadingMode::Phong, ShadingMode::FastPhong}) {
            Scene scene = texturedQuad(shading);
            scene.materials[0].diffuse = Color(1.0f);
            MaterialTextures& textures = scene.materialTextures[0];
            textures.emission.reset();
            bind(textures);
            Vec3 toLight = glm::normalize(Vec3(1, 0, 1));
            scene.lights = {DirectionalLight{Color(1.0f), -toLight}};
            TestLookup lookup(probe);
            Image image = render(scene, lookup, raster).image;
            for (int y = 0; y < kSide; y += 2) {
                for (int x = 0; x < kSide; ++x) {
                    Vec2 uv = uvAtPixel(x, y);
                    if (!onQuad(uv)) continue;
                    Vec3 normal = glm::normalize(Vec3(slope(uv.x), 0.0f, 1.0f));
                    float expected = std::max(glm::dot(normal, toLight), 0.0f);
                    ASSERT_NEAR(image.at(x, y).r, expected, tolerance)
                        << (raster ? "raster " : "ray cast ") << int(shading) << " at "
                        << x << "," << y;
                }
            }
        }
    }
}

// Normal maps: the quad's tangent is +x (dP/du), so the map's n = (a, 0, 1), x scaled by
// normalScale 0.5, gives N = normalize(0.5 a, 0, 1).
TEST(TexturedShading, NormalMapTiltsTheShadingNormalInClosedForm) {
    expectTiltedNormal(
        [](MaterialTextures& textures) {
            textures.normal = TextureBinding{};
            textures.normalScale = 0.5f;
        },
        Probe::NormalMap, [](float s) { return 0.5f * bumpSlope(s); }, 2e-4f);
}

// Bump maps: the quad (dP/du = (2, 0, 0)) raised by bumpMultiplier h(s) along N, with
// h(s) = 0.1 cos(2 pi s) and bumpMultiplier 2, slopes by dH/dx = 2 h'(s) / 2 =
// -0.2 pi sin(2 pi s): N = normalize(0.2 pi sin(2 pi s), 0, 1), as the normal map's test
// (up to the central differences' error).
TEST(TexturedShading, BumpMapTiltsTheShadingNormalInClosedForm) {
    expectTiltedNormal(
        [](MaterialTextures& textures) {
            textures.bump = TextureBinding{};
            textures.bumpMultiplier = 2.0f;
        },
        Probe::Height, [](float s) { return 0.2f * kPi * std::sin(2.0f * kPi * s); },
        2e-3f);
}

// sphereUvOfDirection's convention: u = 1 - phi / 2 pi, phi = atan2(z, x) in [0, 2 pi),
// v = 1 - theta / pi, theta = acos(y).
TEST(TexturedShading, SphereUvIsLongitudeAndLatitude) {
    EXPECT_NEAR(sphereUvOfDirection(Vec3(0, 0, 1)).x, 0.75f, 1e-6f);
    EXPECT_NEAR(sphereUvOfDirection(Vec3(1, 0, 0)).x, 1.0f, 1e-6f);
    EXPECT_NEAR(sphereUvOfDirection(Vec3(-1, 0, 0)).x, 0.5f, 1e-6f);
    EXPECT_NEAR(sphereUvOfDirection(Vec3(0, 1, 0)).y, 1.0f, 1e-6f);
    EXPECT_NEAR(sphereUvOfDirection(Vec3(0, -1, 0)).y, 0.0f, 1e-6f);
    EXPECT_NEAR(sphereUvOfDirection(glm::normalize(Vec3(0, 1, 1))).y, 0.75f, 1e-6f);
}

// An analytic sphere seen from +z: the pixel at its centre reads (0.75, 0.5); both paths
// see the same coordinates (the raster path's tessellated sphere by its analytic one).
TEST(TexturedShading, AnalyticSphereCoordinatesInBothPaths) {
    Scene scene = texturedQuad(ShadingMode::Phong);
    scene.meshes.clear();
    scene.spheres = {AnalyticSphere{"ball", Vec3(0.0f), 1.0f, 0}};
    TestLookup lookup(Probe::Coordinates);
    Image a = render(scene, lookup, false).image, b = render(scene, lookup, true).image;
    int c = kSide / 2;  // (0.5 px off the centre)
    EXPECT_NEAR(a.at(c, c).r, 0.75f, 0.01f);
    EXPECT_NEAR(a.at(c, c).g, 0.5f, 0.01f);
    int agree = 0, covered = 0;
    for (int y = 0; y < kSide; ++y) {
        for (int x = 0; x < kSide; ++x) {
            if (a.at(x, y).r < 0.0f || b.at(x, y).r < 0.0f) continue;
            ++covered;
            Color d = a.at(x, y) - b.at(x, y);
            agree += std::abs(d.r) < 2e-3f && std::abs(d.g) < 2e-3f;
        }
    }
    EXPECT_GT(covered, 100);
    EXPECT_GT(double(agree) / covered, 0.95);  // less the seam's column
}

}  // namespace
}  // namespace illum
