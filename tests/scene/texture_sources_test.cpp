// Where textures come from (issue 31): the readers' bindings for MTL maps, glTF textures
// and the scene file's {"texture": ...}; texture coordinates of OBJ, glTF and the
// built-in primitives (docs/scene-format.md, Textures).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/error.h"
#include "engine/scene/mesh.h"
#include "engine/scene/scene_file.h"
#include "engine/scene/scene_files.h"
#include "tests/test_support.h"

namespace illum {
namespace {

using testing::sourcePath;

std::string texturesPath(const std::string& name) {
    return sourcePath("tests/data/textures/" + name);
}

// Inline scenes sit in tests/data/textures, so its files resolve.
Scene parseIn(const std::string& members, const SceneFiles& files = SceneFiles()) {
    return parseSceneText(
        R"({"camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0]}, )" + members + "}",
        texturesPath("inline.json"), files);
}

void expectNear(Vec2 a, Vec2 b, float tolerance = 1e-6f) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
}

void expectNear(Color a, Color b) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], 1e-6f);
}

const Material& materialNamed(const Scene& scene, const std::string& name) {
    for (const Material& m : scene.materials) {
        if (m.name == name) return m;
    }
    throw Error("no material " + name);
}

const MaterialTextures& texturesOf(const Scene& scene, const Material& material) {
    EXPECT_TRUE(material.textured());
    return scene.materialTextures.at(material.textures);
}

bool hasWarning(const Scene& scene, const std::string& text) {
    for (const std::string& w : scene.warnings) {
        if (w.find(text) != std::string::npos) return true;
    }
    return false;
}

// (s, t) of binding at (u, v).
Vec2 st(const TextureBinding& binding, Vec2 uv) {
    Vec3 s = binding.uvTransform * Vec3(uv, 1.0f);
    return {s.x, s.y};
}

// --- canonical UVs of the primitives ---------------------------------------------------

TEST(PrimitiveUvs, NoneWithoutTextures) {
    EXPECT_TRUE(makeQuad(Vec2(1.0f), 0).uvSets.empty());
    EXPECT_TRUE(makeBox(Vec3(1.0f), 0).uvSets.empty());
    EXPECT_TRUE(makeCheckerboard(Vec2(1.0f), {2, 2}, 0, 1).uvSets.empty());
    EXPECT_TRUE(tessellateSphere(Vec3(0.0f), 1.0f, 8, 0).uvSets.empty());
}

TEST(PrimitiveUvs, QuadCornersSeenFromAbove) {
    TriangleMesh quad = makeQuad(Vec2(2.0f, 4.0f), 0, true);
    ASSERT_EQ(quad.uvSets.size(), 1u);
    ASSERT_EQ(quad.uvSets[0].size(), quad.positions.size());
    for (size_t i = 0; i < quad.positions.size(); ++i) {
        Vec3 p = quad.positions[i];  // u = x / 2 + 1/2, v = 1/2 - z / 4
        expectNear(quad.uvSets[0][i], Vec2(p.x / 2.0f + 0.5f, 0.5f - p.z / 4.0f));
        EXPECT_TRUE(quad.uvSets[0][i].x == 0.0f || quad.uvSets[0][i].x == 1.0f);
    }
    // The same mesh as without UVs.
    TriangleMesh plain = makeQuad(Vec2(2.0f, 4.0f), 0);
    EXPECT_EQ(plain.positions, quad.positions);
    EXPECT_EQ(plain.triangles, quad.triangles);
}

TEST(PrimitiveUvs, CheckerboardIsTheQuadOverTheBoard) {
    TriangleMesh board = makeCheckerboard(Vec2(3.0f, 2.0f), {3, 4}, 0, 1, true);
    ASSERT_EQ(board.uvSets[0].size(), board.positions.size());
    for (size_t i = 0; i < board.positions.size(); ++i) {
        Vec3 p = board.positions[i];
        expectNear(board.uvSets[0][i], Vec2(p.x / 3.0f + 0.5f, 0.5f - p.z / 2.0f), 1e-6f);
    }
}

TEST(PrimitiveUvs, BoxFacesUprightFromOutside) {
    TriangleMesh box = makeBox(Vec3(2.0f, 3.0f, 4.0f), 0, true);
    ASSERT_EQ(box.uvSets[0].size(), box.positions.size());
    for (size_t i = 0; i < box.positions.size(); ++i) {
        Vec3 n = box.normals[i], p = box.positions[i];
        Vec3 up = std::abs(n.y) > 0.5f ? Vec3(0, 0, -n.y) : Vec3(0, 1, 0);
        Vec3 right = glm::cross(up, n);
        Vec2 uv = box.uvSets[0][i];
        // Each corner is a corner of the image: 1 toward right and up, 0 away.
        EXPECT_EQ(uv.x, glm::dot(p, right) > 0.0f ? 1.0f : 0.0f);
        EXPECT_EQ(uv.y, glm::dot(p, up) > 0.0f ? 1.0f : 0.0f);
    }
}

