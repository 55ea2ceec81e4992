// Mirror reflection (a material's reflectance k_r) and Fresnel: what the mirror ray sees,
// exactly; the reflectance of a glass slab at normal incidence against its closed form;
// and R + T = 1 through the whole engine.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"

namespace illum {
namespace {

Material black() {
    Material m;
    m.ambient = m.diffuse = m.specular = Color(0.0f);
    return m;
}

Material glowing(Color emission) {
    Material m = black();
    m.emission = emission;
    return m;
}

TriangleMesh moved(TriangleMesh mesh, const Vec3& by) {
    for (Vec3& p : mesh.positions) p += by;
    return mesh;
}

// A mirror floor (y = 0, k_r = 1, nothing else) under a glowing square at height 2,
// seen from the side: each floor pixel shows the square or the background, as its
// mirror ray goes.
TEST(Reflection, APerfectMirrorShowsExactlyWhatItsMirrorRaySees) {
    Scene scene;
    scene.camera =
        CameraSettings{Vec3(0, 1, 6), Vec3(0, 0, 0), Vec3(0, 1, 0), 50.0f, 96, 72};
    scene.background = Color(0.1f, 0.2f, 0.3f);
    Material mirror = black();
    mirror.reflectance = Color(1.0f);
    scene.materials = {mirror, glowing(Color(0.9f, 0.6f, 0.3f))};
    scene.meshes.push_back(makeQuad(Vec2(40.0f), 0));
    TriangleMesh square = moved(makeQuad(Vec2(2.0f), 1), Vec3(0, 2, 0));
    scene.meshes.push_back(square);
    RenderOptions options;
    options.ids = true;
    RenderResult result = renderRaycast(scene, options);
    Camera camera(scene.camera, scene.camera.width, scene.camera.height);
    int onSquare = 0, onBackground = 0;
    for (int y = 0; y < scene.camera.height; ++y) {
        for (int x = 0; x < scene.camera.width; ++x) {
            size_t pixel = size_t(y) * size_t(scene.camera.width) + size_t(x);
            if (result.primitiveIds[pixel] >= 2) continue;  // not the floor
            Ray ray = camera.primaryRay(x + 0.5f, y + 0.5f);
            Vec3 hit = ray.at(-ray.origin.y / ray.direction.y);
            Vec3 up(ray.direction.x, -ray.direction.y, ray.direction.z);
            Vec3 atSquare = hit + (2.0f / up.y) * up;
            float edge = std::max(std::abs(atSquare.x), std::abs(atSquare.z));
            Color seen = result.image.at(x, y);
            if (edge < 0.97f) {
                EXPECT_NEAR(seen.r, 0.9f, 1e-6f) << x << ", " << y;
                EXPECT_NEAR(seen.b, 0.3f, 1e-6f) << x << ", " << y;
                ++onSquare;
            } else if (edge > 1.03f) {
                EXPECT_EQ(seen, scene.background) << x << ", " << y;
                ++onBackground;
            }
        }
    }
    EXPECT_GT(onSquare, 30);
    EXPECT_GT(onBackground, 300);
    EXPECT_GT(result.stats.secondaryRays, 0u);
}

// A glass slab (n = 1.5, K_t = 1, no shading of its own) straight in front of the eye,
// black behind it, and a glowing wall behind the eye. The centre pixel sees the wall
// reflected by the slab: with Fresnel F = ((n - 1) / (n + 1))^2 = 0.04 at each face and
// the light bouncing between them, R = F + (1 - F)^2 F / (1 - F^2) = 2F / (1 + F).
Scene slabScene(FresnelMode fresnel, Color background) {
    Scene scene;
    scene.camera =
        CameraSettings{Vec3(0, 0, 5), Vec3(0, 0, 0), Vec3(0, 1, 0), 30.0f, 33, 33};
    scene.background = background;
    Material glass = black();
    glass.transparency = 1.0f;
    glass.refractiveIndex = 1.5f;
    glass.fresnel = fresnel;
    scene.materials = {glass, glowing(Color(1.0f))};
    scene.meshes.push_back(makeBox(Vec3(6, 6, 1), 0));
    TriangleMesh wall = makeQuad(Vec2(100.0f), 1);
    for (Vec3& p : wall.positions) p = Vec3(p.x, p.z, 10.0f);  // the plane z = 10
    scene.meshes.push_back(wall);
    scene.settings.maxDepth = 16;
    return scene;
}

TEST(Fresnel, AGlassSlabReflectsTwoFOverOnePlusF) {
    float f = 0.04f;
    double expected = 2.0 * f / (1.0 + f);
    for (FresnelMode mode : {FresnelMode::Exact, FresnelMode::Schlick}) {
        Scene scene = slabScene(mode, Color(0.0f));
        Color centre = renderRaycast(scene).image.at(16, 16);
        EXPECT_NEAR(centre.g, expected, 2e-4) << int(mode);
    }
    // Off: the chapter's K_t blend, no reflection at all.
    EXPECT_EQ(renderRaycast(slabScene(FresnelMode::Off, Color(0.0f))).image.at(16, 16),
              Color(0.0f));
}

TEST(Fresnel, ReflectedAndTransmittedAddUpToOne) {
    // The wall behind the eye and the background both glow 1: whatever the split between
    // the mirror and the transmitted rays, every path ends on 1.
    for (FresnelMode mode : {FresnelMode::Exact, FresnelMode::Schlick}) {
        RenderResult result = renderRaycast(slabScene(mode, Color(1.0f)));
        for (const Color& pixel : result.image.pixels()) {
            EXPECT_NEAR(pixel.r, 1.0f, 1e-4f);
            EXPECT_NEAR(pixel.g, 1.0f, 1e-4f);
        }
    }
}

TEST(AdcBailout, ZeroTracesEveryRayAndAThresholdLeavesOutTheFaintOnes) {
    Scene scene = slabScene(FresnelMode::Exact, Color(0.0f));
    RenderResult exact = renderRaycast(scene);
    EXPECT_EQ(exact.stats.bailouts, 0u);
    // Each reflection off the slab weighs K_t F = 0.04 in the pixel: a bailout of 0.05
    // leaves them out, and what the mirror ray would have seen (the wall) is gone.
    scene.settings.adcBailout = 0.05f;
    RenderResult cut = renderRaycast(scene);
    EXPECT_GT(cut.stats.bailouts, 0u);
    EXPECT_LT(cut.stats.secondaryRays, exact.stats.secondaryRays);
    EXPECT_NEAR(cut.image.at(16, 16).g, 0.0f, 1e-6f);
    EXPECT_GT(exact.image.at(16, 16).g, 0.07f);
    // Below every weight on the way, it changes nothing.
    scene.settings.adcBailout = 1e-30f;  // 0.04^16 (maxDepth 16) is 4e-23
    EXPECT_EQ(renderRaycast(scene).image.pixels(), exact.image.pixels());
}

TEST(Reflection, MaterialsAndRenderSpellReflectanceAndFresnel) {
    Scene scene = parseSceneText(R"({
        "camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0]},
        "render": {"fresnel": "exact", "adcBailout": 0.004},
        "materials": {"chrome": {"reflectance": [0.9, 0.9, 0.8], "fresnel": "schlick"}}})",
                                 "mirror.json");
    EXPECT_EQ(scene.settings.fresnel, FresnelMode::Exact);
    EXPECT_FLOAT_EQ(scene.settings.adcBailout, 0.004f);
    EXPECT_EQ(scene.materials[1].reflectance, Color(0.9f, 0.9f, 0.8f));
    EXPECT_EQ(scene.materials[1].fresnel, FresnelMode::Schlick);
    EXPECT_THROW(parseSceneText(R"({"camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0]},
        "materials": {"bad": {"reflectance": 1.5}}})",
                                "bad.json"),
                 SceneError);
}

