// A scene file to glTF (illum export) and back (the glTF importer): the same scene, and
// the same image within the last bits of the camera's rotation.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <variant>

#include "engine/raycast/render_raycast.h"
#include "engine/scene/gltf_export.h"
#include "engine/scene/gltf_file.h"
#include "engine/scene/gltf_mapping.h"
#include "engine/scene/mesh_lights.h"
#include "engine/scene/quick_look.h"
#include "engine/scene/scene_file.h"
#include "engine/shading/lights.h"
#include "tests/test_support.h"

namespace illum {
namespace {

Scene roundTrip(const Scene& scene, const std::string& name) {
    GltfExport exported = exportGltf(
        scene, name.ends_with(".glb") ? GltfContainer::Binary : GltfContainer::Text);
    std::string path = testing::freshOutputPath(name);
    std::ofstream(path, std::ios::binary) << exported.bytes;
    GltfContents contents;
    Scene back = parseGltfScene(path, SceneFiles(), {}, &contents);
    EXPECT_TRUE(contents.camera);
    // glTF's punctual lights and extras.illum.lights; mesh lights come back as emitting
    // meshes.
    EXPECT_EQ(contents.lights,
              size_t(std::count_if(
                  scene.lights.begin(), scene.lights.end(),
                  [](const Light& l) { return !std::holds_alternative<MeshLight>(l); })));
    return back;
}

// The largest difference of any channel of any pixel, and the mean one.
std::pair<float, double> difference(const Image& a, const Image& b) {
    float largest = 0.0f;
    double sum = 0.0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            Color d = glm::abs(a.at(x, y) - b.at(x, y));
            largest = std::max({largest, d.r, d.g, d.b});
            sum += d.r + d.g + d.b;
        }
    }
    return {largest, sum / (3.0 * a.width() * a.height())};
}

class GltfRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(GltfRoundTrip, RendersAsTheSceneFile) {
    Scene scene =
        parseSceneFile(testing::sourcePath(std::string("scenes/") + GetParam()));
    scene.camera.width = 160;
    scene.camera.height = 120;
    // The .gltf, its buffer in base64, and the .glb must read back alike.
    Scene back = roundTrip(scene, std::string(GetParam()) + ".gltf");
    Scene binary = roundTrip(scene, std::string(GetParam()) + ".glb");
    ASSERT_EQ(binary.meshes.size(), back.meshes.size());
    for (size_t i = 0; i < back.meshes.size(); ++i) {
        EXPECT_EQ(binary.meshes[i].positions, back.meshes[i].positions);
        EXPECT_EQ(binary.meshes[i].normals, back.meshes[i].normals);
    }

    EXPECT_EQ(back.triangleCount(), scene.triangleCount());
    // A mesh of several materials is written as primitives sharing one POSITION and one
    // NORMAL accessor; read back, they share the vertices again.
    ASSERT_EQ(back.meshes.size(), scene.meshes.size());
    for (size_t i = 0; i < scene.meshes.size(); ++i)
        EXPECT_EQ(back.meshes[i].positions.size(), scene.meshes[i].positions.size()) << i;
    EXPECT_EQ(back.camera.width, scene.camera.width);
    EXPECT_EQ(back.camera.height, scene.camera.height);
    EXPECT_FLOAT_EQ(back.camera.fovYDegrees, scene.camera.fovYDegrees);
    EXPECT_EQ(back.ambientIntensity, scene.ambientIntensity);
    EXPECT_EQ(back.settings.maxDepth, scene.settings.maxDepth);
    EXPECT_EQ(back.fog.density, scene.fog.density);
    EXPECT_NEAR(glm::distance(back.worldOrigin, scene.worldOrigin), 0.0, 1e-12);
    ASSERT_EQ(back.lights.size(), scene.lights.size());
    for (size_t i = 0; i < scene.lights.size(); ++i)
        EXPECT_EQ(back.lights[i].index(), scene.lights[i].index()) << "light " << i;