TEST(PrimitiveUvs, SphereLongitudeLatitude) {
    // Closed forms: the poles, the equator, the seam on +x, +z at u 3/4.
    expectNear(sphereUvOfDirection(Vec3(0, 1, 0)) * Vec2(0, 1), Vec2(0, 1));
    expectNear(sphereUvOfDirection(Vec3(0, -1, 0)) * Vec2(0, 1), Vec2(0, 0));
    expectNear(sphereUvOfDirection(Vec3(1, 0, 0)), Vec2(1.0f, 0.5f));
    expectNear(sphereUvOfDirection(Vec3(0, 0, 1)), Vec2(0.75f, 0.5f));
    expectNear(sphereUvOfDirection(Vec3(-1, 0, 0)), Vec2(0.5f, 0.5f));
    expectNear(sphereUvOfDirection(Vec3(0, 0, -1)), Vec2(0.25f, 0.5f));
    const float s = std::sqrt(0.5f);
    expectNear(sphereUvOfDirection(Vec3(s, s, 0)), Vec2(1.0f, 0.75f), 1e-6f);

    // An analytic sphere turned 90 degrees about +y: its object +x is scene -z.
    AnalyticSphere sphere;
    sphere.center = Vec3(1, 2, 3);
    sphere.radius = 2.0f;
    sphere.orientation = Mat3(0, 0, -1, 0, 1, 0, 1, 0, 0);  // columns: x -> -z, z -> x
    expectNear(sphereUv(sphere, Vec3(1, 2, 1)), Vec2(1.0f, 0.5f), 1e-6f);
    expectNear(sphereUv(sphere, Vec3(1, 4, 3)) * Vec2(0, 1), Vec2(0, 1));
}

TEST(PrimitiveUvs, TessellatedSphereMatchesTheAnalyticOne) {
    TriangleMesh sphere = tessellateSphere(Vec3(0.0f), 2.0f, 16, 0, true);
    ASSERT_EQ(sphere.uvSets[0].size(), sphere.positions.size());
    for (size_t i = 0; i < sphere.positions.size(); ++i) {
        Vec2 uv = sphere.uvSets[0][i], expected = sphereUvOfDirection(sphere.normals[i]);
        EXPECT_NEAR(uv.y, expected.y, 1e-5f);
        if (std::abs(sphere.normals[i].y) > 0.999f) continue;  // poles: u per segment
        // The seam column is u 1 or 0.
        float du = std::abs(uv.x - expected.x);
        EXPECT_TRUE(du < 1e-5f || std::abs(du - 1.0f) < 1e-5f) << i;
    }
    // Every triangle spans less than one segment in u: none crosses the seam.
    for (const glm::uvec3& t : sphere.triangles) {
        for (int k = 0; k < 3; ++k) {
            float du = sphere.uvSets[0][t[k]].x - sphere.uvSets[0][t[(k + 1) % 3]].x;
            EXPECT_LE(std::abs(du), 1.0f / 16.0f + 1e-6f);
        }
    }
    // Without UVs, the mesh of before: one vertex per pole.
    TriangleMesh plain = tessellateSphere(Vec3(0.0f), 2.0f, 16, 0);
    EXPECT_EQ(plain.positions.size(), 2u + 16u * 7u);
}

// --- the scene file's {"texture": ...}
// --------------------------------------------------

TEST(JsonTextures, TermsBoundWithFactorAsConstant) {
    Scene scene = parseIn(R"("materials": {"floor": {
        "diffuse": {"texture": "checker_8x8.png", "scale": [4, 2], "offset": [0.5, 0.25],
                    "wrap": "mirror", "factor": [0.5, 0.6, 0.7]},
        "specular": {"texture": "checker_8x8.png", "colorSpace": "srgb"},
        "shininess": {"texture": "checker_8x8.png", "factor": 50},
        "transparency": {"texture": "checker_8x8.png", "wrap": "black"}},
        "plain": {"diffuse": 0.5}},
        "objects": [{"type": "quad", "material": "floor"},
                    {"type": "box", "material": "plain"}])");
    const Material& floor = materialNamed(scene, "floor");
    const MaterialTextures& t = texturesOf(scene, floor);
    ASSERT_TRUE(t.diffuse && t.specular && t.shininess && t.transparency);
    EXPECT_FALSE(t.ambient || t.emission || t.baseColor || t.coverage);
    expectNear(floor.diffuse, Color(0.5f, 0.6f, 0.7f));
    expectNear(t.diffuse->factor, Color(0.5f, 0.6f, 0.7f));
    expectNear(st(*t.diffuse, Vec2(0, 0)), Vec2(0.5f, 0.25f));
    expectNear(st(*t.diffuse, Vec2(1, 1)), Vec2(4.5f, 2.25f));
    EXPECT_EQ(t.diffuse->wrapS, TextureWrap::Mirror);
    EXPECT_EQ(t.diffuse->wrapT, TextureWrap::Mirror);
    EXPECT_EQ(t.transparency->wrapS, TextureWrap::Black);
    EXPECT_FLOAT_EQ(floor.shininess, 50.0f);
    EXPECT_FLOAT_EQ(floor.transparency, 1.0f);  // the factor's default
    // One file, two colour spaces: colours sRGB, numbers linear; one image each.
    ASSERT_EQ(scene.textures.size(), 2u);
    EXPECT_EQ(t.diffuse->image, t.specular->image);
    EXPECT_EQ(t.shininess->image, t.transparency->image);
    EXPECT_EQ(scene.textures[t.diffuse->image].colorSpace, TextureColorSpace::Srgb);
    EXPECT_EQ(scene.textures[t.shininess->image].colorSpace, TextureColorSpace::Linear);
    EXPECT_EQ(std::filesystem::path(scene.textures[0].path),
              std::filesystem::path(texturesPath("checker_8x8.png")));
    EXPECT_NE(scene.textures[0].where.find("materials.floor.diffuse"), std::string::npos);
    // The textured quad has UVs, the untextured box none.
    ASSERT_EQ(scene.meshes.size(), 2u);
    EXPECT_EQ(scene.meshes[0].uvSets.size(), 1u);
    EXPECT_TRUE(scene.meshes[1].uvSets.empty());
    EXPECT_FALSE(materialNamed(scene, "plain").textured());
}

