// Environment images (scene/environment_map.h, lights.h): the equirectangular mapping
// and its inverse, and a Lambert receiver under a map against closed forms (a uniform
// sky, a sky bright above the horizon only) and against a quadrature over the cells (a
// small sun), the samples drawn by power.

#include "engine/scene/environment_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <vector>

#include "engine/shading/phong.h"
#include "engine/shading/phong_lanes.h"
#include "tests/lambert_receiver.h"
#include "tests/test_support.h"

namespace illum {
namespace {

using testing::irradianceFrom;
constexpr double kPi = 3.14159265358979323846;

EnvironmentLight skyOf(int width, int height, const std::vector<Color>& radiance,
                       int samples) {
    EnvironmentLight light;
    light.samples = samples;
    light.image = TextureBinding{};
    light.map = makeEnvironmentMap(width, height, radiance);
    return light;
}

// A sky of `upper` above the horizon and `lower` below it.
EnvironmentLight halfSky(Color upper, Color lower, int samples) {
    const int width = 64, height = 32;
    std::vector<Color> radiance(size_t(width * height));
    for (int row = 0; row < height; ++row)
        for (int column = 0; column < width; ++column)
            radiance[size_t(row * width + column)] = row >= height / 2 ? upper : lower;
    return skyOf(width, height, radiance, samples);
}

TEST(EnvironmentMap, TheMappingAndItsInverseAgree) {
    EXPECT_LT(glm::distance(equirectangularDirection(0.5, 0.5), Vec3(1, 0, 0)), 1e-6f);
    EXPECT_LT(glm::distance(equirectangularDirection(0.3, 1.0), Vec3(0, 1, 0)), 1e-6f);
    EXPECT_LT(glm::distance(equirectangularDirection(0.75, 0.5), Vec3(0, 0, 1)), 1e-6f);
    EXPECT_LT(glm::distance(equirectangularDirection(0.0, 0.5), Vec3(-1, 0, 0)), 1e-6f);
    std::mt19937 random(5);
    std::normal_distribution<float> gauss(0.0f, 1.0f);
    for (int i = 0; i < 1000; ++i) {
        Vec3 d = glm::normalize(Vec3(gauss(random), gauss(random), gauss(random)));
        Vec2 st = equirectangularCoordinates(d);
        EXPECT_GE(st.x, 0.0f);
        EXPECT_LE(st.x, 1.0f);
        EXPECT_LT(glm::distance(equirectangularDirection(st.x, st.y), d), 1e-5f) << i;
    }
}

// Cycles' own lookups (tests/data/blender/environment-mapping, made by its make.py): a
// four-quartered image seen along six directions of Blender's, each slightly to its
// left (the probe's first pixel, about 1.9 degrees left and down). Turned to illum's axes
// ((x, y, z) to (x, z, -y), as Blender's glTF exporter does), illum's mapping finds the
// same quarter and the same half.
TEST(EnvironmentMap, FindsWhatCyclesFindsAlongEachDirection) {
    nlohmann::json cycles;
    std::ifstream(
        testing::sourcePath("tests/data/blender/environment-mapping/cycles.json")) >>
        cycles;
    ASSERT_EQ(cycles["seen"].size(), 6u);
    const double left = 1.9 * kPi / 180.0, down = -1.9 * kPi / 180.0;
    for (const auto& [name, seen] : cycles["seen"].items()) {
        glm::dvec3 d(seen["direction"][0], seen["direction"][1], seen["direction"][2]);
        double azimuth = std::atan2(d.y, d.x) + left;  // counter-clockwise from above
        double elevation = std::atan2(d.z, std::hypot(d.x, d.y)) + down;
        glm::dvec3 blender(std::cos(elevation) * std::cos(azimuth),
                           std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
        Vec3 illum(float(blender.x), float(blender.z), float(-blender.y));
        Vec2 st = equirectangularCoordinates(illum);
        EXPECT_EQ(int(st.x * 4.0f) % 4, int(seen["quarter"])) << name;
        EXPECT_EQ(st.y > 0.5f, bool(seen["above"])) << name;
    }
}

TEST(EnvironmentMap, SamplesFollowTheTables) {
    EnvironmentLight light = halfSky(Color(1.0f), Color(0.0f), 16);
    const EnvironmentMap& map = *light.map;
    EXPECT_DOUBLE_EQ(map.rowCumulative[16], 0.0);  // the lower half has no power
    EXPECT_DOUBLE_EQ(map.rowCumulative.back(), 1.0);
    std::mt19937 random(2);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < 1000; ++i) {
        EnvironmentMap::Sample s = map.sample(unit(random), unit(random));
        EXPECT_GE(s.direction.y, 0.0f);  // never where it is black
        EXPECT_GT(s.density, 0.0);
        EXPECT_EQ(s.radiance, Color(1.0f));
        // Each cell's share is its sin(theta) at its middle over the sum of them; the
        // point is uniform in (s, t) over the cell, where dw = 2 pi^2 sin(theta) ds dt.
        double t = 0.5 + std::asin(double(s.direction.y)) / kPi;
        int row = std::min(31, int(t * 32));
        double shares = 0.0;
        for (int r = 16; r < 32; ++r) shares += 64 * std::sin(kPi * (r + 0.5) / 32);
        double expected = std::sin(kPi * (row + 0.5) / 32) / shares * 64 * 32 /
                          (2 * kPi * kPi * std::sin(kPi * t));
        EXPECT_NEAR(s.density / expected, 1.0, 2e-3) << i;  // t from a float y
    }
}

TEST(EnvironmentMap, AUniformSkyGivesKdTimesItsRadiance) {
    std::vector<Color> radiance(32 * 16, Color(0.7f));
    std::mt19937 random(3);
    std::normal_distribution<float> gauss(0.0f, 1.0f);
    double worst = 0.0;
    for (int i = 0; i < 40; ++i) {
        Vec3 normal = glm::normalize(Vec3(gauss(random), gauss(random), gauss(random)));
        Vec3 position(gauss(random), gauss(random), gauss(random));
        double value = irradianceFrom(skyOf(32, 16, radiance, 4096), position, normal);
        worst = std::max(worst, std::abs(value / 0.7 - 1.0));
    }
    std::printf("uniform sky, 4096 samples: worst error %.2e\n", worst);
    EXPECT_LT(worst, 3e-3);
}

// Bright above the horizon only: facing up k_d L, down 0, sideways L / 2.
TEST(EnvironmentMap, ASkyAboveTheHorizonLightsByTheReceiversTilt) {
    EnvironmentLight light = halfSky(Color(1.0f, 0.5f, 0.25f), Color(0.0f), 1024);
    EXPECT_NEAR(irradianceFrom(light, Vec3(0.0f), Vec3(0, 1, 0)), 1.0, 5e-3);
    EXPECT_NEAR(irradianceFrom(light, Vec3(0.0f), Vec3(0, -1, 0)), 0.0, 1e-9);
    EXPECT_NEAR(irradianceFrom(light, Vec3(1, 2, 3), Vec3(1, 0, 0)), 0.5, 5e-3);
    // Tilted by a from the zenith: (1 + cos a) / 2.
    for (double a : {0.3, 1.0, 2.0}) {
        Vec3 normal(float(std::sin(a)), float(std::cos(a)), 0.0f);
        EXPECT_NEAR(irradianceFrom(light, Vec3(0.0f), normal), (1.0 + std::cos(a)) / 2.0,
                    5e-3)
            << a;
    }
}

// A dim sky with one cell 2000 times brighter: by power, most samples go to the sun,
// and the receiver's light converges to the sum over the cells.
TEST(EnvironmentMap, ASmallSunConvergesToTheSumOverCells) {
    const int width = 64, height = 32;
    std::vector<Color> radiance(size_t(width * height), Color(0.05f));
    const int sunRow = 24, sunColumn = 40;
    radiance[size_t(sunRow * width + sunColumn)] = Color(100.0f);
    Vec3 normal = glm::normalize(Vec3(0.2f, 1.0f, -0.3f));
    // The reference: each cell's radiance times its integral of N . w, 32 x 32 points.
    double reference = 0.0;
    for (int row = 0; row < height; ++row) {
        for (int column = 0; column < width; ++column) {
            double sum = 0.0;
            for (int a = 0; a < 32; ++a) {
                for (int b = 0; b < 32; ++b) {
                    double s = (column + (a + 0.5) / 32) / width;
                    double t = (row + (b + 0.5) / 32) / height;
                    Vec3 w = equirectangularDirection(s, t);
                    sum += std::max(0.0, double(glm::dot(normal, w))) * std::sin(kPi * t);
                }
            }
            double solid = 2.0 * kPi * kPi / (double(width) * height * 32 * 32);
            reference += radiance[size_t(row * width + column)].r * sum * solid;
        }
    }
    reference /= kPi;  // k_d E / pi is what a Lambert receiver of k_d = 1 shades
    std::vector<double> errors;
    for (int samples : {64, 256, 1024}) {
        double value =
            irradianceFrom(skyOf(width, height, radiance, samples), Vec3(0.0f), normal);
        errors.push_back(std::abs(value / reference - 1.0));
        std::printf("small sun, %d samples: error %.2e\n", samples, errors.back());
    }
    EXPECT_LT(errors.back(), 0.01);
    EXPECT_LT(errors[2], errors[0]);
}

TEST(EnvironmentMap, TheLaneCoreAgreesWithTheScalarCore) {
    std::vector<Light> lights{halfSky(Color(0.8f), Color(0.1f, 0.2f, 0.05f), 24),
                              PointLight{Color(0.5f), Vec3(0, 3, 0)}};
    testing::expectLanesMatchScalar(LightingEnvironment{lights, Color(0.1f)},
                                    testing::facingUpSomewhere, 19);
}

}  // namespace
}  // namespace illum
