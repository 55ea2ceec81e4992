// Cut-outs (issue 31; glTF alpha MASK, MTL map_d): where a material's coverage is below
// its cutoff the surface is not there for any ray, camera, mirror, glass or shadow, nor
// for the raster path's z-buffer. A test lookup of a known checker alpha stands in for
// the texture plugin; head-on quads under a known camera give, for every pixel, the
// (u, v) its ray crosses each quad at in closed form.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "engine/core/isa.h"
#include "engine/image/image_io.h"
#include "engine/raster/render_raster.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "engine/scene/scene_files.h"
#include "engine/texture/surface_terms.h"
#include "engine/texture/texture_lookup.h"
#include "tests/test_support.h"

namespace illum {
namespace {

constexpr int kCells = 4;  // the alpha checker: kCells x kCells cells over [0, 1]^2

// Cell (i, j)'s alpha: 1 where i + j is even, else 0.
float checkerAlpha(float s, float t) {
    auto cell = [](float x) { return int(std::floor(x * kCells)); };
    return (cell(s) + cell(t)) % 2 == 0 ? 1.0f : 0.0f;
}

// Whether (s, t) is at least `margin` from every cell edge (there either side may win).
bool insideCell(Vec2 st, float margin = 0.02f) {
    auto away = [&](float x) {
        float f = x * kCells - std::floor(x * kCells);
        return f > margin * kCells && f < 1.0f - margin * kCells;
    };
    return st.x > 0.0f && st.x < 1.0f && st.y > 0.0f && st.y < 1.0f && away(st.x) &&
           away(st.y);
}

// Every channel of every image is the checker alpha.
class CheckerAlpha final : public TextureLookup {
  public:
    void lookup(const TextureBinding&, const TextureQuery& q, int channels,
                float* values) const override {
        for (int k = 0; k < channels; ++k) values[k] = checkerAlpha(q.s, q.t);
    }
};

constexpr float kDistance = 3.0f;  // the eye's from the plane z = 0
constexpr int kSide = 64;
constexpr float kFov = 60.0f;
const Color kQuadColour(0.1f, 0.9f, 0.2f), kBackdropColour(0.8f, 0.1f, 0.1f);

// The square of half-side `half` at depth z, facing +z, (u, v) from its lower left.
TriangleMesh square(float z, float half, uint32_t material) {
    TriangleMesh quad;
    quad.name = "square";
    quad.positions = {Vec3(-half, -half, z), Vec3(half, -half, z), Vec3(half, half, z),
                      Vec3(-half, half, z)};
    quad.normals.assign(4, Vec3(0, 0, 1));
    quad.triangles = {glm::uvec3(0, 1, 2), glm::uvec3(0, 2, 3)};
    quad.materialIds = {material, material};
    quad.uvSets = {{Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}};
    return quad;
}

Material emitting(const Color& colour) {
    Material m;
    m.ambient = m.diffuse = m.specular = Color(0.0f);
    m.emission = colour;
    return m;
}

// Material 0 emits kQuadColour and cuts out by the checker (glTF MASK at 0.5);
// material 1, untextured, emits kBackdropColour. The camera looks down -z from
// (0, 0, kDistance) at the cut-out square x, y in [-1, 1], z = 0, and a backdrop at
// z = -1 large enough to fill the view.
Scene cutoutScene() {
    Scene scene;
    scene.camera = CameraSettings{
        Vec3(0, 0, kDistance), Vec3(0.0f), Vec3(0, 1, 0), kFov, kSide, kSide};
    scene.settings.shading = ShadingMode::Phong;
    scene.background = Color(0.0f, 0.0f, 1.0f);
    Material quad = emitting(kQuadColour);
    quad.textures = 0;
    scene.materials = {quad, emitting(kBackdropColour)};
    MaterialTextures textures;
    textures.coverage = TextureBinding{};
    textures.coverage->channel = 3;
    textures.alphaCutoff = 0.5f;
    scene.materialTextures = {textures};
    scene.textures = {TextureImage{"alpha", "alpha", TextureColorSpace::Linear}};
    scene.meshes = {square(0.0f, 1.0f, 0), square(-1.0f, 10.0f, 1)};
    return scene;
}

// Where pixel (x, y)'s centre ray crosses the plane at distance `depth` from the eye.
Vec2 crossing(int x, int y, float depth) {
    float half = depth * std::tan(radians(kFov) / 2.0f);
    return Vec2(half * (2.0f * (float(x) + 0.5f) / kSide - 1.0f),
                half * (1.0f - 2.0f * (float(y) + 0.5f) / kSide));
}
// The (u, v) of the cut-out square of half-side `half` at a point of its plane.
Vec2 squareUv(Vec2 p, float half = 1.0f) {
    return Vec2((p.x / half + 1.0f) / 2.0f, (p.y / half + 1.0f) / 2.0f);
}

RenderResult render(const Scene& scene, bool raster, int threads = 0,
                    const TextureLookup* lookup = nullptr) {
    static const CheckerAlpha checker;
    RenderOptions options;
    options.textures = lookup ? lookup : &checker;
    options.threads = threads;
    if (raster) return renderRaster(scene, RasterOptions{options});
    return renderRaycast(scene, options);
}

bool near(const Color& a, const Color& b) {
    Color d = a - b;
    return std::abs(d.r) + std::abs(d.g) + std::abs(d.b) < 1e-4f;
}

// For each pixel whose ray crosses the square inside a cell: the square's colour where
// alpha is 1, what lies behind (`behind`) where it is 0. Both kinds must occur.
void expectCheckerPattern(const Image& image, float depth, const Color& behind,
                          float half = 1.0f) {
    int shown = 0, cut = 0;
    for (int y = 0; y < kSide; ++y) {
        for (int x = 0; x < kSide; ++x) {
            Vec2 uv = squareUv(crossing(x, y, depth), half);
            if (!insideCell(uv)) continue;
            bool there = checkerAlpha(uv.x, uv.y) >= 0.5f;
            (there ? shown : cut) += 1;
            Color expected = there ? kQuadColour : behind;
            ASSERT_TRUE(near(image.at(x, y), expected))
                << "pixel " << x << ", " << y << " (u, v) " << uv.x << ", " << uv.y;
        }
    }
    EXPECT_GT(shown, kSide * kSide / 16);  // the square covers about a third
    EXPECT_GT(cut, kSide * kSide / 16);
}

class Cutouts : public ::testing::TestWithParam<bool> {};  // raster?

TEST_P(Cutouts, CameraRaysSeeTheBackdropWhereAlphaIsBelowTheCutoff) {
    expectCheckerPattern(render(cutoutScene(), GetParam()).image, kDistance,
                         kBackdropColour);
}

TEST_P(Cutouts, EveryShadingMethodCutsAlike) {
    for (ShadingMode shading :
         {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::FastPhong}) {
        Scene scene = cutoutScene();
        scene.settings.shading = shading;
        expectCheckerPattern(render(scene, GetParam()).image, kDistance, kBackdropColour);
    }
}

TEST_P(Cutouts, SameBytesAtOneAndTwoThreads) {
    Scene scene = cutoutScene();
    Image one = render(scene, GetParam(), 1).image;
    Image two = render(scene, GetParam(), 2).image;
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) ASSERT_EQ(one.at(x, y), two.at(x, y));
}

// glTF BLEND reads coverage as opacity: nothing is cut, K_t = 1 - factor x alpha at each
// point, though the material's own K_t is 0. A thin sheet: where alpha is 1 the square
// is there, where it is 0 the backdrop shows through whole (the same pattern as a
// cut-out's), and with a factor of 1/2 the two halve where alpha is 1.
Scene blendScene(float alphaFactor) {
    Scene scene = cutoutScene();
    scene.materialTextures[0].blend = true;
    scene.materialTextures[0].coverage->factor = Color(alphaFactor);
    scene.materials[0].thin = true;
    return scene;
}

TEST_P(Cutouts, BlendLetsTheBackdropThroughAsAlphaSays) {
    for (ShadingMode shading : {ShadingMode::Flat, ShadingMode::Gouraud,
                                ShadingMode::FastPhong, ShadingMode::Phong}) {
        SCOPED_TRACE(int(shading));
        Scene scene = blendScene(1.0f);
        scene.settings.shading = shading;
        expectCheckerPattern(render(scene, GetParam()).image, kDistance, kBackdropColour);
    }
    Image half = render(blendScene(0.5f), GetParam()).image;
    int seen = 0;
    for (int y = 0; y < kSide; ++y) {
        for (int x = 0; x < kSide; ++x) {
            Vec2 uv = squareUv(crossing(x, y, kDistance));
            if (!insideCell(uv) || checkerAlpha(uv.x, uv.y) < 0.5f) continue;
            ++seen;
            ASSERT_TRUE(near(half.at(x, y), 0.5f * (kQuadColour + kBackdropColour)))
                << "pixel " << x << ", " << y;
        }
    }
    EXPECT_GT(seen, kSide * kSide / 16);
}

// Without a lookup nothing is cut: every material renders with its constants.
TEST(Cutouts, NoLookupCutsNothing) {
    Scene scene = cutoutScene();
    Scene plain = scene;
    plain.materials[0].textures = Material::kNoTextures;
    Image a = renderRaycast(scene).image, b = renderRaycast(plain).image;
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) ASSERT_EQ(a.at(x, y), b.at(x, y));
}