// normalMap, bumpMap and coverageMap: images only, linear unless told, each with its
// strength (normalScale, bumpMultiplier, alphaCutoff) beside it, or the MTL's and glTF's
// defaults without.
TEST(JsonTextures, SurfaceMapsWithTheirStrengths) {
    Scene scene = parseIn(R"("materials": {
        "relief": {"normalMap": {"texture": "checker_8x8.png", "scale": [2, 3]},
                   "normalScale": 0.5,
                   "bumpMap": {"texture": "checker_8x8.png", "wrap": "clamp"},
                   "bumpMultiplier": -2,
                   "coverageMap": {"texture": "checker_8x8.png", "channel": 2},
                   "alphaCutoff": 0.25},
        "plain": {"normalMap": {"texture": "checker_8x8.png", "colorSpace": "srgb"},
                  "bumpMap": {"texture": "checker_8x8.png"}},
        "leaf": {"coverageMap": {"texture": "checker_8x8.png"}}},
        "objects": [{"type": "quad", "material": "relief"},
                    {"type": "quad", "material": "leaf"}])");
    const MaterialTextures& t = texturesOf(scene, materialNamed(scene, "relief"));
    ASSERT_TRUE(t.normal && t.bump && t.coverage);
    EXPECT_FALSE(t.ambient || t.diffuse || t.specular || t.shininess || t.emission ||
                 t.transparency || t.baseColor || t.metallicRoughness);
    EXPECT_FLOAT_EQ(t.normalScale, 0.5f);
    EXPECT_FLOAT_EQ(t.bumpMultiplier, -2.0f);
    EXPECT_FLOAT_EQ(t.alphaCutoff, 0.25f);
    EXPECT_FALSE(t.blend);
    expectNear(st(*t.normal, Vec2(1, 1)), Vec2(2, 3));
    EXPECT_EQ(t.bump->wrapS, TextureWrap::Clamp);
    EXPECT_EQ(t.coverage->channel, 2);
    EXPECT_EQ(t.normal->channel, 0);
    for (const auto* b : {&t.normal, &t.bump, &t.coverage}) {
        expectNear((*b)->factor, Color(1.0f));
        EXPECT_EQ(scene.textures[(*b)->image].colorSpace, TextureColorSpace::Linear);
    }
    EXPECT_NE(scene.textures[t.normal->image].where.find("materials.relief.normalMap"),
              std::string::npos);
    const MaterialTextures& plain = texturesOf(scene, materialNamed(scene, "plain"));
    EXPECT_FLOAT_EQ(plain.normalScale, 1.0f);
    EXPECT_FLOAT_EQ(plain.bumpMultiplier, 1.0f);
    EXPECT_EQ(scene.textures[plain.normal->image].colorSpace, TextureColorSpace::Srgb);
    EXPECT_FALSE(plain.coverage);
    // A cut-out alone makes a material textured: its quad gets coordinates.
    const MaterialTextures& leaf = texturesOf(scene, materialNamed(scene, "leaf"));
    ASSERT_TRUE(leaf.coverage);
    EXPECT_FALSE(leaf.shades());
    EXPECT_FLOAT_EQ(leaf.alphaCutoff, 0.5f);
    ASSERT_EQ(scene.meshes.size(), 2u);
    EXPECT_EQ(scene.meshes[1].uvSets.size(), 1u);
}

// Cut-outs are Embree's and the raster path's triangle filters: an analytic sphere is
// not cut, and is warned of; a tessellated one is not.
TEST(JsonTextures, CoverageOnAnAnalyticSphereIsWarnedOf) {
    Scene scene = parseIn(R"("materials": {"leaf": {
        "coverageMap": {"texture": "checker_8x8.png"}}},
        "objects": [{"type": "sphere", "material": "leaf"},
                    {"type": "tessellatedSphere", "material": "leaf"}])");
    ASSERT_EQ(scene.warnings.size(), 1u);
    EXPECT_TRUE(hasWarning(scene,
                           "objects[0]: material 'leaf' has a coverageMap, which "
                           "cuts triangle meshes only"));
}

struct BadTexture {
    const char* material;
    const char* key;
    const char* message;
};

class JsonTextureErrors : public ::testing::TestWithParam<BadTexture> {};

