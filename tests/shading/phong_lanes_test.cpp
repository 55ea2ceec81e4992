// The vectorized core against the scalar one: same model, pow differs by its stated error.

#include "engine/shading/phong_lanes.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "tests/test_scenes.h"

namespace illum {
namespace {

using testing::randomUnit;

TEST(ShadeLanes, AgreesWithScalarShadeForEveryLightKind) {
    std::mt19937 random(3);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<Material> materials(kShadingLanes);
    std::vector<Light> lights{
        PointLight{Color(1.0f, 0.5f, 0.25f), Vec3(2, 3, 4), Attenuation{1, 0.1f, 0.01f}},
        DirectionalLight{Color(0.3f, 0.6f, 0.9f), glm::normalize(Vec3(-1, -2, -1))},
        SpotLight{Color(2.0f), Vec3(0, 5, 0), Vec3(0, -1, 0), std::cos(radians(40.0f)), 5.0f,
                  Attenuation{0.5f, 0, 0.02f}},
        SpotLight{Color(1.0f), Vec3(1, 4, 1), glm::normalize(Vec3(-0.2f, -1, 0)),
                  std::cos(radians(60.0f)), 0.0f, Attenuation{}}};
    for (int round = 0; round < 200; ++round) {
        for (SpecularForm form : {SpecularForm::Phong, SpecularForm::Halfway}) {
            LightingEnvironment environment{lights, Color(0.2f, 0.3f, 0.1f), round % 3 == 0, form};
            ShadingLanes lanes;
            std::vector<ShadingPoint> points(kShadingLanes);
            for (int lane = 0; lane < kShadingLanes; ++lane) {
                Material& m = materials[lane];
                m.ambient = Color(unit(random));
                m.diffuse = Color(unit(random), unit(random), unit(random));
                m.specular = Color(unit(random));
                m.shininess = 1.0f + 200.0f * unit(random);
                m.emission = Color(lane == 3 ? 0.5f : 0.0f);
                m.specularForm = lane % 2 ? SpecularForm::Halfway : SpecularForm::Phong;
                Vec3 position(4 * unit(random) - 2, 2 * unit(random) - 1, 4 * unit(random) - 2);
                Vec3 normal = randomUnit(random);
                Vec3 toViewer = randomUnit(random);
                if (glm::dot(normal, toViewer) < 0.0f) toViewer = -toViewer;
                points[lane] = ShadingPoint{position, normal, toViewer, &m};
                lanes.set(lane, points[lane], environment);
            }
            ColorLanes intensity;
            shadeLanes(lanes, environment, intensity);
            for (int lane = 0; lane < kShadingLanes; ++lane) {
                Color expected = shade(points[lane], environment);
                Color actual(intensity.r[lane], intensity.g[lane], intensity.b[lane]);
                for (int c = 0; c < 3; ++c) {
                    EXPECT_NEAR(actual[c], expected[c], 2e-5f * std::max(1.0f, expected[c]))
                        << "round " << round << " lane " << lane;
                }
            }
        }
    }
}

TEST(ShadeLanes, ClearedLanesAreBlack) {
    std::vector<Light> lights{DirectionalLight{Color(1.0f), Vec3(0, 0, -1)}};
    LightingEnvironment environment{lights, Color(1.0f)};
    ShadingLanes lanes;
    for (int lane = 0; lane < kShadingLanes; ++lane) lanes.clear(lane);
    ColorLanes intensity;
    shadeLanes(lanes, environment, intensity);
    for (int lane = 0; lane < kShadingLanes; ++lane) {
        EXPECT_EQ(intensity.r[lane] + intensity.g[lane] + intensity.b[lane], 0.0f);
    }
}

}  // namespace
}  // namespace illum
