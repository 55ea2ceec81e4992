// Rendering only what a scene uses (engine/core/model_features.h). That a build without
// a feature the scene does not use renders the same bytes, and one without a feature it
// uses does not, is bench/feature_cost.py's check (its bench-only builds); here, that
// its example scenes use and leave out every feature between them, and that a skipped
// computation is exactly the one it stands for.

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "engine/raycast/embree_scene.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "tests/test_support.h"
#include "tools/scene_features.h"

namespace illum {
namespace {

using testing::sameBytes;

Scene smallScene(const std::string& name, ShadingMode shading) {
    Scene scene = parseSceneFile(testing::sourcePath("scenes/" + name + ".json"));
    scene.camera.width = 96;
    scene.camera.height = 64;
    scene.settings.samplesPerPixel = 1;
    scene.settings.shading = shading;
    return scene;
}

// The scenes of bench_features.cpp's --example-scenes.
TEST(ModelFeaturePaths, ExampleScenesCoverEveryFeatureBothWays) {
    uint32_t usedSomewhere = 0, unusedSomewhere = 0;
    for (const char* name : {"bunny", "attenuation-row", "spotlight-stage",
                             "glass-sphere-fog", "fog-density-0.2", "water-tank",
                             "default", "cornell-sphere", "strip-soft-shadow"}) {
        for (ShadingMode shading : {ShadingMode::Phong, ShadingMode::Gouraud}) {
            uint32_t used = sceneFeatures(smallScene(name, shading)).usedModelFeatures();
            usedSomewhere |= used;
            unusedSomewhere |= ~used & kAllModelFeatures;
        }
    }
    EXPECT_EQ(usedSomewhere, kAllModelFeatures);
    EXPECT_EQ(unusedSomewhere, kAllModelFeatures);
}

// A light with a0 = 1, a1 = a2 = 0 skips f_rad. The arithmetic would give exactly 1, so
// skipping it changes nothing: a2 = 1e-30 takes the attenuated loop, and its f_rad
// rounds to 1 at these distances. a0 = 2 halves the light's term.
TEST(ModelFeaturePaths, SkippedAttenuationIsExactlyUnitAttenuation) {
    Scene scene = smallScene("bunny", ShadingMode::Phong);
    auto attenuateAll = [&](Attenuation attenuation) {
        for (Light& light : scene.lights)
            std::get<PointLight>(light).attenuation = attenuation;
        ASSERT_EQ(sceneFeatures(scene).attenuatedLights,
                  attenuation.isNone() ? 0u : scene.lights.size());
    };
    EmbreeScene embree(scene);
    attenuateAll(Attenuation{});
    Image skipped = renderRaycast(scene, embree).image;
    attenuateAll(Attenuation{1.0f, 0.0f, 1e-30f});
    EXPECT_TRUE(sameBytes(skipped, renderRaycast(scene, embree).image));
    attenuateAll(Attenuation{2.0f, 0.0f, 0.0f});
    EXPECT_FALSE(sameBytes(skipped, renderRaycast(scene, embree).image));
}

}  // namespace
}  // namespace illum