TEST_P(JsonTextureErrors, NameTheKey) {
    const BadTexture& bad = GetParam();
    try {
        parseIn(std::string(R"("materials": {"floor": )") + bad.material + "}");
        FAIL() << "expected a SceneError";
    } catch (const SceneError& error) {
        EXPECT_EQ(error.key(), bad.key) << error.what();
        EXPECT_NE(std::string(error.what()).find(bad.message), std::string::npos)
            << error.what();
    }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, JsonTextureErrors,
    ::testing::Values(
        BadTexture{R"({"diffuse": {"texture": "checker_8x8.png", "wrap": "tile"}})",
                   "materials.floor.diffuse.wrap", "expected one of: repeat, clamp"},
        BadTexture{R"({"diffuse": {"texture": "nothing_here.png"}})",
                   "materials.floor.diffuse.texture", "nothing_here.png"},
        BadTexture{R"({"diffuse": {"scale": [1, 1]}})", "materials.floor.diffuse.texture",
                   "missing required field"},
        BadTexture{R"({"diffuse": {"texture": "checker_8x8.png", "scale": 2}})",
                   "materials.floor.diffuse.scale", "expected [u, v]"},
        BadTexture{R"({"ambient": {"texture": "checker_8x8.png", "colorSpace": "rgb"}})",
                   "materials.floor.ambient.colorSpace", "expected one of: srgb, linear"},
        BadTexture{R"({"shininess": {"texture": "checker_8x8.png", "factor": 0.5}})",
                   "materials.floor.shininess.factor", ">= 1"},
        BadTexture{R"({"diffuse": {"texture": "checker_8x8.png", "tiling": 2}})",
                   "materials.floor.diffuse.tiling", "unknown"},
        BadTexture{R"({"reflectance": {"texture": "checker_8x8.png"}})",
                   "materials.floor.reflectance", "expected"},
        BadTexture{R"({"normalMap": 0.5})", "materials.floor.normalMap",
                   "expected an image, {\"texture\": \"file\", ...}, got a number"},
        BadTexture{R"({"normalMap": {"texture": "checker_8x8.png", "scale": 2}})",
                   "materials.floor.normalMap.scale", "expected [u, v]"},
        BadTexture{R"({"normalMap": {"texture": "checker_8x8.png", "factor": 2}})",
                   "materials.floor.normalMap.factor", "the material's normalScale"},
        BadTexture{R"({"normalScale": 0.5})", "materials.floor.normalScale",
                   "given without a normalMap"},
        BadTexture{R"({"normalMap": {"texture": "checker_8x8.png"}, "normalScale": "x"})",
                   "materials.floor.normalScale", "expected a number"},
        BadTexture{R"({"bumpMap": {"texture": "nothing_here.png"}})",
                   "materials.floor.bumpMap.texture", "nothing_here.png"},
        BadTexture{R"({"bumpMap": {"texture": "checker_8x8.png", "channel": 1}})",
                   "materials.floor.bumpMap.channel", "unknown key 'channel'"},
        BadTexture{R"({"bumpMap": {"texture": "checker_8x8.png", "factor": 2}})",
                   "materials.floor.bumpMap.factor", "the material's bumpMultiplier"},
        BadTexture{R"({"bumpMultiplier": 2})", "materials.floor.bumpMultiplier",
                   "given without a bumpMap"},
        BadTexture{R"({"coverageMap": {"texture": "checker_8x8.png", "channel": 4}})",
                   "materials.floor.coverageMap.channel", "expected an integer in 0..3"},
        BadTexture{R"({"coverageMap": {"texture": "checker_8x8.png", "wrap": "tile"}})",
                   "materials.floor.coverageMap.wrap", "expected one of: repeat"},
        BadTexture{R"({"coverageMap": {"texture": "checker_8x8.png"}, "alphaCutoff": 2})",
                   "materials.floor.alphaCutoff", "in [0, 1]"},
        BadTexture{R"({"alphaCutoff": 0.5})", "materials.floor.alphaCutoff",
                   "given without a coverageMap"},
        BadTexture{R"({"normalmap": {"texture": "checker_8x8.png"}})",
                   "materials.floor.normalmap", "did you mean 'normalMap'?"}));

TEST(JsonTextures, ImagesAreKeptForOtherRanks) {
    SceneFiles kept = SceneFiles::keepingCopies();
    Scene scene =
        parseIn(R"("materials": {"m": {"emission": {"texture": "checker_8x8.png"}}},
        "objects": [{"type": "quad", "material": "m"}])",
                kept);
    ASSERT_EQ(scene.textures.size(), 1u);
    EXPECT_EQ(kept.copies().count(scene.textures[0].path), 1u);
    // A rank given only those bytes parses the same scene.
    Scene again =
        parseIn(R"("materials": {"m": {"emission": {"texture": "checker_8x8.png"}}},
        "objects": [{"type": "quad", "material": "m"}])",
                SceneFiles(SceneFiles::unpack(SceneFiles::pack(kept.copies()))));
    EXPECT_EQ(again.textures.size(), 1u);
}

// --- OBJ and MTL ----------------------------------------------------------------------

