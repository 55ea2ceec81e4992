// Each term of Lecture 07's model against its closed form.

#include "engine/shading/phong.h"

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <vector>

#include "engine/shading/lights.h"

namespace illum {
namespace {

constexpr float kTolerance = 1e-5f;

void expectColorNear(const Color& actual, const Color& expected,
                     float tolerance = kTolerance) {
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(actual[c], expected[c],
                    tolerance * std::max(1.0f, std::abs(expected[c])))
            << "channel " << c;
    }
}

// A unit vector at `degrees` from +z towards +x.
Vec3 tilted(float degrees) {
    return Vec3(std::sin(radians(degrees)), 0.0f, std::cos(radians(degrees)));
}

Material matte(Color ambient, Color diffuse) {
    Material material;
    material.ambient = ambient;
    material.diffuse = diffuse;
    material.specular = Color(0.0f);
    return material;
}

Color shadeAt(const Material& material, const std::vector<Light>& lights, Color ambient,
              Vec3 normal = Vec3(0, 0, 1), Vec3 position = Vec3(0.0f),
              Vec3 toViewer = Vec3(0, 0, 1)) {
    LightingEnvironment environment{lights, ambient};
    return shade(ShadingPoint{position, normal, toViewer, &material}, environment);
}

DirectionalLight directionalFrom(Vec3 toLight, Color intensity) {
    return DirectionalLight{intensity, -glm::normalize(toLight)};
}

TEST(Ambient, AloneIsKaTimesIa) {
    Material material = matte(Color(0.2f, 0.4f, 0.6f), Color(0.9f));
    material.emission = Color(0.0f);
    expectColorNear(shadeAt(material, {}, Color(0.5f, 1.0f, 2.0f)),
                    Color(0.1f, 0.4f, 1.2f));
}

TEST(Ambient, EmissionAdds) {
    Material material = matte(Color(0.5f), Color(0.9f));
    material.emission = Color(0.25f, 0.0f, 1.0f);
    expectColorNear(shadeAt(material, {}, Color(1.0f)), Color(0.75f, 0.5f, 1.5f));
}

class DiffuseAtCosine : public ::testing::TestWithParam<float> {};

TEST_P(DiffuseAtCosine, IsKdIlTimesPositiveCosine) {
    float cosine = GetParam();
    Vec3 toLight(std::sqrt(1.0f - cosine * cosine), 0.0f, cosine);
    Material material = matte(Color(0.0f), Color(0.8f, 0.5f, 0.25f));
    Color light(1.0f, 2.0f, 4.0f);
    Color expected = cosine > 0.0f ? material.diffuse * light * cosine : Color(0.0f);
    expectColorNear(shadeAt(material, {directionalFrom(toLight, light)}, Color(0.0f)),
                    expected);
}

INSTANTIATE_TEST_SUITE_P(LambertCases, DiffuseAtCosine,
                         ::testing::Values(1.0f, 0.5f, 0.0f, -0.5f));

TEST(Diffuse, DirectionalAtNormalIncidenceGivesKaIaPlusKdIl) {
    Material material = matte(Color(0.1f), Color(0.7f));
    Color expected = Color(0.1f) * Color(0.3f) + Color(0.7f) * Color(2.0f);
    expectColorNear(
        shadeAt(material, {directionalFrom(Vec3(0, 0, 1), Color(2.0f))}, Color(0.3f)),
        expected);
}

// Phong: L at 30 degrees from N, so R is at -30; V at -30 + phi gives cos(phi)^n.
TEST(PhongSpecular, HighlightFollowsCosinePowerOfViewAngleFromR) {
    Vec3 normal(0, 0, 1);
    Vec3 toLight = tilted(30.0f);
    for (float phi : {0.0f, 10.0f, 45.0f, 80.0f}) {
        Vec3 toViewer = tilted(-30.0f + phi);
        for (float shininess : {1.0f, 8.0f, 100.0f}) {
            float expected = std::pow(std::cos(radians(phi)), shininess);
            EXPECT_NEAR(
                specularFactor(SpecularForm::Phong, normal, toLight, toViewer, shininess),
                expected, 1e-5f)
                << "phi " << phi << " n_s " << shininess;
        }
    }
}

TEST(PhongSpecular, ZeroWhenViewIsPastNinetyDegreesFromR) {
    EXPECT_EQ(specularFactor(SpecularForm::Phong, Vec3(0, 0, 1), tilted(30.0f),
                             tilted(70.0f), 1.0f),
              0.0f);  // V.R = cos(100 deg) < 0
}

TEST(PhongSpecular, ZeroWhenLightIsBehindTheSurface) {
    EXPECT_EQ(specularFactor(SpecularForm::Phong, Vec3(0, 0, 1), tilted(100.0f),
                             tilted(-100.0f), 1.0f),
              0.0f);
    EXPECT_EQ(specularFactor(SpecularForm::Halfway, Vec3(0, 0, 1), tilted(100.0f),
                             tilted(80.0f), 1.0f),
              0.0f);
}

// Halfway: L at 40 and V at -20 degrees: H at 10 degrees from N.
TEST(HalfwaySpecular, HighlightIsCosinePowerOfHalfwayAngle) {
    Vec3 normal(0, 0, 1);
    for (auto [light, viewer] :
         {std::pair{40.0f, -20.0f}, {30.0f, 30.0f}, {60.0f, 0.0f}}) {
        float halfwayAngle = 0.5f * (light + viewer);
        for (float shininess : {1.0f, 20.0f}) {
            EXPECT_NEAR(specularFactor(SpecularForm::Halfway, normal, tilted(light),
                                       tilted(viewer), shininess),
                        std::pow(std::cos(radians(halfwayAngle)), shininess), 1e-5f);
        }
    }
}

TEST(HalfwaySpecular, DiffersFromPhongAwayFromTheMirrorDirection) {
    Vec3 normal(0, 0, 1), toLight = tilted(40.0f), toViewer = tilted(0.0f);
    // Phong: V.R = cos 40; halfway: N.H = cos 20.
    EXPECT_NEAR(specularFactor(SpecularForm::Phong, normal, toLight, toViewer, 1.0f),
                std::cos(radians(40.0f)), 1e-6f);
    EXPECT_NEAR(specularFactor(SpecularForm::Halfway, normal, toLight, toViewer, 1.0f),
                std::cos(radians(20.0f)), 1e-6f);
}

TEST(Specular, ShadeAddsKsTimesFactorTimesLight) {
    Material material = matte(Color(0.0f), Color(0.5f));
    material.specular = Color(0.25f, 0.5f, 1.0f);
    material.shininess = 10.0f;
    Vec3 toLight = tilted(30.0f), toViewer = tilted(-10.0f);  // phi = 20 degrees
    Color light(2.0f);
    float cosIncidence = std::cos(radians(30.0f));
    Color expected =
        light * (material.diffuse * cosIncidence +
                 material.specular * std::pow(std::cos(radians(20.0f)), 10.0f));
    expectColorNear(shadeAt(material, {directionalFrom(toLight, light)}, Color(0.0f),
                            Vec3(0, 0, 1), Vec3(0.0f), toViewer),
                    expected);
}

TEST(Specular, MaterialFormIsOverriddenByTheEnvironment) {
    Material material = matte(Color(0.0f), Color(0.0f));
    material.specular = Color(1.0f);
    material.specularForm = SpecularForm::Phong;
    std::vector<Light> lights{directionalFrom(tilted(40.0f), Color(1.0f))};
    LightingEnvironment environment{lights, Color(0.0f), true, SpecularForm::Halfway};
    Color intensity = shade(
        ShadingPoint{Vec3(0.0f), Vec3(0, 0, 1), Vec3(0, 0, 1), &material}, environment);
    EXPECT_NEAR(intensity.r, std::cos(radians(20.0f)), 1e-6f);
}

struct AttenuationCase {
    float a0, a1, a2, distance;
};

void PrintTo(const AttenuationCase& c, std::ostream* out) {
    *out << "a=(" << c.a0 << ", " << c.a1 << ", " << c.a2 << ") d=" << c.distance;
}

class RadialAttenuation : public ::testing::TestWithParam<AttenuationCase> {};

TEST_P(RadialAttenuation, PointLightAlongTheNormalIsScaledByInverseQuadratic) {
    auto [a0, a1, a2, distance] = GetParam();
    float expectedFactor = 1.0f / (a0 + a1 * distance + a2 * distance * distance);
    Attenuation attenuation{a0, a1, a2};
    EXPECT_NEAR(radialAttenuation(attenuation, distance), expectedFactor,
                1e-6f * expectedFactor);

    Material material = matte(Color(0.0f), Color(0.5f));
    PointLight light{Color(3.0f), Vec3(0.0f, 0.0f, distance), attenuation};
    expectColorNear(shadeAt(material, {light}, Color(0.0f)),
                    Color(0.5f * 3.0f * expectedFactor));
}

INSTANTIATE_TEST_SUITE_P(Coefficients, RadialAttenuation,
                         ::testing::Values(AttenuationCase{1, 0, 0, 5},
                                           AttenuationCase{0, 1, 0, 4},
                                           AttenuationCase{0, 0, 1, 3},
                                           AttenuationCase{1, 0.5f, 0.25f, 2},
                                           AttenuationCase{0.1f, 0.01f, 0.001f, 100}));

TEST(RadialAttenuation, DirectionalLightsAreNotAttenuated) {
    Material material = matte(Color(0.0f), Color(1.0f));
    // Far along the light's direction makes no difference.
    Color near =
        shadeAt(material, {directionalFrom(Vec3(0, 0, 1), Color(1.0f))}, Color(0.0f));
    Color far = shadeAt(material, {directionalFrom(Vec3(0, 0, 1), Color(1.0f))},
                        Color(0.0f), Vec3(0, 0, 1), Vec3(0, 0, -1e6f));
    expectColorNear(near, Color(1.0f));
    expectColorNear(far, Color(1.0f));
}

// A spot at height 10 pointing straight down on the plane z = 0 seen from above; the
// point at horizontal offset r sees the spot at alpha = atan(r / 10) from its axis.
struct SpotCase {
    float cutoffDegrees, alphaDegrees, exponent;
};

void PrintTo(const SpotCase& c, std::ostream* out) {
    *out << "cutoff " << c.cutoffDegrees << " alpha " << c.alphaDegrees << " a_e "
         << c.exponent;
}

class SpotLightCone : public ::testing::TestWithParam<SpotCase> {};

TEST_P(SpotLightCone, InsideIsCosinePowerOutsideIsZero) {
    auto [cutoff, alpha, exponent] = GetParam();
    SpotLight spot{Color(1.0f),    Vec3(0, 0, 10),
                   Vec3(0, 0, -1), std::cos(radians(cutoff)),
                   exponent,       Attenuation{1, 0, 0}};
    Vec3 position(10.0f * std::tan(radians(alpha)), 0.0f, 0.0f);
    Vec3 fromLight = glm::normalize(position - spot.position);
    float cosAlpha = std::cos(radians(alpha));
    float expected = alpha <= cutoff ? std::pow(cosAlpha, exponent) : 0.0f;
    EXPECT_NEAR(angularAttenuation(spot, fromLight), expected, 1e-5f);

    Material material = matte(Color(0.1f), Color(1.0f));
    Color intensity = shadeAt(material, {spot}, Color(1.0f), Vec3(0, 0, 1), position);
    // N.L = cos(alpha) for a light straight above along the axis.
    expectColorNear(intensity, Color(0.1f + expected * cosAlpha), 1e-4f);
}

INSTANTIATE_TEST_SUITE_P(InsideOnOutside, SpotLightCone,
                         ::testing::Values(SpotCase{30, 0, 0}, SpotCase{30, 20, 0},
                                           SpotCase{30, 29.9f, 0}, SpotCase{30, 30.1f, 0},
                                           SpotCase{30, 45, 0}, SpotCase{30, 0, 1},
                                           SpotCase{30, 20, 1}, SpotCase{30, 29.9f, 1},
                                           SpotCase{30, 31, 1}, SpotCase{30, 0, 50},
                                           SpotCase{30, 10, 50}, SpotCase{30, 29.9f, 50},
                                           SpotCase{30, 31, 50}));

TEST(SpotLightCone, OnTheConeEdgeIsLit) {
    // cos(alpha) == cos(theta_e) exactly: inside by the chapter's >=.
    SpotLight spot{Color(1.0f), Vec3(0.0f), Vec3(0, 0, -1), 0.6f, 1.0f, Attenuation{}};
    Vec3 fromLight(0.8f, 0.0f, -0.6f);
    EXPECT_FLOAT_EQ(angularAttenuation(spot, fromLight), 0.6f);
}

TEST(SpotLightCone, OutsideTheConeLeavesAmbientOnly) {
    SpotLight spot{Color(5.0f), Vec3(0, 0, 10), Vec3(0, 0, -1), std::cos(radians(10.0f)),
                   0.0f,        Attenuation{}};
    Material material = matte(Color(0.3f), Color(1.0f));
    expectColorNear(shadeAt(material, {spot}, Color(0.5f), Vec3(0, 0, 1), Vec3(5, 0, 0)),
                    Color(0.15f));
}

TEST(MultipleLights, ColouredLightsSum) {
    Material material = matte(Color(0.1f), Color(0.5f, 0.6f, 0.7f));
    std::vector<Light> lights{
        directionalFrom(Vec3(0, 0, 1), Color(1, 0, 0)),
        PointLight{Color(0, 2, 0), Vec3(0, 0, 2), Attenuation{0, 0, 1}},  // f = 1/4
        SpotLight{Color(0, 0, 3), Vec3(0, 0, 1), Vec3(0, 0, -1), 0.5f, 2.0f,
                  Attenuation{}},
    };
    Color ambient(0.2f, 0.4f, 0.6f);
    Color expected =
        material.ambient * ambient +
        material.diffuse * (Color(1, 0, 0) + Color(0, 2, 0) * 0.25f + Color(0, 0, 3));
    expectColorNear(shadeAt(material, lights, ambient), expected);
    // The sum is the sum of each light alone (minus the repeated ambient).
    Color sumOfSingles(0.0f);
    for (const Light& light : lights) {
        sumOfSingles += shadeAt(material, {light}, Color(0.0f));
    }
    expectColorNear(shadeAt(material, lights, Color(0.0f)), sumOfSingles);
}

}  // namespace
}  // namespace illum