INSTANTIATE_TEST_SUITE_P(BothPaths, Cutouts, ::testing::Bool(), [](const auto& info) {
    return std::string(info.param ? "Raster" : "Raycast");
});

// Under every instruction set this CPU has (Embree's kernels, 16-ray packets natively or
// through its ray streams), the same bytes: the filter decides from barycentrics
// recomputed the same on every ISA. At an angle, with shadows, so that edges matter.
TEST(Cutouts, SameBytesUnderEveryInstructionSet) {
    Scene scene = cutoutScene();
    scene.camera.eye = Vec3(0.4f, 0.3f, kDistance);
    Material floor;
    floor.diffuse = Color(1.0f);
    scene.materials[1] = floor;
    scene.settings.shadows = true;
    scene.lights = {DirectionalLight{Color(1.0f), glm::normalize(Vec3(0.3f, 0.2f, -1)),
                                     std::nullopt}};
    testing::ActiveIsa restore;
    std::optional<Image> first;
    for (Isa isa : testing::supportedIsas()) {
        setIsa(isa);
        Image image = render(scene, false).image;
        if (!first) {
            first = image;
            continue;
        }
        for (int y = 0; y < kSide; ++y)
            for (int x = 0; x < kSide; ++x)
                ASSERT_EQ(image.at(x, y), first->at(x, y)) << name(isa);
    }
}