TEST(MtlTextures, MapsAndOptions) {
    Scene scene = parseIn(R"("objects": [{"type": "mesh", "file": "maps.obj"}])");
    const Material& m = materialNamed(scene, "maps.obj:mapped");
    const MaterialTextures& t = texturesOf(scene, m);
    ASSERT_TRUE(t.ambient);
    ASSERT_TRUE(t.diffuse);
    ASSERT_TRUE(t.specular);
    ASSERT_TRUE(t.shininess);
    ASSERT_TRUE(t.emission);
    ASSERT_TRUE(t.coverage);
    ASSERT_TRUE(t.bump);
    ASSERT_TRUE(t.normal);
    EXPECT_FALSE(t.transparency || t.baseColor || t.metallicRoughness);
    // Factors are the constants: the MTL multiplies a map by its K.
    expectNear(t.diffuse->factor, Color(0.5f, 0.6f, 0.7f));
    expectNear(t.ambient->factor, Color(0.1f));
    expectNear(t.specular->factor, Color(0.2f));
    expectNear(t.shininess->factor, Color(40.0f));
    expectNear(t.emission->factor, Color(1.0f));
    // -o 0.25 0.5 -s 2 4: s = 2 u + 0.25, t = 4 v + 0.5.
    expectNear(st(*t.diffuse, Vec2(0, 0)), Vec2(0.25f, 0.5f));
    expectNear(st(*t.diffuse, Vec2(1, 1)), Vec2(2.25f, 4.5f));
    expectNear(st(*t.ambient, Vec2(0.3f, 0.7f)), Vec2(0.3f, 0.7f));
    EXPECT_EQ(t.specular->wrapS, TextureWrap::Clamp);  // -clamp on
    EXPECT_EQ(t.diffuse->wrapS, TextureWrap::Repeat);
    EXPECT_FLOAT_EQ(t.bumpMultiplier, 0.5f);
    EXPECT_EQ(t.shininess->channel, 0);
    EXPECT_EQ(t.coverage->channel, 0);
    // Colour maps sRGB, data maps linear: one file, two images.
    ASSERT_EQ(scene.textures.size(), 2u);
    for (const auto* b : {&t.ambient, &t.diffuse, &t.specular, &t.emission})
        EXPECT_EQ(scene.textures[(*b)->image].colorSpace, TextureColorSpace::Srgb);
    for (const auto* b : {&t.shininess, &t.coverage, &t.bump, &t.normal})
        EXPECT_EQ(scene.textures[(*b)->image].colorSpace, TextureColorSpace::Linear);
    EXPECT_EQ(scene.textures[t.diffuse->image].where, "maps.mtl:9: map_Ka");
    EXPECT_EQ(std::filesystem::path(scene.textures[0].path),
              std::filesystem::path(texturesPath("checker_8x8.png")));
}

// Blender's OBJ exporter writes a textured base colour as map_Kd without Kd and a
// textured emission as map_Ke without Ke: the image alone, as Blender reads it back.
TEST(MtlTextures, AMapWithoutItsConstantIsTheImageAlone) {
    Scene scene =
        parseSceneFile(testing::sourcePath("tests/data/blender/textured/obj.json"));
    const MaterialTextures& floor =
        texturesOf(scene, materialNamed(scene, "scene.obj:floor"));
    ASSERT_TRUE(floor.diffuse);
    expectNear(floor.diffuse->factor, Color(1.0f));  // not tinyobj's Kd 0.6
    const MaterialTextures& glow =
        texturesOf(scene, materialNamed(scene, "scene.obj:glow"));
    ASSERT_TRUE(glow.emission);
    expectNear(glow.emission->factor, Color(1.0f));  // not tinyobj's Ke 0
    // A written constant is still the factor (maps.mtl's Kd 0.5 0.6 0.7).
    Scene maps = parseIn(R"("objects": [{"type": "mesh", "file": "maps.obj"}])");
    expectNear(texturesOf(maps, materialNamed(maps, "maps.obj:mapped")).diffuse->factor,
               Color(0.5f, 0.6f, 0.7f));
}

TEST(MtlTextures, MissingMapWarnsAndKeepsTheConstant) {
    Scene scene = parseIn(R"("objects": [{"type": "mesh", "file": "maps.obj"}])");
    const Material& m = materialNamed(scene, "maps.obj:missing");
    EXPECT_FALSE(m.textured());
    expectNear(m.diffuse, Color(0.3f));
    EXPECT_TRUE(hasWarning(scene, "maps.mtl:20: map_Kd: cannot open texture file"));
    EXPECT_TRUE(hasWarning(scene, "no_such_map.png"));
    EXPECT_FALSE(hasWarning(scene, "ignored"));
}

