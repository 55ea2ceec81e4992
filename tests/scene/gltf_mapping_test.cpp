// The glTF mapping's closed forms (gltf_mapping.h).

#include "engine/scene/gltf_mapping.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace illum {
namespace {

constexpr double kPi = 3.14159265358979323846;

double chapterFalloff(const Attenuation& a, double d) {
    return 1.0 / (a.a0 + a.a1 * d + a.a2 * d * d);
}

// The integral over [0, r] of d^2 f(d), by the midpoint rule.
template <typename F>
double lightWithin(double range, F falloff) {
    constexpr int kSteps = 200000;
    double sum = 0.0, step = range / kSteps;
    for (int i = 0; i < kSteps; ++i) {
        double d = (i + 0.5) * step;
        sum += d * d * falloff(d) * step;
    }
    return sum;
}

// A Lambert surface of albedo rho lit by the chapter's k_d I_i (N.L) f_rad, with
// k_d = rho and I_i from the photometric intensity, has a physically based renderer's
// radiance: rho E (N.L) / pi under a sun of E W/m^2 (683 E lux), rho I (N.L) / (pi d^2)
// at distance d from a point light of I W/sr (683 I cd).
TEST(GltfMapping, PhotometricIntensityGivesLambertRadiance) {
    const double rho = 0.8, cosine = 0.6;
    for (double watts : {0.5, 2.0, 3.0, 1000.0}) {
        double sun = rho * intensityFromPhotometric(683.0 * watts) * cosine;
        EXPECT_NEAR(sun, rho * watts * cosine / kPi, 1e-12 * watts);
        for (double d : {0.5, 3.0, 40.0}) {
            Attenuation inverseSquare = attenuationForRange(std::nullopt);
            double point = rho * intensityFromPhotometric(683.0 * watts) * cosine *
                           chapterFalloff(inverseSquare, d);
            EXPECT_NEAR(point, rho * watts * cosine / (kPi * d * d), 1e-12 * watts);
        }
    }
    // Blender's exporter: a 300 W point light is 300 / (4 pi) W/sr, 16305.4 cd; a
    // 2 W/m^2 sun is 1366 lux.
    EXPECT_NEAR(intensityFromPhotometric(300.0 / (4.0 * kPi) * 683.0),
                300.0 / (4.0 * kPi * kPi), 1e-12);
    EXPECT_NEAR(intensityFromPhotometric(1366.0), 2.0 / kPi, 1e-12);
    // The exporter's inverse gives every float back.
    for (float i : {1.0f, 0.3f, 7.599f, 1e-20f, 3e20f, 0.15f}) {
        EXPECT_EQ(float(intensityFromPhotometric(photometricFromIntensity(double(i)))),
                  i);
    }
}

TEST(GltfMapping, RangeDeliversTheSameLightWithinIt) {
    for (double range : {0.5, 1.0, 10.0, 250.0}) {
        Attenuation a = attenuationForRange(range);
        EXPECT_EQ(a.a0, 0.0f);
        EXPECT_EQ(a.a2, 1.0f);
        double chapter =
            lightWithin(range, [&](double d) { return chapterFalloff(a, d); });
        double gltf =
            lightWithin(range, [&](double d) { return gltfRangeFalloff(d, range); });
        EXPECT_NEAR(chapter / gltf, 1.0, 1e-4) << "range " << range;
    }
    EXPECT_NEAR(rangeLinearFactor(), 0.0752, 1e-4);
}

TEST(GltfMapping, NoRangeIsTheInverseSquare) {
    Attenuation a = attenuationForRange(std::nullopt);
    for (double d : {0.1, 1.0, 7.0})
        EXPECT_DOUBLE_EQ(chapterFalloff(a, d), gltfRangeFalloff(d, std::nullopt));
}

double chapterSpot(double angle, double cutoff, double exponent) {
    return angle <= cutoff ? std::pow(std::cos(angle), exponent) : 0.0;
}

// The squared difference over the cone's solid angle, as fitSpotCone minimizes it.
double coneError(double cutoff, double exponent, double inner, double outer) {
    constexpr int kSteps = 4000;
    double sum = 0.0;
    for (int i = 0; i < kSteps; ++i) {
        double angle = (i + 0.5) * outer / kSteps;
        double e =
            chapterSpot(angle, cutoff, exponent) - gltfSpotFalloff(angle, inner, outer);
        sum += e * e * std::sin(angle);
    }
    return sum;
}

TEST(GltfMapping, SpotExponentIsTheLeastSquaresOne) {
    for (auto [inner, outer] : {std::pair{0.0, kPi / 4},
                                {0.2, 0.6},
                                {0.5, 0.52},
                                {0.0, 0.05},
                                {1.2, kPi / 2}}) {
        SpotConeFit fit = fitSpotCone(inner, outer);
        double cutoff = std::acos(double(fit.cosCutoff));
        EXPECT_GE(cutoff, inner - 1e-6);
        EXPECT_LE(cutoff, outer + 1e-6);
        // Moving either parameter makes the fit worse (within the integration's noise).
        double best = coneError(cutoff, fit.angularExponent, inner, outer);
        double slack = 1e-3 * best + 1e-9;
        for (double step : {0.05, -0.05}) {
            EXPECT_LE(best, coneError(cutoff, fit.angularExponent * (1.0 + step), inner,
                                      outer) +
                                slack)
                << inner << " " << outer;
            double moved = std::clamp(cutoff + step * (outer - inner), inner, outer);
            EXPECT_LE(best, coneError(moved, fit.angularExponent, inner, outer) + slack)
                << inner << " " << outer;
        }
        // Its largest difference, by a finer search of its own.
        double largest = 0.0;
        for (int i = 0; i <= 20000; ++i) {
            double angle = i * outer / 20000;
            largest = std::max(largest,
                               std::abs(chapterSpot(angle, cutoff, fit.angularExponent) -
                                        gltfSpotFalloff(angle, inner, outer)));
        }
        EXPECT_NEAR(fit.largestDifference, largest, 2e-2);
        std::printf(
            "spot inner %.3f outer %.3f: theta_e %.3f, a_e %.3f, largest difference "
            "%.3f\n",
            inner, outer, cutoff, fit.angularExponent, fit.largestDifference);
    }
}

TEST(GltfMapping, RoughnessAndShininessInvert) {
    EXPECT_EQ(shininessFromRoughness(1.0f), 1.0f);
    EXPECT_EQ(shininessFromRoughness(0.0f), kMaxGltfShininess);
    float previous = kMaxGltfShininess + 1.0f;
    for (float roughness = 0.0f; roughness <= 1.0f; roughness += 0.01f) {
        float shininess = shininessFromRoughness(roughness);
        EXPECT_LE(shininess, previous);  // rougher is broader
        previous = shininess;
        if (shininess > 1.0f && shininess < kMaxGltfShininess) {
            EXPECT_NEAR(roughnessFromShininess(shininess), roughness, 1e-4f);
        }
    }
    for (float n : {1.0f, 2.0f, 32.0f, 500.0f, kMaxGltfShininess})
        EXPECT_NEAR(shininessFromRoughness(roughnessFromShininess(n)), n, 1e-3f * n);
}

TEST(GltfMapping, MetallicRoughnessLobes) {
    Color base(0.8f, 0.4f, 0.2f);
    GltfSurface dielectric =
        surfaceFromMetallicRoughness(base, 0.0f, 1.5f, 1.0f, Color(1.0f));
    EXPECT_EQ(dielectric.diffuse, base);
    EXPECT_NEAR(dielectric.specular.g, 0.04f, 1e-7f);
    GltfSurface metal = surfaceFromMetallicRoughness(base, 1.0f, 1.5f, 1.0f, Color(1.0f));
    EXPECT_EQ(metal.diffuse, Color(0.0f));
    EXPECT_EQ(metal.specular, base);
    GltfSurface noSpecular =
        surfaceFromMetallicRoughness(base, 0.0f, 1.5f, 0.0f, Color(1.0f));
    EXPECT_EQ(noSpecular.specular, Color(0.0f));
    GltfSurface tinted =
        surfaceFromMetallicRoughness(base, 0.0f, 1.5f, 1.0f, Color(100.0f, 1.0f, 0.0f));
    EXPECT_EQ(tinted.specular.r, 1.0f);  // clamped, as KHR_materials_specular says
    EXPECT_EQ(tinted.specular.b, 0.0f);
}

}  // namespace
}  // namespace illum
