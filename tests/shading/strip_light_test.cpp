// Strip lights through the scalar core (shading/lights.h, phong.cpp): a straight uniform
// strip under 1/d^2 over a Lambert receiver converges to the closed form
// (tests/strip_reference.h) as the sample count grows.

#include <gtest/gtest.h>

#include <cmath>

#include "engine/shading/phong.h"
#include "tests/strip_reference.h"

namespace illum {
namespace {

Material lambertOnly() {
    Material m;
    m.ambient = Color(0.0f);
    m.diffuse = Color(1.0f);
    m.specular = Color(0.0f);
    return m;
}

StripLight straightStrip(int samples) {
    StripLight strip;
    strip.points = {Vec3(-1.0f, 1.0f, 0.0f), Vec3(1.0f, 1.0f, 0.5f)};
    strip.attenuation = Attenuation{0.0f, 0.0f, 1.0f};
    strip.samples = samples;
    strip.path = makeStripPath(strip);
    return strip;
}

TEST(StripLight, AStraightStripConvergesToTheClosedForm) {
    Material material = lambertOnly();
    double previous = 1.0;
    for (int samples : {1, 4, 16, 64, 256}) {
        StripLight strip = straightStrip(samples);
        LightingEnvironment environment;
        environment.strips = std::span(&strip, 1);
        double worst = 0.0;
        for (Vec3 position :
             {Vec3(0.0f), Vec3(0.3f, 0.0f, -0.2f), Vec3(-2.0f, 0.0f, 1.0f)}) {
            ShadingPoint point{position, Vec3(0, 1, 0), Vec3(0, 1, 0), &material};
            double engine = shade(point, environment).r;
            double exact = testing::straightStripIrradiance(
                glm::dvec3(strip.points[0]), glm::dvec3(strip.points[1]),
                glm::dvec3(position), glm::dvec3(0, 1, 0), 1.0);
            worst = std::max(worst, std::abs(engine / exact - 1.0));
        }
        SCOPED_TRACE(::testing::Message() << samples << " samples: error " << worst);
        if (samples >= 16) EXPECT_LT(worst, previous);  // stratified: it falls
        if (samples == 256) EXPECT_LT(worst, 5e-4);     // 2.0e-4 measured
        previous = worst;
    }
}

}  // namespace
}  // namespace illum