TEST(ObjUvs, VerticesSplitPerTexCoord) {
    Scene scene = parseIn(R"("objects": [{"type": "mesh", "file": "maps.obj"}])");
    const TriangleMesh& mesh = scene.meshes.at(0);
    // 4 (v, vt, vn) of the quad, 3 more for the triangle's other vt.
    ASSERT_EQ(mesh.positions.size(), 7u);
    ASSERT_EQ(mesh.uvSets.size(), 1u);
    ASSERT_EQ(mesh.uvSets[0].size(), 7u);
    for (size_t i = 0; i < 7; ++i) {
        Vec3 p = mesh.positions[i] + Vec3(0, 0, 5);  // relative to the eye
        Vec2 uv = mesh.uvSets[0][i];
        if (i < 4) {
            expectNear(uv, Vec2(p.x + 1.0f, p.y));  // vt = (x + 1, y)
        } else {
            expectNear(uv, Vec2(0.5f, 0.25f));
        }
    }
    const glm::uvec3& third = mesh.triangles[2];
    EXPECT_GE(third.x, 4u);
    EXPECT_GE(third.y, 4u);
    EXPECT_GE(third.z, 4u);
}

TEST(ObjUvs, NoneWithoutTexturedMaterials) {
    Scene scene = parseSceneFile(sourcePath("tests/scene/data/example.json"));
    for (const TriangleMesh& mesh : scene.meshes) EXPECT_TRUE(mesh.uvSets.empty());
    EXPECT_TRUE(scene.textures.empty());
    EXPECT_TRUE(scene.materialTextures.empty());
}

TEST(ObjUvs, TexturedOverrideMaterialReadsVt) {
    Scene scene =
        parseIn(R"("materials": {"m": {"diffuse": {"texture": "checker_8x8.png"}},
                                           "plain": {}},
        "objects": [{"type": "mesh", "file": "checker_quad.obj", "material": "m"},
                    {"type": "mesh", "file": "checker_quad.obj", "material": "plain"}])");
    ASSERT_EQ(scene.meshes.size(), 2u);
    ASSERT_EQ(scene.meshes[0].uvSets.size(), 1u);
    for (size_t i = 0; i < 4; ++i) {
        Vec3 p = scene.meshes[0].positions[i];
        expectNear(scene.meshes[0].uvSets[0][i], Vec2(p.x + 0.5f, p.y + 0.5f));
    }
    EXPECT_TRUE(scene.meshes[1].uvSets.empty());
}

TEST(ObjUvs, CheckerQuadReadsItsMtl) {
    Scene scene = parseIn(R"("objects": [{"type": "mesh", "file": "checker_quad.obj"}])");
    const Material& m = materialNamed(scene, "checker_quad.obj:checker");
    ASSERT_TRUE(texturesOf(scene, m).diffuse);
    ASSERT_EQ(scene.textures.size(), 1u);
    EXPECT_EQ(scene.textures[0].where, "checker_quad.mtl:7: map_Kd");
    EXPECT_EQ(scene.meshes[0].uvSets.at(0).size(), 4u);
}

// --- glTF ------------------------------------------------------------------------------

TEST(GltfTextures, EveryTextureOfAMaterial) {
    const std::string path = sourcePath("tests/data/gltf/material_textures_all.gltf");
    SceneFiles kept = SceneFiles::keepingCopies();
    Scene scene =
        parseIn(R"("objects": [{"type": "gltf", "file": ")" + path + R"("}])", kept);
    EXPECT_TRUE(scene.warnings.empty());
    ASSERT_EQ(scene.meshes.size(), 1u);
    const TriangleMesh& quad = scene.meshes[0];
    // TEXCOORD_0 is (x + 1/2, 1/2 - y) in glTF's v down: stored (x + 1/2, y + 1/2); set 1
    // is set 0 mirrored in u.
    ASSERT_EQ(quad.uvSets.size(), 2u);
    for (size_t i = 0; i < quad.positions.size(); ++i) {
        Vec3 p = quad.positions[i] + Vec3(0, 0, 5);
        expectNear(quad.uvSets[0][i], Vec2(p.x + 0.5f, p.y + 0.5f));
        expectNear(quad.uvSets[1][i], Vec2(0.5f - p.x, p.y + 0.5f));
    }
    const Material& m = scene.materials.at(quad.materialIds[0]);
    const MaterialTextures& t = texturesOf(scene, m);
    ASSERT_TRUE(t.baseColor && t.metallicRoughness && t.normal && t.occlusion &&
                t.emission && t.transparency && t.coverage);
    EXPECT_FALSE(t.ambient || t.diffuse || t.specular || t.shininess || t.bump);
    // Images: the file (sRGB), the data URI and the buffer view (both linear).
    ASSERT_EQ(scene.textures.size(), 3u);
    const TextureImage& file = scene.textures[t.baseColor->image];
    EXPECT_EQ(std::filesystem::path(file.path),
              std::filesystem::path(sourcePath("tests/data/gltf/texture_2x2.png")));
    EXPECT_FALSE(file.bytes);
    EXPECT_EQ(file.colorSpace, TextureColorSpace::Srgb);
    EXPECT_EQ(kept.copies().count(file.path), 1u);  // carried to other ranks
    EXPECT_EQ(t.emission->image, t.baseColor->image);
    EXPECT_EQ(t.transparency->image, t.metallicRoughness->image);
    EXPECT_EQ(t.occlusion->image, t.normal->image);
    for (const auto* b : {&t.metallicRoughness, &t.normal}) {
        const TextureImage& image = scene.textures[(*b)->image];
        EXPECT_TRUE(image.bytes);
        EXPECT_EQ(image.colorSpace, TextureColorSpace::Linear);
    }
    // Factors, sets and samplers.
    expectNear(t.baseColor->factor, Color(0.5f, 0.6f, 0.7f));
    EXPECT_EQ(t.baseColor->wrapS, TextureWrap::Clamp);
    EXPECT_EQ(t.baseColor->wrapT, TextureWrap::Mirror);
    EXPECT_EQ(t.baseColor->uvSet, 0u);
    expectNear(t.metallicRoughness->factor, Color(1.0f, 0.75f, 0.25f));
    EXPECT_EQ(t.metallicRoughness->uvSet, 1u);
    EXPECT_EQ(t.metallicRoughness->wrapS, TextureWrap::Repeat);
    EXPECT_FLOAT_EQ(t.normalScale, 0.5f);
    expectNear(t.emission->factor, m.emission);
    expectNear(m.emission, Color(1.0f, 0.5f, 0.25f));
    expectNear(t.occlusion->factor, Color(1.0f));  // k_a x (1 + strength (R - 1))
    EXPECT_EQ(t.occlusion->channel, 0);
    EXPECT_FLOAT_EQ(t.occlusionStrength, 1.0f);  // glTF's default
    expectNear(t.transparency->factor, Color(0.4f));
    // KHR_texture_transform (offset (1/4, 1/2), rotation pi / 2, scale (2, 3), texCoord
    // 1), in the stored coordinates: (0.1, 0.2) is glTF's (0.1, 0.8) -> scaled (0.2,
    // 2.4) -> rotated (2.4, -0.2) -> offset (2.65, 0.3), stored (2.65, 0.7).
    EXPECT_EQ(t.emission->uvSet, 1u);
    expectNear(st(*t.emission, Vec2(0.1f, 0.2f)), Vec2(2.65f, 0.7f), 1e-5f);
    expectNear(st(*t.baseColor, Vec2(0.1f, 0.2f)), Vec2(0.1f, 0.2f));
    // MASK: the base colour's alpha times the factor's, cut below 0.3.
    EXPECT_EQ(t.coverage->image, t.baseColor->image);
    EXPECT_EQ(t.coverage->channel, 3);
    expectNear(t.coverage->factor, Color(0.8f));
    EXPECT_FLOAT_EQ(t.alphaCutoff, 0.3f);
    EXPECT_FALSE(t.blend);
}

