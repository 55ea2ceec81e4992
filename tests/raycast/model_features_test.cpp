// Rendering only what a scene uses (engine/core/model_features.h): on every example
// scene, a path compiled without a feature the scene does not use renders the same
// bytes as the full renderer, and one compiled without a feature the scene uses does
// not (so the feature really is out of that path, and the first check means something).

#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>
#include <string>

#include "engine/raycast/embree_scene.h"
#include "engine/raycast/feature_paths.h"
#include "engine/raycast/render_raycast.h"
#include "engine/scene/scene_file.h"
#include "engine/shading/phong_lanes.h"
#include "tests/test_support.h"
#include "tools/scene_features.h"

namespace illum {
namespace {

struct FeatureCase {
    ModelFeature feature;
    const char* name;
};

const FeatureCase kFeatures[] = {{kSpotCones, "spot cones"},
                                 {kRadialAttenuation, "radial attenuation"},
                                 {kFog, "fog"},
                                 {kTransmission, "transmission"},
                                 {kVertexShading, "vertex shading"},
                                 {kShadows, "shadows"},
                                 {kMirrorReflection, "mirror reflection and Fresnel"},
                                 {kStripLights, "strip lights"}};

bool sameBytes(const Image& a, const Image& b) {
    return a.width() == b.width() && a.height() == b.height() &&
           std::memcmp(a.pixels().data(), b.pixels().data(),
                       a.pixels().size() * sizeof(a.pixels()[0])) == 0;
}

Scene smallScene(const std::string& name, ShadingMode shading) {
    Scene scene = parseSceneFile(testing::sourcePath("scenes/" + name + ".json"));
    scene.camera.width = 96;
    scene.camera.height = 64;
    scene.settings.samplesPerPixel = 1;
    scene.settings.shading = shading;
    return scene;
}

#if ILLUM_FEATURE_PATHS  // the paths without a feature: built with the benchmarks
class ModelFeaturePaths : public ::testing::TestWithParam<const char*> {};

TEST_P(ModelFeaturePaths, LeavingOutAnUnusedFeatureChangesNoByte) {
    for (ShadingMode shading : {ShadingMode::Phong, ShadingMode::Gouraud}) {
        Scene scene = smallScene(GetParam(), shading);
        uint32_t used = sceneFeatures(scene).usedModelFeatures();
        EmbreeScene embree(scene);
        Image full = renderRaycast(scene, embree).image;
        for (const FeatureCase& c : kFeatures) {
            Image without = renderRaycastWithFeatures(scene, embree, {},
                                                      kAllModelFeatures & ~c.feature)
                                .image;
            bool uses = (used & c.feature) != 0;
            // Spot cones and attenuation are left out of the lane core only: a scene
            // shaded without it (vertex-shaded meshes, no spheres) keeps them.
            bool inLaneCoreOnly = (c.feature & kLightModelFeatures) != 0;
            bool laneShaded = shading == ShadingMode::Phong || !scene.spheres.empty();
            if (!uses) {
                EXPECT_TRUE(sameBytes(full, without))
                    << GetParam() << ", shading " << int(shading) << ": " << c.name
                    << " is not used, yet leaving it out changed the image";
            } else if (laneShaded || !inLaneCoreOnly) {
                EXPECT_FALSE(sameBytes(full, without))
                    << GetParam() << ", shading " << int(shading) << ": " << c.name
                    << " is used, yet leaving it out changed nothing";
            }
        }
        if (used == 0) {
            EXPECT_TRUE(
                sameBytes(full, renderRaycastWithFeatures(scene, embree, {}, 0).image));
        }
    }
}

// Between them they use every feature and leave out every feature.
INSTANTIATE_TEST_SUITE_P(ExampleScenes, ModelFeaturePaths,
                         ::testing::Values("bunny", "attenuation-row", "spotlight-stage",
                                           "glass-sphere-fog", "fog-density-0.2",
                                           "water-tank", "default", "cornell-sphere",
                                           "strip-soft-shadow"));

#endif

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

#if ILLUM_FEATURE_PATHS
TEST(ModelFeaturePaths, AnUncompiledCombinationIsRefused) {
    Scene scene = smallScene("bunny", ShadingMode::Phong);
    EmbreeScene embree(scene);
    // Only fog: not one of the compiled paths.
    EXPECT_THROW(renderRaycastWithFeatures(scene, embree, {}, kFog),
                 std::invalid_argument);
}
#endif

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
