// Strip lights through the scalar core (shading/lights.h, phong.cpp): a straight uniform
// strip under 1/d^2 over a Lambert receiver converges to the closed form
// (tests/strip_reference.h) as the sample count grows.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/shading/phong.h"
#include "tests/lambert_receiver.h"
#include "tests/strip_reference.h"

namespace illum {
namespace {

using testing::lambertOnly;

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
        std::vector<Light> lights{strip};
        LightingEnvironment environment{lights};
        double worst = 0.0;
        for (Vec3 position :
             {Vec3(0.0f), Vec3(0.3f, 0.0f, -0.2f), Vec3(-2.0f, 0.0f, 1.0f)}) {
            ShadingPoint point{position, Vec3(0, 1, 0), Vec3(0, 1, 0), &material};
            double engine = shade(point, environment).r;
            double exact = references::straightStripIrradiance(
                glm::dvec3(strip.points[0]), glm::dvec3(strip.points[1]),
                glm::dvec3(position), glm::dvec3(0, 1, 0), 1.0);
            worst = std::max(worst, std::abs(engine / exact - 1.0));
        }
        SCOPED_TRACE(::testing::Message() << samples << " samples: error " << worst);
        if (samples >= 16) {
            EXPECT_LT(worst, previous);  // stratified: it falls
        }
        if (samples == 256) {
            EXPECT_LT(worst, 5e-4);  // 2.1e-4 measured
        }
        previous = worst;
    }
}

// Points near and far, beside the strip and past its ends, all below it (the whole strip
// above their horizon, as the closed form needs).
std::vector<Vec3> receiverPoints() {
    std::vector<Vec3> points;
    for (float below : {0.02f, 0.1f, 0.3f, 1.0f, 3.0f, 10.0f, 30.0f}) {
        for (float x : {-1.2f, -0.5f, 0.0f, 0.7f, 1.5f}) {
            for (int j = 0; j < 4; ++j)
                points.push_back(Vec3(x + 1e-3f * j, 1.0f - below, 0.1f + 1e-3f * j));
        }
    }
    return points;
}

double relativeError(const StripLight& strip, const Vec3& position) {
    Material material = lambertOnly();
    std::vector<Light> lights{strip};
    LightingEnvironment environment{lights};
    ShadingPoint point{position, Vec3(0, 1, 0), Vec3(0, 1, 0), &material};
    double exact = references::straightStripIrradiance(
        glm::dvec3(strip.points[0]), glm::dvec3(strip.points[1]), glm::dvec3(position),
        glm::dvec3(0, 1, 0), 1.0);
    return std::abs(shade(point, environment).r / exact - 1.0);
}

TEST(StripLight, AutoReachesItsErrorTarget) {
    StripLight strip = straightStrip(0);
    for (float target : {0.1f, 0.03f, 0.01f, 0.003f}) {
        strip.errorTarget = target;
        double worst = 0.0;
        for (const Vec3& position : receiverPoints())
            worst = std::max(worst, relativeError(strip, position));
        EXPECT_LE(worst, target) << "error target " << target;
        EXPECT_GT(worst, target / 20.0) << "error target " << target;  // not wasteful
    }
}

TEST(StripLight, AutoTakesMoreSamplesNearThanFar) {
    StripLight strip = straightStrip(0);
    strip.errorTarget = 0.01f;
    int previous = kMaxStripSamples + 1;
    for (float below : {0.01f, 0.1f, 1.0f, 10.0f, 1000.0f}) {
        int count = stripSampleCount(strip, Vec3(0.0f, 1.0f - below, 0.0f));
        EXPECT_LT(count, previous) << below << " below";
        previous = count;
    }
    EXPECT_EQ(previous, 1);  // far away, the strip is a point light
    EXPECT_EQ(stripSampleCount(strip, strip.points[0]), kMaxStripSamples);  // on it
}

// The irradiance from a smooth strip with a colour per point and full attenuation at a
// Lambert receiver, by adaptive Simpson quadrature over each Catmull-Rom span's
// parameter: integral of I(t) f_rad(d) max(N.L, 0) |C'(t)| dt, I linear in t.
double curvedStripReference(const StripLight& strip, const glm::dvec3& point,
                            const glm::dvec3& normal) {
    std::vector<glm::dvec3> p(strip.points.begin(), strip.points.end());
    const Attenuation& a = strip.attenuation;
    double total = 0.0;
    for (size_t i = 0; i + 1 < p.size(); ++i) {
        glm::dvec3 before = i > 0 ? p[i - 1] : reflectedNeighbour(p[0], p[1]);
        glm::dvec3 after =
            i + 2 < p.size() ? p[i + 2] : reflectedNeighbour(p[i + 1], p[i]);
        auto curve = [&](double t) {
            return catmullRom(before, p[i], p[i + 1], after, t);
        };
        double from = strip.intensity[i].g, to = strip.intensity[i + 1].g;
        auto integrand = [&](double t) {
            constexpr double h = 1e-6;
            double speed = glm::length(curve(t + h) - curve(t - h)) / (2.0 * h);
            glm::dvec3 offset = curve(t) - point;
            double d = glm::length(offset);
            double cosine = std::max(glm::dot(normal, offset / d), 0.0);
            return (from + t * (to - from)) * cosine / (a.a0 + d * (a.a1 + d * a.a2)) *
                   speed;
        };
        total += references::adaptiveSimpson(integrand, 0.0, 1.0, 1e-10);
    }
    return total;
}

