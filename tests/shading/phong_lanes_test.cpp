// The vectorized core against the scalar one: same model, pow differs by its stated
// error.

#include "engine/shading/phong_lanes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include "engine/core/isa.h"
#include "tests/test_scenes.h"
#include "tests/test_support.h"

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
        SpotLight{Color(2.0f), Vec3(0, 5, 0), Vec3(0, -1, 0), std::cos(radians(40.0f)),
                  5.0f, Attenuation{0.5f, 0, 0.02f}},
        SpotLight{Color(1.0f), Vec3(1, 4, 1), glm::normalize(Vec3(-0.2f, -1, 0)),
                  std::cos(radians(60.0f)), 0.0f, Attenuation{}}};
    for (int round = 0; round < 200; ++round) {
        for (SpecularForm form : {SpecularForm::Phong, SpecularForm::Halfway}) {
            LightingEnvironment environment{lights, Color(0.2f, 0.3f, 0.1f),
                                            round % 3 == 0, form};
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
                Vec3 position(4 * unit(random) - 2, 2 * unit(random) - 1,
                              4 * unit(random) - 2);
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
                // The same functions (lights.h, addLightTerm) in the same order, with
                // no contraction into FMAs (ISO C++ mode): the same bits.
                EXPECT_EQ(actual, expected) << "round " << round << " lane " << lane;
            }
        }
    }
}