// The two paths agree on the pattern pixel by pixel, edges included but for a few.
TEST(Cutouts, RasterAgreesWithRaycast) {
    Scene scene = cutoutScene();
    scene.camera.eye = Vec3(0.4f, 0.3f, kDistance);  // at an angle: perspective matters
    Image a = render(scene, false).image, b = render(scene, true).image;
    int same = 0;
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) same += near(a.at(x, y), b.at(x, y));
    EXPECT_GT(double(same) / (kSide * kSide), 0.98);
}

// A shadow has holes where alpha is 0: a white Lambert floor at z = -1 lit straight
// down -z by a directional light, behind the cut-out square. A floor point seen past
// the square (through a hole or beside it) is lit, k_d I (N.L = 1), unless the square
// is there straight above it, and `shadow` (no ambient) in its shadow.
void expectShadowHoles(Scene scene, float shadow) {
    Material floor;
    floor.ambient = floor.specular = Color(0.0f);
    floor.diffuse = Color(1.0f);
    scene.materials[1] = floor;
    scene.settings.shadows = true;
    scene.lights = {DirectionalLight{Color(1.0f), Vec3(0, 0, -1), std::nullopt}};
    Image image = render(scene, false).image;
    int lit = 0, shadowed = 0;
    for (int y = 0; y < kSide; ++y) {
        for (int x = 0; x < kSide; ++x) {
            Vec2 atSquare = squareUv(crossing(x, y, kDistance));
            Vec2 atFloor = squareUv(crossing(x, y, kDistance + 1.0f));
            if (!insideCell(atSquare) || !insideCell(atFloor)) continue;
            if (checkerAlpha(atSquare.x, atSquare.y) >= 0.5f) continue;  // square seen
            bool inShadow = checkerAlpha(atFloor.x, atFloor.y) >= 0.5f;
            (inShadow ? shadowed : lit) += 1;
            ASSERT_TRUE(near(image.at(x, y), Color(inShadow ? shadow : 1.0f)))
                << "pixel " << x << ", " << y;
        }
    }
    EXPECT_GT(lit, 20);
    EXPECT_GT(shadowed, 20);
}

