// Environment lights (lights.h): a Lambert receiver open to a sky of radiance L reflects
// k_d L whatever its normal, converging as the samples grow; auto meets its target; the
// lane core agrees with the scalar core.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "engine/shading/phong.h"
#include "engine/shading/phong_lanes.h"
#include "tests/lambert_receiver.h"

namespace illum {
namespace {

using testing::irradianceFrom;

EnvironmentLight sky(int samples) {
    EnvironmentLight light;
    light.intensity = Color(0.7f);
    light.samples = samples;
    return light;
}

// Points here and there, with normals every way.
std::vector<std::pair<Vec3, Vec3>> receivers() {
    std::mt19937 random(3);
    std::normal_distribution<float> gauss(0.0f, 1.0f);
    std::vector<std::pair<Vec3, Vec3>> out;
    for (int i = 0; i < 40; ++i) {
        Vec3 position(10.0f * gauss(random), 10.0f * gauss(random),
                      10.0f * gauss(random));
        Vec3 normal = glm::normalize(Vec3(gauss(random), gauss(random), gauss(random)));
        out.push_back({position, normal});
    }
    out.push_back({Vec3(0.0f), Vec3(0, 1, 0)});
    out.push_back({Vec3(0.0f), Vec3(0, -1, 0)});
    return out;
}

double worstError(const EnvironmentLight& light) {
    double worst = 0.0;
    for (auto [position, normal] : receivers()) {
        double value = irradianceFrom(light, position, normal);
        worst = std::max(worst, std::abs(value / double(light.intensity.r) - 1.0));
    }
    return worst;
}

TEST(EnvironmentLight, AnOpenReceiverReflectsKdTimesTheSky) {
    std::vector<double> errors;
    for (int samples : {16, 64, 256, 1024, 4096}) {
        errors.push_back(worstError(sky(samples)));
        std::printf("%d samples: worst error %.2e\n", samples, errors.back());
    }
    EXPECT_LT(errors[2], errors[0]);
    EXPECT_LT(errors[4], errors[2]);
    EXPECT_LT(errors.back(), 2e-3);
}

TEST(EnvironmentLight, AutoMeetsItsErrorTarget) {
    for (float target : {0.1f, 0.03f}) {
        EnvironmentLight light = sky(0);
        light.errorTarget = target;
        EXPECT_LT(worstError(light), target) << "target " << target;
    }
    EnvironmentLight coarse = sky(0), fine = sky(0);
    coarse.errorTarget = 0.1f;
    fine.errorTarget = 0.03f;
    EXPECT_LT(environmentSampleCount(coarse), environmentSampleCount(fine));
}

TEST(EnvironmentLight, TheLaneCoreAgreesWithTheScalarCore) {
    std::vector<Light> lights{sky(24), PointLight{Color(0.5f), Vec3(0, 3, 0)}};
    testing::expectLanesMatchScalar(LightingEnvironment{lights, Color(0.1f)},
                                    testing::facingUpSomewhere, 19);
}

}  // namespace
}  // namespace illum