TEST(StripLight, ACurvedStripConvergesToQuadrature) {
    Material material = lambertOnly();
    StripLight strip;
    strip.points = {Vec3(-1.5f, 1.0f, 0.0f), Vec3(-0.5f, 1.6f, 0.4f),
                    Vec3(0.5f, 0.8f, -0.3f), Vec3(1.5f, 1.3f, 0.2f)};
    strip.curve = StripCurve::Smooth;
    strip.intensity = {Color(0, 1.0f, 0), Color(0, 3.0f, 0), Color(0, 0.5f, 0),
                       Color(0, 2.0f, 0)};
    strip.attenuation = Attenuation{0.1f, 0.3f, 1.0f};
    strip.path = makeStripPath(strip);
    std::vector<Light> lights{strip};
    LightingEnvironment environment{lights};
    glm::dvec3 normal = glm::normalize(glm::dvec3(0.1, 1.0, -0.2));
    double previous = 1.0;
    for (int samples : {16, 64, 256, 1024, 4096}) {
        std::get<StripLight>(lights[0]).samples = samples;
        double worst = 0.0;
        for (Vec3 position : {Vec3(0.0f, -0.5f, 0.0f), Vec3(1.0f, 0.2f, 0.5f),
                              Vec3(-2.0f, -1.0f, -1.0f), Vec3(0.3f, 0.5f, -0.2f)}) {
            ShadingPoint point{position, Vec3(normal), Vec3(normal), &material};
            double engine = shade(point, environment).g;
            double reference = curvedStripReference(strip, glm::dvec3(position), normal);
            worst = std::max(worst, std::abs(engine / reference - 1.0));
        }
        SCOPED_TRACE(::testing::Message() << samples << " samples: error " << worst);
        EXPECT_LT(worst, previous);
        previous = worst;
    }
    // What is left is float arithmetic and the chords' 1e-3 flattening.
    EXPECT_LT(previous, 1e-3);
}

// Deterministic offsets, hashed from each point's coordinates: with few samples the
// error is noise from point to point, not bands. Neighbouring points' errors (a pixel
// apart on a floor) are uncorrelated; one offset for all points would make them ~1.
TEST(StripLight, TheSamplePatternIsNoiseNotBands) {
    StripLight strip = straightStrip(2);
    Material material = lambertOnly();
    std::vector<Light> lights{strip};
    LightingEnvironment environment{lights};
    constexpr int kSide = 64;
    std::vector<double> errors;
    for (int y = 0; y < kSide; ++y) {
        for (int x = 0; x < kSide; ++x) {
            Vec3 position(-0.8f + 0.005f * x, 0.0f, -0.2f + 0.005f * y);
            ShadingPoint point{position, Vec3(0, 1, 0), Vec3(0, 1, 0), &material};
            double exact = references::straightStripIrradiance(
                glm::dvec3(strip.points[0]), glm::dvec3(strip.points[1]),
                glm::dvec3(position), glm::dvec3(0, 1, 0), 1.0);
            errors.push_back(shade(point, environment).r / exact - 1.0);
        }
    }
    double mean = 0.0;
    for (double e : errors) mean += e;
    mean /= double(errors.size());
    double variance = 0.0, neighbours = 0.0;
    for (int y = 0; y < kSide; ++y) {
        for (int x = 0; x < kSide; ++x) {
            double e = errors[size_t(y * kSide + x)] - mean;
            variance += e * e;
            if (x + 1 < kSide)
                neighbours += e * (errors[size_t(y * kSide + x + 1)] - mean);
        }
    }
    double correlation = neighbours / variance * kSide / (kSide - 1);
    EXPECT_GT(variance / double(errors.size()), 1e-4);  // two samples: visibly noisy
    EXPECT_LT(std::abs(correlation), 0.1);
    EXPECT_LT(std::abs(mean), 0.02);  // and unbiased on average
}

// Extremes: points on the axis, at the ends and just past them; a strip of 10^5
// segments and one 10^-6 long. Every value finite.
TEST(StripLight, ExtremesStayFinite) {
    Material material;
    material.specular = Color(0.5f);
    material.shininess = 50.0f;
    std::vector<StripLight> strips(3);
    strips[0] = straightStrip(0);  // auto
    strips[0].attenuation = Attenuation{0.0f, 0.0f, 1.0f};
    for (int i = 0; i <= 100000; ++i)
        strips[1].points.push_back(
            Vec3(1e-5f * float(i), 2.0f + 0.1f * float(i % 2), 0.0f));
    strips[2].points = {Vec3(0.0f, 1.0f, 1.0f), Vec3(1e-6f, 1.0f, 1.0f)};
    strips[2].samples = 0;
    strips[2].attenuation = Attenuation{0.0f, 0.0f, 1.0f};
    for (StripLight& s : strips) s.path = makeStripPath(s);
    EXPECT_EQ(strips[1].path->chordCount(), 100000u);
    std::vector<Light> lights(strips.begin(), strips.end());
    LightingEnvironment environment{lights};
    for (Vec3 position :
         {strips[0].points[0], strips[0].points[1],
          0.5f * (strips[0].points[0] + strips[0].points[1]),
          strips[0].points[1] + Vec3(1e-7f, 0.0f, 0.0f), strips[1].points[7],
          strips[2].points[0], Vec3(0.5f, 0.0f, 0.5f)}) {
        for (Vec3 normal : {Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(1, 0, 0)}) {
            ShadingPoint point{position, normal, Vec3(0, 1, 0), &material};
            Color c = shade(point, environment);
            EXPECT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b))
                << position.x << " " << position.y << " " << position.z;
            EXPECT_GE(std::min({c.r, c.g, c.b}), 0.0f);
        }
    }
}

}  // namespace
}  // namespace illum