TEST(Cutouts, ShadowsHaveHolesWhereAlphaIsZero) {
    expectShadowHoles(cutoutScene(), 0.0f);
}

// BLEND's shadows filter the light by K_t = 1 - factor x alpha at each crossing, as a
// constant K_t's do: whole through alpha 0, 1 - factor through alpha 1.
TEST(Cutouts, BlendShadowsLetThroughWhatAlphaLeaves) {
    expectShadowHoles(blendScene(1.0f), 0.0f);
    expectShadowHoles(blendScene(0.25f), 0.75f);
}

// A mirror's rays pass through the cut-outs too: the camera sees, in a mirror at z = -1,
// the cut-out square behind the eye at z = 5 and, through its holes, a backdrop at
// z = 7. Unfolded (the mirror flips z only, so (u, v) are as seen straight on), the
// square lies 4 + 6 = 10 from the eye along the axis.
TEST(Cutouts, MirrorRaysPassThroughTheHoles) {
    Scene scene = cutoutScene();
    Material mirror = emitting(Color(0.0f));
    mirror.reflectance = Color(1.0f);
    scene.materials.push_back(mirror);
    TriangleMesh cutout = square(5.0f, 3.0f, 0);
    // Seen from the mirror side, (u, v) as the unfolded square's: mirrored in z only.
    scene.meshes = {cutout, square(7.0f, 50.0f, 1), square(-1.0f, 50.0f, 2)};
    Image image = render(scene, false).image;
    expectCheckerPattern(image, 10.0f, kBackdropColour, 3.0f);
}

// Glass: the square seen through a clear thin sheet (K_t 1, nothing of its own) is cut
// as seen directly.
TEST(Cutouts, TransmittedRaysPassThroughTheHoles) {
    Scene scene = cutoutScene();
    Material sheet = emitting(Color(0.0f));
    sheet.transparency = 1.0f;
    sheet.thin = true;
    scene.materials.push_back(sheet);
    scene.meshes.push_back(square(1.0f, 10.0f, 2));
    expectCheckerPattern(render(scene, false).image, kDistance, kBackdropColour);
}

// The cut-out decision itself: coverage = factor x texel against the cutoff, and only
// for a bound coverage that is not BLEND.
TEST(Cutouts, CutAwayComparesFactorTimesTexelWithTheCutoff) {
    CheckerAlpha checker;
    TriangleMesh quad = square(0.0f, 1.0f, 0);
    MaterialTextures textures;
    EXPECT_FALSE(cutsOut(textures));
    textures.coverage = TextureBinding{};
    EXPECT_TRUE(cutsOut(textures));
    // Barycentrics (0.1, 0.05) of triangle 0: (u, v) = (0.1 + 0.05, 0.05), cell (0, 0),
    // alpha 1; (0.3, 0.05): (0.35, 0.05), cell (1, 0), alpha 0.
    glm::uvec3 corners = quad.triangles[0];
    EXPECT_FALSE(cutAway(textures, checker, quad, corners, 0.1f, 0.05f));
    EXPECT_TRUE(cutAway(textures, checker, quad, corners, 0.3f, 0.05f));
    textures.coverage->factor = Color(0.4f);  // 0.4 x 1 < 0.5
    EXPECT_TRUE(cutAway(textures, checker, quad, corners, 0.1f, 0.05f));
    textures.alphaCutoff = 0.3f;
    EXPECT_FALSE(cutAway(textures, checker, quad, corners, 0.1f, 0.05f));
    textures.blend = true;
    EXPECT_FALSE(cutsOut(textures));
    EXPECT_FALSE(cutAway(textures, checker, quad, corners, 0.3f, 0.05f));
}

// The files of a cut-out square in `folder`: the checker as an 8 x 8 coverage image
// (written by illum's own PNG writer); leaf.obj, the square with its MTL material cut by
// `map_d`; square.obj, the same square without a material; backdrop.obj behind it.
void writeCutoutFiles(const std::string& folder) {
    std::filesystem::create_directories(folder);
    Image coverage(8, 8);
    for (int y = 0; y < 8; ++y)  // row 0 at the top: t = 1
        for (int x = 0; x < 8; ++x)
            coverage.at(x, y) = Color(checkerAlpha((x + 0.5f) / 8, 1 - (y + 0.5f) / 8));
    writeImage(folder + "coverage.png", coverage, WriteOptions{});
    auto write = [&](const std::string& name, const std::string& text) {
        std::ofstream(folder + name) << text;
    };
    const std::string square =
        "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\n"
        "vt 1 0\nvt 1 1\nvt 0 1\n";
    write("leaf.mtl", "newmtl leaf\nillum 0\nKd 0.1 0.9 0.2\nmap_d coverage.png\n");
    write("leaf.obj",
          "mtllib leaf.mtl\n" + square + "usemtl leaf\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n");
    write("square.obj", square + "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n");
    write("backdrop.obj",
          "v -10 -10 -1\nv 10 -10 -1\nv 10 10 -1\nv -10 10 -1\nf 1 2 3\nf 1 3 4\n");
}