    RenderOptions options;
    Image original = renderRaycast(scene, options).image;
    Image imported = renderRaycast(back, options).image;
    auto [largest, mean] = difference(original, imported);
    // The camera's rotation goes through a quaternion in double and the normals are
    // renormalized: a last bit here and there (measured: 0, 0 and 1.4e-6 at most).
    // With a light with a shape, a point moved by such a bit now and then hashes to other
    // sample offsets (lights.h's stripOffset leaves out only the lowest 8 mantissa
    // bits): that pixel's noise changes (cornell-lamp: 4.4e-4 in one pixel, mean
    // 1.7e-7).
    bool shaped = std::any_of(scene.lights.begin(), scene.lights.end(),
                              [](const Light& light) { return !hasOneSample(light); });
    std::printf("%s: largest difference %g, mean %g\n", GetParam(), largest, mean);
    EXPECT_LT(largest, shaped ? 2e-3f : 1e-4f);
    EXPECT_LT(mean, shaped ? 1e-6 : 1e-7);
}

// Glass boxes refracting (closed media), quads, a directional and a point light; an OBJ
// mesh with its MTL; water in a Cornell box; a Cornell box lit by its lamp, a mesh light
// (its emission and render.emissiveLights come back). Scenes with analytic spheres are
// left out: the export makes them UV spheres.
INSTANTIATE_TEST_SUITE_P(Scenes, GltfRoundTrip,
                         ::testing::Values("glass-slab.json", "cornell-box.json",
                                           "cornell-water.json", "cornell-lamp.json"));

TEST(GltfRoundTrip, KeepsEveryMaterialAndLightValue) {
    Scene scene = parseSceneFile(testing::sourcePath("scenes/default.json"));
    for (size_t m = 1; m < scene.materials.size(); ++m)
        scene.materials[m].emitsLight = m % 2 == 0;  // emitting or not, when it says
    for (Material& material : scene.materials)
        if (material.emitsLight == true) material.emission = Color(0.25f);
    Scene back = roundTrip(scene, "default.gltf");
    // The importer adds materials as primitives use them, after its own default.
    for (const Material& original : scene.materials) {
        auto found = std::find_if(
            back.materials.begin(), back.materials.end(),
            [&](const Material& m) { return m.name.ends_with(":" + original.name); });
        if (found == back.materials.end()) continue;  // no primitive uses it
        EXPECT_EQ(found->diffuse, original.diffuse) << original.name;
        EXPECT_EQ(found->ambient, original.ambient) << original.name;
        EXPECT_EQ(found->specular, original.specular) << original.name;
        EXPECT_EQ(found->shininess, original.shininess) << original.name;
        EXPECT_EQ(found->transparency, original.transparency) << original.name;
        EXPECT_EQ(found->refractiveIndex, original.refractiveIndex) << original.name;
        EXPECT_EQ(found->specularForm, original.specularForm) << original.name;
        EXPECT_EQ(found->reflectance, original.reflectance) << original.name;
        EXPECT_EQ(found->emitsLight, original.emitsLight) << original.name;
    }
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        if (auto* spot = std::get_if<SpotLight>(&scene.lights[i])) {
            const auto& other = std::get<SpotLight>(back.lights[i]);
            EXPECT_NEAR(other.cosCutoff, spot->cosCutoff, 1e-6f);
            EXPECT_EQ(other.angularExponent, spot->angularExponent);
            EXPECT_EQ(other.attenuation.a2, spot->attenuation.a2);
            EXPECT_LT(glm::distance(other.axis, spot->axis), 1e-6f);
            EXPECT_LT(glm::distance(other.position, spot->position), 1e-5f);
            EXPECT_LT(glm::distance(other.intensity, spot->intensity), 1e-6f);
        }
    }
}