// tests/data/gltf/material_textures_all.gltf with each edit (text, replacement) made,
// written with its files into a folder of its own; the scene of it.
using Edits = std::vector<std::pair<std::string, std::string>>;
Scene editedTexturesAll(const std::string& name, const Edits& edits) {
    const std::string from = sourcePath("tests/data/gltf/");
    std::ifstream in(from + "material_textures_all.gltf");
    std::string text((std::istreambuf_iterator<char>(in)),
                     std::istreambuf_iterator<char>());
    for (const auto& [was, becomes] : edits) {
        size_t at = text.find(was);
        EXPECT_NE(at, std::string::npos) << was;
        if (at != std::string::npos) text.replace(at, was.size(), becomes);
    }
    const std::string folder = testing::outputPath("gltf_" + name) + "/";
    std::filesystem::create_directories(folder);
    for (const char* file : {"material_textures_all.bin", "texture_2x2.png"})
        std::filesystem::copy_file(from + file, folder + file,
                                   std::filesystem::copy_options::overwrite_existing);
    std::ofstream(folder + name + ".gltf") << text;
    return parseIn(R"("objects": [{"type": "gltf", "file": ")" + folder + name +
                   R"(.gltf"}])");
}

const char* const kMask = R"("alphaMode": "MASK")";
const char* const kBaseColorTexture =
    "\"baseColorTexture\": {\n     \"index\": 0\n    },\n";
const char* const kTransmission =
    "\"transmissionFactor\": 0.4,\n     \"transmissionTexture\": {\n      \"index\": 1\n"
    "     }";
const char* const kAlpha = "0.7,\n     0.8\n";  // baseColorFactor's B, A

// BLEND with a base colour texture: K_t = max(transmission, 1 - alpha x texel A) at each
// point, a thin wall that takes the transparent path though its alpha factor is 1 and
// it transmits nothing (its constant K_t 0).
TEST(GltfTextures, BlendWithATextureTransmitsWhereItsAlphaSays) {
    Scene scene =
        editedTexturesAll("blend", {{kMask, R"("alphaMode": "BLEND")"},
                                    {kTransmission, "\"transmissionFactor\": 0.0"},
                                    {kAlpha, "0.7,\n     1.0\n"}});
    ASSERT_EQ(scene.meshes.size(), 1u);
    const Material& m = scene.materials.at(scene.meshes[0].materialIds[0]);
    const MaterialTextures& t = texturesOf(scene, m);
    EXPECT_EQ(m.transparency, 0.0f);
    EXPECT_EQ(m.thin, std::optional<bool>(true));
    ASSERT_TRUE(t.coverage && t.baseColor);
    EXPECT_FALSE(t.transparency);
    EXPECT_TRUE(t.blend);
    EXPECT_EQ(t.coverage->image, t.baseColor->image);
    EXPECT_EQ(t.coverage->channel, 3);
    expectNear(t.coverage->factor, Color(1.0f));
    EXPECT_TRUE(t.transmits());
    EXPECT_TRUE(mayTransmit(m, scene.materialTextures));
    std::vector<uint8_t> thin =
        thinSheetTriangles(scene.meshes[0], scene.materials, scene.materialTextures);
    EXPECT_EQ(thin, std::vector<uint8_t>(2, 1));
    // As written (transmission 0.4 and its texture, alpha 0.8): K_t's constant the larger
    // of 0.4 and 1 - 0.8.
    Scene both =
        editedTexturesAll("blend_transmission", {{kMask, R"("alphaMode": "BLEND")"}});
    const Material& b = both.materials.at(both.meshes.at(0).materialIds[0]);
    EXPECT_FLOAT_EQ(b.transparency, 0.4f);
    expectNear(texturesOf(both, b).coverage->factor, Color(0.8f));
}