// A scene of writeCutoutFiles' folder: `leaf`, the square's object, and `materials`
// besides the backdrop's.
Scene cutoutFileScene(const std::string& folder, const std::string& leaf,
                      const std::string& materials = "") {
    std::ofstream(folder + "scene.json") << R"({
        "camera": {"eye": [0, 0, 3], "lookAt": [0, 0, 0], "up": [0, 1, 0], "fovY": 60,
                   "width": 64, "height": 64},
        "materials": {)" + materials + R"("backdrop": {"ambient": 0, "diffuse": 0,
                      "specular": 0, "emission": [0.8, 0.1, 0.1]}},
        "objects": [)" + leaf + R"(,
                    {"type": "mesh", "file": "backdrop.obj", "material": "backdrop"}]})";
    return parseSceneFile(folder + "scene.json");
}

std::unique_ptr<TextureLookup> closestLookup(const Scene& scene) {
    return openTextures(scene, SceneFiles(), TextureOptions{TextureFilter::Closest, 16});
}

// From the files to the pixels: an OBJ square whose MTL cuts it by a `map_d` PNG, read
// through the texture plugin with closest filtering, in front of a backdrop, in both
// paths.
TEST(Cutouts, MtlMapDThroughThePluginInBothPaths) {
    std::string folder = testing::outputPath("cutouts") + "/";
    writeCutoutFiles(folder);
    Scene scene = cutoutFileScene(folder, R"({"type": "mesh", "file": "leaf.obj"})");
    ASSERT_EQ(scene.textures.size(), 1u);
    std::unique_ptr<TextureLookup> lookup = closestLookup(scene);
    ASSERT_TRUE(lookup);
    for (bool raster : {false, true}) {
        SCOPED_TRACE(raster ? "raster" : "ray cast");
        expectCheckerPattern(render(scene, raster, 0, lookup.get()).image, kDistance,
                             kBackdropColour);
    }
}

// The scene file's coverageMap cuts as map_d does: the square without its MTL, given a
// JSON material of the MTL's constants (illum 0: Kd is the emission) and the same image,
// shows the checker and the same bytes as the MTL's, in both paths.
TEST(Cutouts, JsonCoverageMapCutsAsMapD) {
    std::string folder = testing::outputPath("cutouts-json") + "/";
    writeCutoutFiles(folder);
    Scene mtl = cutoutFileScene(folder, R"({"type": "mesh", "file": "leaf.obj"})");
    Scene json = cutoutFileScene(
        folder, R"({"type": "mesh", "file": "square.obj", "material": "leaf"})",
        R"("leaf": {"ambient": 0, "diffuse": 0, "specular": 0,
                    "emission": [0.1, 0.9, 0.2],
                    "coverageMap": {"texture": "coverage.png"}}, )");
    ASSERT_EQ(json.textures.size(), 1u);
    std::unique_ptr<TextureLookup> mtlLookup = closestLookup(mtl);
    std::unique_ptr<TextureLookup> jsonLookup = closestLookup(json);
    ASSERT_TRUE(mtlLookup && jsonLookup);
    for (bool raster : {false, true}) {
        SCOPED_TRACE(raster ? "raster" : "ray cast");
        Image fromJson = render(json, raster, 0, jsonLookup.get()).image;
        expectCheckerPattern(fromJson, kDistance, kBackdropColour);
        Image fromMtl = render(mtl, raster, 0, mtlLookup.get()).image;
        for (int y = 0; y < kSide; ++y)
            for (int x = 0; x < kSide; ++x)
                ASSERT_EQ(fromJson.at(x, y), fromMtl.at(x, y)) << x << ", " << y;
    }
}

}  // namespace
}  // namespace illum