// Every kind of glTF light, coloured, with illum's intensities, and emission below and
// above 1: written in candela and lux (I_i 683 pi) and read back to the same floats, and
// the same image.
TEST(GltfRoundTrip, KeepsLightIntensitiesAndEmission) {
    const std::string text = R"({
      "camera": { "eye": [0, 2, 5], "lookAt": [0, 0.5, 0], "fovY": 45,
                  "width": 96, "height": 72 },
      "lights": [
        { "type": "point", "intensity": [2.7, 1.3, 0.41], "position": [1, 3, 2] },
        { "type": "directional", "intensity": [0.3, 0.35, 0.5],
          "direction": [0.3, -1, -0.4] },
        { "type": "spot", "intensity": [4.1, 4.1, 3.3], "position": [-1.5, 3, 1],
          "axis": [0.4, -1, -0.3], "cutoff": 35, "exponent": 6 }
      ],
      "materials": {
        "floor": { "diffuse": [0.6, 0.6, 0.6], "specular": 0 },
        "glow": { "diffuse": [0.1, 0.1, 0.1], "emission": [0.7, 0.4, 0.2] },
        "lamp": { "diffuse": [0, 0, 0], "emission": [3.5, 2.25, 1] }
      },
      "objects": [
        { "type": "quad", "size": [8, 8], "material": "floor" },
        { "type": "box", "size": [1, 1, 1], "material": "glow",
          "transform": { "translate": [-0.8, 0.5, 0] } },
        { "type": "tessellatedSphere", "center": [0.9, 0.5, 0.3], "radius": 0.5,
          "segments": 24, "material": "lamp" }
      ]
    })";
    Scene scene = parseSceneText(text, "lights.json");
    GltfExport exported = exportGltf(scene, GltfContainer::Text);
    // The file's numbers are photometric: the largest component times 683 pi.
    nlohmann::json gltf = nlohmann::json::parse(exported.bytes);
    const auto& lights = gltf["extensions"]["KHR_lights_punctual"]["lights"];
    ASSERT_EQ(lights.size(), 3u);
    EXPECT_NEAR(double(lights[0]["intensity"]), 2.7f * kLumensPerWatt * 3.14159265358979,
                1e-9);
    EXPECT_EQ(lights[1]["type"], "directional");
    EXPECT_NEAR(double(lights[1]["intensity"]), 0.5 * kLumensPerWatt * 3.14159265358979,
                1e-9);

    Scene back = roundTrip(scene, "lights.glb");
    ASSERT_EQ(back.lights.size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
        Color original = oneSampleIntensity(scene.lights[i]);
        Color read = oneSampleIntensity(back.lights[i]);
        float largest = std::max({original.r, original.g, original.b});
        EXPECT_EQ(std::max({read.r, read.g, read.b}), largest) << "light " << i;
        EXPECT_LT(glm::distance(read, original), 1e-6f * largest) << "light " << i;
    }
    // Without illum's extras the emission is read from emissiveFactor and the strength.
    for (auto& material : gltf["materials"]) material.erase("extras");
    std::string path = testing::freshOutputPath("lights-plain.gltf");
    std::ofstream(path, std::ios::binary) << gltf.dump();
    Scene plain = parseGltfScene(path);
    auto emission = [](const Scene& s, const std::string& name) {
        for (const Material& m : s.materials)
            if (m.name.ends_with(name)) return m.emission;
        ADD_FAILURE() << "no material " << name;
        return Color(0.0f);
    };
    EXPECT_LT(glm::distance(emission(plain, ":glow"), Color(0.7f, 0.4f, 0.2f)), 1e-6f);
    EXPECT_LT(glm::distance(emission(plain, ":lamp"), Color(3.5f, 2.25f, 1.0f)), 1e-6f);

    RenderOptions options;
    auto [largest, mean] = difference(renderRaycast(scene, options).image,
                                      renderRaycast(back, options).image);
    // The camera's rotation, and each light's colour normalized and scaled back: a last
    // bit here and there (measured: 2.4e-6 at most, 8.6e-8 on average).
    std::printf("lights and emission: largest difference %g, mean %g\n", largest, mean);
    EXPECT_LT(largest, 1e-4f);
    EXPECT_LT(mean, 1e-6);
}