// With Fresnel on, a transparent material's mirror weight is F: its reflectance k_r is
// not used (docs/scene-format.md), in the image, and the parser warns about it.
TEST(Fresnel, ATransparentMaterialsReflectanceIsNotUsedAndTheParserSaysSo) {
    for (FresnelMode mode : {FresnelMode::Exact, FresnelMode::Schlick}) {
        Scene plain = slabScene(mode, Color(0.0f));
        Scene withReflectance = plain;
        withReflectance.materials[0].reflectance = Color(0.8f, 0.5f, 0.2f);
        EXPECT_EQ(renderRaycast(withReflectance).image.pixels(),
                  renderRaycast(plain).image.pixels())
            << int(mode);
    }
    // Fresnel off, k_r adds the mirror ray: the reflectance shows.
    Scene off = slabScene(FresnelMode::Off, Color(0.0f));
    Scene offWithReflectance = off;
    offWithReflectance.materials[0].reflectance = Color(0.5f);
    EXPECT_NE(renderRaycast(offWithReflectance).image.pixels(),
              renderRaycast(off).image.pixels());

    auto warnings = [](const std::string& render, const std::string& material) {
        Scene scene =
            parseSceneText(R"({"camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0]},
            "render": {)" + render +
                               R"(}, "materials": {"glass": {)" + material + "}}}",
                           "glass.json");
        return scene.warnings;
    };
    const std::vector<std::string> unused{
        "material 'glass': its reflectance is not used: with Fresnel on, a transparent "
        "material's mirror ray is weighted by the Fresnel reflectance of its interface"};
    const std::string glass = R"("transparency": 0.9, "reflectance": [0.5, 0.5, 0.5])";
    EXPECT_EQ(warnings("", glass + R"(, "fresnel": "schlick")"), unused);
    EXPECT_EQ(warnings(R"("fresnel": "exact")", glass), unused);  // render.fresnel
    EXPECT_TRUE(warnings("", glass).empty());                     // Fresnel off
    EXPECT_TRUE(
        warnings(R"("fresnel": "off")", glass + R"(, "fresnel": "exact")").empty());
    EXPECT_TRUE(warnings("", R"("reflectance": [0.5, 0.5, 0.5], "fresnel": "exact")")
                    .empty());  // opaque: Schlick's curve from F0 = k_r
    EXPECT_TRUE(warnings("", R"("transparency": 0.9, "fresnel": "exact")").empty());
}

}  // namespace
}  // namespace illum
