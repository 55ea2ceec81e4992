// The scene file's normalMap and bumpMap (docs/scene-format.md, Textures) shade as the
// MTL's norm and bump do: one OBJ quad, with its MTL material or with a JSON material of
// the same constants, maps and options, rendered through the texture plugin, gives the
// same bytes in both paths; and the map changes the shading against the material
// without it. (The scene file's coverageMap against map_d: cutout_test.cpp.)

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "engine/image/image_io.h"
#include "engine/raster/render_raster.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "engine/scene/scene_files.h"
#include "engine/texture/texture_lookup.h"
#include "tests/test_support.h"

namespace illum {
namespace {

// The MTL's constants, and the same in the scene file.
const char* kMtlConstants =
    "Ka 0.1 0.1 0.1\nKd 0.7 0.7 0.7\nKs 0.3 0.3 0.3\nNs 30\nillum 2\n";
const char* kJsonConstants =
    R"("ambient": 0.1, "diffuse": 0.7, "specular": 0.3, "shininess": 30)";

// One test's folder of files: waves.png, a tangent-space normal map leaning along s,
// n ~ (0.8 sin 2 pi s, 0, 1) stored as (n + 1) / 2; height.png, the height 0.5 + 0.5
// cos(2 pi s) in every channel (both written by illum's own PNG writer); maps.mtl's
// materials "normal" and "bump" of kMtlConstants reading them; normal.obj and bump.obj,
// a quad facing +z with one of them; quad.obj, the quad without a material.
std::string writeFiles(const std::string& name) {
    std::string folder = testing::outputPath("surface-maps-" + name) + "/";
    std::filesystem::create_directories(folder);
    Image waves(32, 4), height(32, 4);
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 32; ++x) {
            float s = (float(x) + 0.5f) / 32.0f;
            Vec3 n = glm::normalize(Vec3(0.8f * std::sin(2.0f * kPi * s), 0.0f, 1.0f));
            waves.at(x, y) = Color((n + 1.0f) / 2.0f);
            height.at(x, y) = Color(0.5f + 0.5f * std::cos(2.0f * kPi * s));
        }
    }
    writeImage(folder + "waves.png", waves, WriteOptions{});
    writeImage(folder + "height.png", height, WriteOptions{});
    auto write = [&](const std::string& file, const std::string& text) {
        std::ofstream(folder + file) << text;
    };
    // -o and -s with all three numbers, as docs/scene-format.md advises; the bump map
    // clamped past s = 1, over half the quad.
    write("maps.mtl", std::string("newmtl normal\n") + kMtlConstants +
                          "norm -bm 0.6 -o 0.25 0 0 -s 2 1 1 waves.png\nnewmtl bump\n" +
                          kMtlConstants +
                          "bump -bm 0.05 -s 2 1 1 -clamp on height.png\n");
    const std::string quad =
        "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
        "vn 0 0 1\n";
    const std::string faces = "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
    write("normal.obj", "mtllib maps.mtl\n" + quad + "usemtl normal\n" + faces);
    write("bump.obj", "mtllib maps.mtl\n" + quad + "usemtl bump\n" + faces);
    write("quad.obj", quad + faces);
    return folder;
}

// The quad seen at an angle, lit by a point light, Phong shaded (where normal and bump
// maps apply); `object` the quad's entry, `material` the scene file's "m".
Scene quadScene(const std::string& folder, const std::string& object,
                const std::string& material) {
    std::ofstream(folder + "scene.json") << R"({
        "camera": {"eye": [0.5, -1.5, 3], "lookAt": [0, 0, 0], "up": [0, 1, 0],
                   "fovY": 50, "width": 96, "height": 72},
        "ambient": 0.2, "render": {"shading": "phong"},
        "lights": [{"type": "point", "position": [1.5, 1, 2]}],
        "materials": {"m": {)" + material + R"(}},
        "objects": [)" + object + "]}";
    return parseSceneFile(folder + "scene.json");
}

Image render(const Scene& scene, bool raster) {
    std::unique_ptr<TextureLookup> lookup =
        openTextures(scene, SceneFiles(), TextureOptions{TextureFilter::Bilinear, 16});
    RenderOptions options;
    options.textures = lookup.get();
    if (raster) return renderRaster(scene, RasterOptions{options}).image;
    return renderRaycast(scene, options).image;
}

// The MTL's material `mtlMaterial` and the scene file's `jsonMaps` on the same quad: the
// same bytes, and at least a quarter of the quad's pixels unlike the constants' alone.
void expectJsonShadesAsMtl(const std::string& mtlMaterial, const std::string& jsonMaps) {
    std::string folder = writeFiles(mtlMaterial);
    const std::string quad = R"({"type": "mesh", "file": "quad.obj", "material": "m"})";
    Scene mtl = quadScene(
        folder, R"({"type": "mesh", "file": ")" + mtlMaterial + R"(.obj"})", "");
    Scene json = quadScene(folder, quad, std::string(kJsonConstants) + ", " + jsonMaps);
    Scene plain = quadScene(folder, quad, kJsonConstants);
    ASSERT_EQ(json.textures.size(), 1u);
    ASSERT_TRUE(plain.textures.empty());
    for (bool raster : {false, true}) {
        SCOPED_TRACE(raster ? "raster" : "ray cast");
        Image fromJson = render(json, raster), fromMtl = render(mtl, raster);
        Image constants = render(plain, raster);
        ASSERT_TRUE(testing::allFinite(fromJson));
        int changed = 0, quadPixels = 0;
        for (int y = 0; y < fromJson.height(); ++y) {
            for (int x = 0; x < fromJson.width(); ++x) {
                ASSERT_EQ(fromJson.at(x, y), fromMtl.at(x, y)) << x << ", " << y;
                changed += fromJson.at(x, y) != constants.at(x, y);
                quadPixels += constants.at(x, y) != plain.background;
            }
        }
        EXPECT_GT(quadPixels, fromJson.width() * fromJson.height() / 4);
        EXPECT_GT(changed, quadPixels / 4);
    }
}

TEST(SurfaceMaps, JsonNormalMapShadesAsMtlNorm) {
    expectJsonShadesAsMtl(
        "normal",
        R"("normalMap": {"texture": "waves.png", "scale": [2, 1], "offset": [0.25, 0]},
            "normalScale": 0.6)");
}

TEST(SurfaceMaps, JsonBumpMapShadesAsMtlBump) {
    expectJsonShadesAsMtl(
        "bump",
        R"("bumpMap": {"texture": "height.png", "scale": [2, 1], "wrap": "clamp"},
            "bumpMultiplier": 0.05)");
}

}  // namespace
}  // namespace illum