// Every light with a shape, over meshes only (the export makes analytic spheres UV
// spheres).
const char* kShapedLightsScene = R"({
  "camera": { "eye": [0, 2.2, 5], "lookAt": [0, 0.6, 0], "fovY": 50,
              "width": 64, "height": 48 },
  "render": { "shadows": true },
  "lights": [
    { "type": "point", "intensity": 0.4, "position": [2, 3, 2] },
    { "type": "quad", "corner": [-2.5, 2.2, -0.5], "edge1": [0, 0, 1.2],
      "edge2": [0.8, 0.2, 0], "intensity": [1.6, 1.5, 1.3], "samples": 64 },
    { "type": "disc", "center": [2, 2, -0.5], "normal": [-0.6, -0.8, 0], "radius": 0.4,
      "intensity": [1.2, 1.4, 2], "samples": 64, "exponent": 2 },
    { "type": "sphere", "center": [0.3, 2.4, -1.2], "radius": 0.25,
      "intensity": [3, 2, 1], "samples": "auto", "errorTarget": 0.05 },
    { "type": "strip", "points": [[-1.5, 0.05, 1], [1.5, 0.05, 1]], "radius": 0.02,
      "intensity": [[0.5, 0.2, 0.1], [0.1, 0.2, 0.5]], "samples": 8 },
    { "type": "environment", "intensity": [0.05, 0.06, 0.08], "samples": 16,
      "castShadows": false }
  ],
  "materials": {
    "floor": { "diffuse": 0.7, "specular": 0.1, "shininess": 20 },
    "box": { "diffuse": [0.6, 0.5, 0.4], "specular": 0.3, "shininess": 60 }
  },
  "objects": [
    { "type": "quad", "size": [8, 8], "material": "floor" },
    { "type": "box", "size": [0.8, 0.8, 0.8], "material": "box",
      "transform": { "rotate": [0, 25, 0], "translate": [0, 0.4, 0] } }
  ]
})";

// Strip, quad, disc, sphere and environment lights come back from extras.illum.lights
// with every value, in the file's order among themselves, and render as before; the
// emitting meshes written for other readers are left out.
TEST(GltfRoundTrip, KeepsLightsWithAShape) {
    Scene scene = parseSceneText(kShapedLightsScene, "shaped.json");
    GltfExport exported = exportGltf(scene, GltfContainer::Text);
    // One warning, for the strip and the sky, which only illum reads.
    ASSERT_EQ(exported.warnings.size(), 1u);
    EXPECT_NE(exported.warnings[0].find("2 lights (strip or environment"),
              std::string::npos);
    for (const char* name : {"shaped.gltf", "shaped.glb"}) {
        Scene back = roundTrip(scene, name);
        ASSERT_EQ(back.lights.size(), scene.lights.size()) << name;
        for (size_t i = 0; i < scene.lights.size(); ++i)
            EXPECT_EQ(back.lights[i].index(), scene.lights[i].index()) << "light " << i;
        EXPECT_EQ(back.meshes.size(), scene.meshes.size());
        EXPECT_EQ(back.background, scene.background);
        const auto& quad = std::get<QuadLight>(scene.lights[1]);
        const auto& quadBack = std::get<QuadLight>(back.lights[1]);
        EXPECT_EQ(quadBack.corner, quad.corner);
        EXPECT_EQ(quadBack.edge1, quad.edge1);
        EXPECT_EQ(quadBack.edge2, quad.edge2);
        EXPECT_EQ(quadBack.intensity, quad.intensity);
        EXPECT_EQ(quadBack.samples, quad.samples);
        const auto& disc = std::get<DiscLight>(back.lights[2]);
        EXPECT_EQ(disc.exponent, 2.0f);
        EXPECT_EQ(disc.radius, std::get<DiscLight>(scene.lights[2]).radius);
        const auto& sphere = std::get<SphereLight>(back.lights[3]);
        EXPECT_EQ(sphere.samples, 0);  // auto
        EXPECT_EQ(sphere.errorTarget, 0.05f);
        const auto& strip = std::get<StripLight>(back.lights[4]);
        EXPECT_EQ(strip.intensity, std::get<StripLight>(scene.lights[4]).intensity);
        EXPECT_EQ(strip.samples, 8);
        const auto& sky = std::get<EnvironmentLight>(back.lights[5]);
        EXPECT_EQ(sky.castShadows, std::optional<bool>(false));
        // `illum render shaped.glb` lights it with them, not with the quick look's rig.
        QuickLookContents looked;
        Scene quickLook =
            loadQuickLook(testing::outputPath(name), SceneFiles(), {}, &looked);
        EXPECT_FALSE(looked.rig);
        EXPECT_EQ(quickLook.lights.size(), scene.lights.size());

        RenderOptions options;
        Image original = renderRaycast(scene, options).image;
        Image imported = renderRaycast(back, options).image;
        auto [largest, mean] = difference(original, imported);
        // The camera's rotation moves a hit point by a last bit now and then, and that
        // pixel's samples hash to other offsets: its noise changes, and only its
        // (measured: 13 of 3072 pixels, by 0.011 at most, at 8 to 64 samples).
        int moved = 0;
        for (int y = 0; y < original.height(); ++y) {
            for (int x = 0; x < original.width(); ++x) {
                Color d = glm::abs(original.at(x, y) - imported.at(x, y));
                moved += std::max({d.r, d.g, d.b}) > 1e-5f;
            }
        }
        std::printf("%s: %d pixels moved, largest difference %g, mean %g\n", name, moved,
                    largest, mean);
        EXPECT_LT(moved, original.width() * original.height() / 100);
        EXPECT_LT(largest, 0.05f);
        EXPECT_LT(mean, 5e-5);
    }
}