// MASK without a base colour texture: the factor's alpha alone, against the cutoff: the
// surface is there, opaque, or (alpha < cutoff) nowhere, its triangles left out.
TEST(GltfTextures, MaskWithoutATextureIsThereOrNowhere) {
    for (const char* cutoff : {"0.3", "0.8", "0.81"}) {
        SCOPED_TRACE(cutoff);
        Scene scene = editedTexturesAll(
            std::string("mask_") + cutoff,
            {{kBaseColorTexture, ""},
             {R"("alphaCutoff": 0.3)", "\"alphaCutoff\": " + std::string(cutoff)}});
        bool there = std::string(cutoff) != "0.81";  // alpha 0.8
        EXPECT_EQ(scene.triangleCount(), there ? 2u : 0u);
        int mapped = 0;  // the glTF's one material (the scene's default besides it)
        for (const Material& m : scene.materials) {
            if (!m.textured()) continue;
            ++mapped;
            EXPECT_FLOAT_EQ(m.transparency, 0.4f);  // the transmission, not the alpha
            EXPECT_FALSE(scene.materialTextures[m.textures].coverage);
        }
        EXPECT_EQ(mapped, 1);
    }
}

// occlusionTexture's strength: occlusion = 1 + strength (R - 1), a number in [0, 1].
TEST(GltfTextures, OcclusionStrengthInZeroToOne) {
    const std::string occlusion = "\"occlusionTexture\": {\n    \"index\": 2\n   }";
    auto withStrength = [&](const std::string& name, const std::string& strength) {
        return editedTexturesAll(
            name, {{occlusion, "\"occlusionTexture\": {\"index\": 2, \"strength\": " +
                                   strength + "}"}});
    };
    Scene scene = withStrength("occlusion", "0.25");
    const MaterialTextures& t =
        texturesOf(scene, scene.materials.at(scene.meshes.at(0).materialIds[0]));
    ASSERT_TRUE(t.occlusion);
    EXPECT_FLOAT_EQ(t.occlusionStrength, 0.25f);
    for (const char* bad : {"1.5", "-0.1"}) {
        try {
            withStrength(
                std::string("occlusion_bad") + (bad[0] == '-' ? "_negative" : ""), bad);
            ADD_FAILURE() << "expected a SceneError for strength " << bad;
        } catch (const SceneError& error) {
            std::string what = error.what();
            EXPECT_NE(what.find("materials[0].occlusionTexture.strength"),
                      std::string::npos)
                << what;
            EXPECT_NE(what.find("expected a number in [0, 1], got " + std::string(bad)),
                      std::string::npos)
                << what;
        }
    }
}

// A sampler's NEAREST magFilter reads the texels' own squares (closest) whatever
// render.textureFilter says; LINEAR, and any minFilter, leave it to the render.
TEST(GltfTextures, NearestMagFilterReadsClosest) {
    Scene scene = editedTexturesAll(
        "filters",
        {{R"("wrapS": 33071,)", "\"magFilter\": 9728,\n   \"wrapS\": 33071,"},
         {"  {}\n ],\n \"textures\"",
          "  {\"magFilter\": 9729, \"minFilter\": 9728}\n ],\n \"textures\""}});
    const MaterialTextures& t =
        texturesOf(scene, scene.materials.at(scene.meshes.at(0).materialIds[0]));
    ASSERT_TRUE(t.baseColor && t.emission && t.metallicRoughness && t.normal);
    EXPECT_EQ(t.baseColor->filter, std::optional<TextureFilter>(TextureFilter::Closest));
    EXPECT_EQ(t.emission->filter, std::optional<TextureFilter>(TextureFilter::Closest));
    EXPECT_FALSE(t.metallicRoughness->filter);  // sampler 1: LINEAR
    EXPECT_FALSE(t.normal->filter);             // no sampler
}

TEST(GltfTextures, UntexturedFilesHaveNoUvs) {
    Scene scene = parseIn(R"("objects": [{"type": "gltf", "file": ")" +
                          sourcePath("tests/data/gltf/quad.gltf") + R"("}])");
    EXPECT_TRUE(scene.textures.empty());
    for (const TriangleMesh& mesh : scene.meshes) EXPECT_TRUE(mesh.uvSets.empty());
}

}  // namespace
}  // namespace illum