// Beyond the chapter: a strip light, smooth, coloured per point, attenuated, beside a
// point light, in both cores.
TEST(ShadeLanes, AgreesWithScalarShadeForStripLights) {
    std::mt19937 random(5);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    StripLight strip;
    strip.points = {Vec3(-2, 3, 0), Vec3(0, 3.5f, 1), Vec3(2, 3, 0)};
    strip.curve = StripCurve::Smooth;
    strip.intensity = {Color(1, 0, 0), Color(0, 1, 0), Color(0, 0, 1)};
    strip.attenuation = Attenuation{0.2f, 0.1f, 0.5f};
    strip.samples = 7;
    strip.path = makeStripPath(strip);
    std::vector<Light> lights{PointLight{Color(0.5f), Vec3(1, 4, 2), Attenuation{}},
                              strip};
    LightingEnvironment environment{lights, Color(0.1f)};
    std::vector<Material> materials(kShadingLanes);
    ShadingLanes lanes;
    std::vector<ShadingPoint> points(kShadingLanes);
    for (int lane = 0; lane < kShadingLanes; ++lane) {
        Material& m = materials[lane];
        m.diffuse = Color(unit(random), unit(random), unit(random));
        m.specular = Color(unit(random));
        m.shininess = 1.0f + 100.0f * unit(random);
        m.specularForm = lane % 2 ? SpecularForm::Halfway : SpecularForm::Phong;
        Vec3 position(4 * unit(random) - 2, 0.0f, 4 * unit(random) - 2);
        points[lane] = ShadingPoint{position, Vec3(0, 1, 0), randomUnit(random), &m};
        if (points[lane].toViewer.y < 0.0f) points[lane].toViewer.y *= -1.0f;
        lanes.set(lane, points[lane], environment);
    }
    ColorLanes intensity;
    shadeLanes(lanes, environment, intensity);
    for (int lane = 0; lane < kShadingLanes; ++lane) {
        Color actual(intensity.r[lane], intensity.g[lane], intensity.b[lane]);
        EXPECT_EQ(actual, shade(points[lane], environment)) << "lane " << lane;
        EXPECT_GT(actual.r + actual.g + actual.b, 0.1f);  // the strip lights it
    }

    // "auto" counts differ from lane to lane; each sample's visibility (shadows) reaches
    // the same sample in both cores.
    // One layout: the point light's block of one entry, then the strip's of `most`.
    StripLight& sampled = std::get<StripLight>(lights[1]);
    sampled.samples = 0;
    sampled.errorTarget = 0.05f;
    int counts[kShadingLanes];
    int most = laneSampleCounts(lights[1], lanes, counts);
    EXPECT_GT(*std::max_element(counts, counts + kShadingLanes),
              *std::min_element(counts, counts + kShadingLanes));
    std::vector<ColorLanes> seen(1 + static_cast<size_t>(most));
    for (ColorLanes& s : seen) {
        for (int lane = 0; lane < kShadingLanes; ++lane) {
            s.r[lane] = unit(random);
            s.g[lane] = unit(random);
            s.b[lane] = unit(random);
        }
    }
    shadeLanes(lanes, environment, intensity, seen);
    for (int lane = 0; lane < kShadingLanes; ++lane) {
        std::vector<Color> laneSeen;
        for (int k = 0; k <= counts[lane]; ++k)  // the point light, then the strip's
            laneSeen.push_back(Color(seen[size_t(k)].r[lane], seen[size_t(k)].g[lane],
                                     seen[size_t(k)].b[lane]));
        Color actual(intensity.r[lane], intensity.g[lane], intensity.b[lane]);
        EXPECT_EQ(actual, shade(points[lane], environment, laneSeen)) << "lane " << lane;
        EXPECT_NE(actual, shade(points[lane], environment)) << "lane " << lane;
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
TEST(ShadeLanes, VisibilityWeighsEachLightInBothCores) {
    std::vector<Light> lights{
        PointLight{Color(1.0f, 0.5f, 0.25f), Vec3(2, 3, 4), Attenuation{1, 0.1f, 0.01f}},
        DirectionalLight{Color(0.3f, 0.6f, 0.9f), glm::normalize(Vec3(-1, -2, -1))}};
    LightingEnvironment environment{lights, Color(0.2f)};
    Material m;
    m.specular = Color(0.5f);
    m.shininess = 20.0f;
    ShadingPoint point{Vec3(0.1f, 0.2f, 0.3f), glm::normalize(Vec3(0.2f, 1, 0.1f)),
                       glm::normalize(Vec3(0.3f, 1, 0.8f)), &m};
    ShadingLanes lanes;
    for (int lane = 0; lane < kShadingLanes; ++lane) lanes.set(lane, point, environment);
    std::vector<Color> weights{Color(0.0f), Color(0.25f, 0.5f, 1.0f)};
    std::vector<ColorLanes> laneWeights(2);
    for (int i = 0; i < 2; ++i) {
        for (int lane = 0; lane < kShadingLanes; ++lane) {
            laneWeights[size_t(i)].r[lane] = weights[size_t(i)].r;
            laneWeights[size_t(i)].g[lane] = weights[size_t(i)].g;
            laneWeights[size_t(i)].b[lane] = weights[size_t(i)].b;
        }
    }
    ColorLanes weighed;
    shadeLanes(lanes, environment, weighed, laneWeights);
    Color scalar = shade(point, environment, weights);
    EXPECT_EQ(Color(weighed.r[5], weighed.g[5], weighed.b[5]), scalar);
    // The first light hidden, the second scaled: the second light alone, scaled.
    std::vector<Light> second{lights[1]};
    LightingEnvironment alone{second, Color(0.2f)};
    Color ambient = m.ambient * Color(0.2f);
    Color secondTerm = shade(point, alone) - ambient;
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(scalar[c], ambient[c] + weights[1][c] * secondTerm[c], 1e-6f);
    }
    // Weights of 1 are no weights at all.
    std::vector<Color> ones(2, Color(1.0f));
    EXPECT_EQ(shade(point, environment, ones), shade(point, environment));
}

namespace {

// Every instruction set's variant of the lane core (core/vectorize.h: AVX-512, AVX2, the
// baseline for sse4) on the same lanes: the same bits, as -ffp-contract=off leaves no
// FMA in any of them. Materials through the table (setMaterials), lights of every kind,
// attenuated or not, weighed by visibility or not.
TEST(ShadeLanes, SameBitsOnEveryInstructionSet) {
    testing::ActiveIsa restore;
    std::mt19937 random(11);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<Material> materials(5);
    for (Material& m : materials) {
        m.ambient = Color(unit(random));
        m.diffuse = Color(unit(random), unit(random), unit(random));
        m.specular = Color(unit(random));
        m.shininess = 1.0f + 300.0f * unit(random);
        m.emission = Color(0.1f * unit(random));
        m.specularForm =
            unit(random) < 0.5f ? SpecularForm::Halfway : SpecularForm::Phong;
    }
    std::vector<Light> lights{
        PointLight{Color(1.0f, 0.5f, 0.25f), Vec3(2, 3, 4), Attenuation{1, 0.1f, 0.01f}},
        PointLight{Color(0.7f), Vec3(-3, 2, 1), Attenuation{}},
        DirectionalLight{Color(0.3f, 0.6f, 0.9f), glm::normalize(Vec3(-1, -2, -1))},
        SpotLight{Color(2.0f), Vec3(0, 5, 0), Vec3(0, -1, 0), std::cos(radians(40.0f)),
                  5.0f, Attenuation{0.5f, 0, 0.02f}},
        SpotLight{Color(1.0f), Vec3(1, 4, 1), glm::normalize(Vec3(-0.2f, -1, 0)),
                  std::cos(radians(60.0f)), 0.0f, Attenuation{}}};
    LightingEnvironment environment{lights, Color(0.2f, 0.3f, 0.1f)};
    MaterialTable table(materials, environment);
    std::vector<ColorLanes> visibility(lights.size());
    for (ColorLanes& seen : visibility) {
        for (int lane = 0; lane < kShadingLanes; ++lane) {
            seen.r[lane] = seen.g[lane] = seen.b[lane] =
                unit(random) < 0.3f ? 0.0f : 1.0f;
        }
    }
    for (int round = 0; round < 100; ++round) {
        ShadingLanes lanes{};
        uint32_t ids[kShadingLanes];
        for (int lane = 0; lane < kShadingLanes; ++lane) {
            Vec3 normal = randomUnit(random), toViewer = randomUnit(random);
            if (glm::dot(normal, toViewer) < 0.0f) toViewer = -toViewer;
            lanes.positionX[lane] = 4 * unit(random) - 2;
            lanes.positionY[lane] = 2 * unit(random) - 1;
            lanes.positionZ[lane] = 4 * unit(random) - 2;
            lanes.normalX[lane] = normal.x;
            lanes.normalY[lane] = normal.y;
            lanes.normalZ[lane] = normal.z;
            lanes.toViewerX[lane] = toViewer.x;
            lanes.toViewerY[lane] = toViewer.y;
            lanes.toViewerZ[lane] = toViewer.z;
            ids[lane] = round % 4 == 0 ? 2u : uint32_t(random() % materials.size());
        }
        std::vector<ColorLanes> results;
        for (Isa isa : testing::supportedIsas()) {
            setIsa(isa);
            lanes.setMaterials(table, ids);
            ColorLanes lit, seen;
            shadeLanes(lanes, environment, lit);
            shadeLanes(lanes, environment, seen, visibility);
            results.push_back(lit);
            results.push_back(seen);
        }
        for (size_t i = 2; i < results.size(); ++i) {
            EXPECT_EQ(std::memcmp(&results[i], &results[i % 2], sizeof(ColorLanes)), 0)
                << "round " << round << ": " << name(testing::supportedIsas()[i / 2])
                << " against " << name(testing::supportedIsas()[0]);
        }
    }
}

}  // namespace
}  // namespace illum