// A glTF reader that knows nothing of illum's extras sees each quad, disc and sphere
// light as an emitting mesh of radiance pi I, and lights with it as Cycles would (here,
// illum's own mesh lights): the image matches the scene's with its lights.
TEST(GltfRoundTrip, OtherReadersLightWithTheEmittingMeshes) {
    Scene scene = parseSceneText(kShapedLightsScene, "shaped.json");
    // The surfaces emit on both sides, as Blender's emission shader does, and as
    // Lambertian emitters: keep the lights that match that (two-sided, exponent 1), and
    // leave out the strip and the sky, which are no meshes.
    std::get<QuadLight>(scene.lights[1]).twoSided = true;
    std::get<DiscLight>(scene.lights[2]).twoSided = true;
    std::get<DiscLight>(scene.lights[2]).exponent = 1.0f;
    scene.lights.resize(4);
    // Without extras a punctual light has glTF's inverse square; this one had none.
    scene.lights.erase(scene.lights.begin());
    scene.background = Color(0.0f);  // the sky's, which is left out
    for (Light& light : scene.lights) setShapeSampling(light, 256, std::nullopt);
    nlohmann::json gltf =
        nlohmann::json::parse(exportGltf(scene, GltfContainer::Text).bytes);
    // The lights and the surfaces' marks go; the materials' extras stay, so that only
    // the lights are read otherwise.
    gltf.erase("extras");
    for (auto& node : gltf["nodes"]) node.erase("extras");
    std::string path = testing::freshOutputPath("shaped-plain.gltf");
    std::ofstream(path, std::ios::binary) << gltf.dump();
    Scene plain = parseGltfScene(path);
    plain.camera.width = scene.camera.width;
    plain.camera.height = scene.camera.height;
    plain.settings.emissiveLights = true;
    syncMeshLights(plain);
    ASSERT_EQ(plain.lights.size(), 3u);  // three mesh lights
    for (size_t i = 0; i < 3; ++i) {
        ASSERT_TRUE(std::holds_alternative<MeshLight>(plain.lights[i]));
        setShapeSampling(plain.lights[i], 256, std::nullopt);
    }
    RenderOptions options;
    Image original = renderRaycast(scene, options).image;
    Image seen = renderRaycast(plain, options).image;
    // Compared by 8 x 8 blocks: the two sample their lights differently.
    double worst = 0.0;
    for (int by = 0; by < original.height(); by += 8) {
        for (int bx = 0; bx < original.width(); bx += 8) {
            Color a(0.0f), b(0.0f);
            for (int y = by; y < by + 8; ++y)
                for (int x = bx; x < bx + 8; ++x)
                    a += original.at(x, y), b += seen.at(x, y);
            double lum = a.r + a.g + a.b, other = b.r + b.g + b.b;
            if (lum > 0.0) worst = std::max(worst, std::abs(other / lum - 1.0));
        }
    }
    // Measured: 0.6% (the fan's and the UV sphere's areas, and the noise).
    std::printf("emitting meshes against lights: worst 8x8 block %.4f\n", worst);
    EXPECT_LT(worst, 0.015);
}

}  // namespace
}  // namespace illum
