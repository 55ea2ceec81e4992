// Lecture 07 §V.B: the transmission vector against Snell's law.

#include "engine/shading/optics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>

#include "engine/shading/fog.h"
#include "tests/test_scenes.h"

namespace illum {
namespace {

using testing::randomUnit;

TEST(Refract, TransmissionVectorObeysSnellsLaw) {
    std::mt19937 random(11);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    int refracted = 0, reflected = 0;
    for (int i = 0; i < 100000; ++i) {
        Vec3 normal = randomUnit(random);
        Vec3 toIncident = randomUnit(random);
        if (glm::dot(normal, toIncident) < 0.0f) toIncident = -toIncident;
        if (i % 10 == 0) {  // grazing: cos(theta_i) towards 0
            toIncident =
                glm::normalize(toIncident - glm::dot(toIncident, normal) * normal +
                               1e-6f * float(i % 7) * normal);
        }
        float eta = 0.05f * std::pow(400.0f, unit(random));  // 0.05 .. 20
        float nIncident = eta, nRefracted = 1.0f;
        std::optional<Vec3> t = refract(toIncident, normal, nIncident, nRefracted);
        double sinI = glm::length(glm::dvec3(glm::cross(normal, toIncident)));
        if (!t) {
            EXPECT_GT(eta * sinI, 1.0 - 1e-5) << "TIR below the critical angle";
            ++reflected;
            continue;
        }
        ++refracted;
        ASSERT_NEAR(glm::length(*t), 1.0f, 1e-5f);
        EXPECT_LT(glm::dot(*t, normal), 1e-6f) << "T must cross the surface";
        double sinR = glm::length(glm::dvec3(glm::cross(normal, *t)));
        EXPECT_NEAR(sinR, eta * sinI, 2e-4 * std::max(1.0, double(eta))) << "eta " << eta;
        // Coplanar with N and L.
        EXPECT_NEAR(glm::dot(*t, glm::normalize(glm::cross(normal, toIncident))), 0.0f,
                    1e-4f);
    }
    EXPECT_GT(refracted, 1000);
    EXPECT_GT(reflected, 1000);
}

TEST(Refract, EtaOneBendsNothing) {
    std::mt19937 random(5);
    for (int i = 0; i < 1000; ++i) {
        Vec3 normal = randomUnit(random), toIncident = randomUnit(random);
        if (glm::dot(normal, toIncident) < 0.0f) toIncident = -toIncident;
        std::optional<Vec3> t = refract(toIncident, normal, 1.5f, 1.5f);
        ASSERT_TRUE(t);
        EXPECT_NEAR(glm::length(*t + toIncident), 0.0f, 1e-5f);
    }
}

TEST(Refract, AirToGlassAtFortyFiveDegrees) {
    Vec3 normal(0, 0, 1),
        toIncident(std::sin(radians(45.0f)), 0, std::cos(radians(45.0f)));
    Vec3 t = *refract(toIncident, normal, 1.0f, 1.5f);
    EXPECT_NEAR(std::asin(-t.x) * 180.0 / kPi, 28.1255, 1e-3);  // sin r = sin 45 / 1.5
}

TEST(Refract, TotalInternalReflectionStartsAtTheCriticalAngle) {
    for (float n : {1.33f, 1.5f, 2.4f, 20.0f}) {
        double critical = std::asin(1.0 / n);
        Vec3 normal(0, 0, 1);
        auto at = [&](double angle) {
            return Vec3(float(std::sin(angle)), 0.0f, float(std::cos(angle)));
        };
        EXPECT_TRUE(refract(at(critical - 1e-6), normal, n, 1.0f)) << n;
        EXPECT_FALSE(refract(at(critical + 1e-6), normal, n, 1.0f)) << n;
    }
}

TEST(Refract, SlabDisplacesTheRayParallel) {
    // Through a slab of thickness t: out parallel to in, shifted by t sin(i - r) / cos r.
    float thickness = 0.7f, n = 1.5f;
    for (float degrees : {0.0f, 20.0f, 45.0f, 70.0f, 85.0f}) {
        double i = radians(degrees);
        Vec3 direction(float(std::sin(i)), 0.0f, -float(std::cos(i)));  // down onto z = 0
        Vec3 inside = *refract(-direction, Vec3(0, 0, 1), 1.0f, n);
        // Leaving through z = -thickness, normal +z on the inside's incoming side is...
        // -(-z)
        Vec3 out = *refract(-inside, Vec3(0, 0, 1), n, 1.0f);
        EXPECT_NEAR(glm::length(out - direction), 0.0f, 1e-5f) << degrees;
        Vec3 exit =
            inside * (thickness / -inside.z);  // from the entry point at the origin
        Vec3 straight = direction * (thickness / -direction.z);
        double shift = glm::length(glm::cross(exit - straight, direction));
        double r = std::asin(std::sin(i) / n);
        EXPECT_NEAR(shift, thickness * std::sin(i - r) / std::cos(r), 1e-5) << degrees;
    }
}

TEST(Fog, FactorIsExponentialInDistance) {
    EXPECT_FLOAT_EQ(fogFactor(0.0f, 1e6f), 1.0f);                 // rho = 0: no fog
    EXPECT_NEAR(fogFactor(0.25f, 4.0f), std::exp(-1.0f), 1e-7f);  // d = 1 / rho: e^-1
    EXPECT_EQ(fogFactor(1e6f, 1.0f), 0.0f);                       // dense: all fog
    Color fogged = applyFog(Color(1, 0, 0), 0.25f, Color(0, 0, 1));
    EXPECT_NEAR(glm::length(fogged - Color(0.25f, 0, 0.75f)), 0.0f, 1e-7f);
}

// Fresnel: closed forms at normal incidence, Brewster's angle and past the critical
// angle; R + T = 1 holds by construction, so the transmitted share is checked against
// Snell's law's energy balance instead (the flux transmission of the s wave).
TEST(Fresnel, NormalIncidenceIsTheSquaredIndexRatio) {
    for (float n : {1.33f, 1.5f, 2.0f, 2.42f}) {
        double expected = std::pow((n - 1.0) / (n + 1.0), 2.0);
        EXPECT_NEAR(fresnelExact(1.0f, 1.0f, n), expected, 1e-7) << n;
        EXPECT_NEAR(fresnelExact(1.0f, n, 1.0f), expected, 1e-7) << n;  // either way
        EXPECT_NEAR(fresnelSchlick(1.0f, 1.0f, n), expected, 1e-7) << n;
    }
    EXPECT_NEAR(fresnelExact(1.0f, 1.0f, 1.5f), 0.04, 1e-7);
}

TEST(Fresnel, EqualIndicesReflectNothing) {
    for (float cosine : {0.0f, 0.3f, 1.0f}) {
        EXPECT_EQ(fresnelExact(cosine, 1.5f, 1.5f), 0.0f);
        EXPECT_EQ(fresnelSchlick(cosine, 1.5f, 1.5f), 0.0f);
    }
}

TEST(Fresnel, AtBrewstersAngleThePWaveIsNotReflected) {
    for (float n : {1.33f, 1.5f, 2.0f}) {
        double brewster = std::atan(double(n));  // tan(theta_B) = n_r / n_i
        FresnelTerms terms = fresnelDielectric(float(std::cos(brewster)), 1.0f, n);
        EXPECT_NEAR(terms.p, 0.0, 1e-12) << n;
        EXPECT_GT(terms.s, 0.01) << n;
    }
}

TEST(Fresnel, TotalInternalReflectionIsOne) {
    float critical = std::sqrt(1.0f - 1.0f / (1.5f * 1.5f));  // cos(41.8 degrees)
    EXPECT_EQ(fresnelExact(critical * 0.99f, 1.5f, 1.0f), 1.0f);
    EXPECT_EQ(fresnelSchlick(critical * 0.99f, 1.5f, 1.0f), 1.0f);
    EXPECT_LT(fresnelExact(critical * 1.01f, 1.5f, 1.0f), 1.0f);
}

TEST(Fresnel, GrazingIncidenceReflectsEverything) {
    EXPECT_NEAR(fresnelExact(0.0f, 1.0f, 1.5f), 1.0f, 1e-6);
    EXPECT_NEAR(fresnelSchlick(0.0f, 1.0f, 1.5f), 1.0f, 1e-6);
}

TEST(Fresnel, TheTransmittedShareCarriesTheTransmittedFlux) {
    // Energy: 1 - R_s = (n_t cos t / n_i cos i) t_s^2 with t_s = 2 n_i cos i /
    // (n_i cos i + n_t cos t), the Fresnel amplitude transmission of the s wave.
    float ni = 1.0f, nt = 1.5f;
    for (float degrees : {0.0f, 30.0f, 60.0f, 85.0f}) {
        double cosI = std::cos(radians(degrees));
        double sinT = ni / nt * std::sin(radians(degrees));
        double cosT = std::sqrt(1.0 - sinT * sinT);
        double ts = 2.0 * ni * cosI / (ni * cosI + nt * cosT);
        double transmitted = nt * cosT / (ni * cosI) * ts * ts;
        FresnelTerms terms = fresnelDielectric(float(cosI), ni, nt);
        EXPECT_NEAR(terms.s + transmitted, 1.0, 1e-6) << degrees;
    }
}

// fresnelSplit returns cos(theta_t) with F: Snell's law n_i sin(theta_i) = n_t
// sin(theta_t) holds for it, it agrees with refract()'s direction, and it is 0 under
// total internal reflection, which it flags exactly where refract() finds none.
TEST(Fresnel, TheSplitCarriesSnellsCosineAndTotalReflection) {
    const Vec3 normal(0, 0, 1);
    for (auto [ni, nt] :
         {std::pair{1.0f, 1.5f}, {1.5f, 1.0f}, {1.33f, 2.42f}, {2.0f, 1.2f}}) {
        for (float degrees = 0.0f; degrees <= 89.5f; degrees += 0.5f) {
            SCOPED_TRACE(::testing::Message() << ni << " -> " << nt << " at " << degrees);
            float cosine = float(std::cos(radians(degrees)));
            Vec3 toIncident(std::sqrt(std::max(0.0f, 1.0f - cosine * cosine)), 0.0f,
                            cosine);
            for (bool exact : {true, false}) {
                FresnelSplit split = fresnelSplit(exact, cosine, ni, nt);
                EXPECT_EQ(split.reflectance, exact ? fresnelExact(cosine, ni, nt)
                                                   : fresnelSchlick(cosine, ni, nt));
                std::optional<Vec3> t = refract(toIncident, normal, ni, nt);
                ASSERT_EQ(split.totalInternalReflection, !t.has_value());
                if (split.totalInternalReflection) {
                    EXPECT_EQ(split.reflectance, 1.0f);
                    EXPECT_EQ(split.cosRefracted, 0.0);
                    continue;
                }
                double sinI = std::sqrt(1.0 - double(cosine) * cosine);
                double sinT = std::sqrt(1.0 - split.cosRefracted * split.cosRefracted);
                EXPECT_NEAR(ni * sinI, nt * sinT, 1e-5);
                EXPECT_NEAR(split.cosRefracted, -t->z, 1e-5);
            }
        }
    }
    FresnelSplit same = fresnelSplit(true, 0.3f, 1.5f, 1.5f);  // no interface
    EXPECT_EQ(same.reflectance, 0.0f);
    EXPECT_DOUBLE_EQ(same.cosRefracted, double(0.3f));
    EXPECT_FALSE(same.totalInternalReflection);
}

// Schlick's largest error for n = 1.5 is about 0.036, near 85 degrees.
TEST(Fresnel, SchlickStaysCloseToTheExactCurve) {
    for (float degrees = 0.0f; degrees <= 89.0f; degrees += 1.0f) {
        float cosine = float(std::cos(radians(degrees)));
        EXPECT_NEAR(fresnelSchlick(cosine, 1.0f, 1.5f), fresnelExact(cosine, 1.0f, 1.5f),
                    0.04)
            << degrees;
    }
}

// Birefringence (the chapter's §V.B-iv-a aside): the extraordinary wave against the
// uniaxial crystal's closed forms.

constexpr float kCalciteOrdinary = 1.658f, kCalciteExtraordinary = 1.486f;

// tan(rho) = (n_o^2 - n_e^2) sin(theta) cos(theta) / (n_e^2 cos^2 + n_o^2 sin^2), theta
// the wave normal's angle to the optic axis.
double walkOffTangent(double theta, double no, double ne) {
    double s = std::sin(theta), c = std::cos(theta);
    return (no * no - ne * ne) * s * c / (ne * ne * c * c + no * no * s * s);
}

TEST(Birefringence, NormalIncidenceWalksOffByTheClosedFormAngle) {
    const Vec3 into(0.0f, 0.0f, -1.0f);
    for (double degrees : {5.0, 20.0, 45.0, 60.0, 85.0}) {
        double theta = degrees * M_PI / 180.0;
        // The axis in the xz-plane at theta from the wave normal.
        Vec3 axis(float(std::sin(theta)), 0.0f, -float(std::cos(theta)));
        UniaxialCrystal calcite{axis, kCalciteOrdinary, kCalciteExtraordinary};
        std::optional<ExtraordinaryWave> wave =
            extraordinaryWave(Vec3(0.0f), into, calcite);
        ASSERT_TRUE(wave);
        // The wave vector stays along the normal, with the index n(theta).
        double c = std::cos(theta), s = std::sin(theta);
        double index =
            1.0 / std::sqrt(c * c / (kCalciteOrdinary * kCalciteOrdinary) +
                            s * s / (kCalciteExtraordinary * kCalciteExtraordinary));
        EXPECT_NEAR(glm::length(wave->waveVector), index, 1e-6) << degrees;
        EXPECT_NEAR(glm::dot(glm::normalize(wave->waveVector), into), 1.0, 1e-7);
        // The ray leaves the normal by rho, in the plane of the axis, away from the axis
        // (calcite is a negative crystal: n_e < n_o).
        double tangent = walkOffTangent(theta, kCalciteOrdinary, kCalciteExtraordinary);
        Vec3 ray = wave->direction;
        EXPECT_NEAR(ray.y, 0.0, 1e-7);
        EXPECT_NEAR(-ray.x / -ray.z, tangent, 2e-6) << degrees;
        if (degrees == 45.0) {
            EXPECT_NEAR(std::atan(tangent) * 180.0 / M_PI, 6.23, 0.01);
        }
    }
}

TEST(Birefringence, NoWalkOffAlongOrAcrossTheAxis) {
    const Vec3 into(0.0f, -1.0f, 0.0f);
    for (Vec3 axis : {Vec3(0, 1, 0), Vec3(1, 0, 0), Vec3(0, 0, 1)}) {
        UniaxialCrystal calcite{axis, kCalciteOrdinary, kCalciteExtraordinary};
        std::optional<ExtraordinaryWave> wave =
            extraordinaryWave(Vec3(0.0f), into, calcite);
        ASSERT_TRUE(wave);
        EXPECT_NEAR(glm::distance(wave->direction, into), 0.0, 1e-7);
        // Along the axis both waves have n_o; across it the extraordinary one has n_e.
        float expected = axis.y != 0.0f ? kCalciteOrdinary : kCalciteExtraordinary;
        EXPECT_NEAR(glm::length(wave->waveVector), expected, 1e-6);
    }
}

TEST(Birefringence, ObliqueWavesKeepTheTangentAndLieOnTheIndexEllipsoid) {
    std::mt19937 random(18);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    int transmitted = 0, reflected = 0;
    for (int i = 0; i < 20000; ++i) {
        Vec3 normal = randomUnit(random);  // on the incident side
        Vec3 axis = randomUnit(random);
        Vec3 toIncident = randomUnit(random);
        if (glm::dot(normal, toIncident) < 0.0f) toIncident = -toIncident;
        float nIncident = 1.0f + 1.5f * unit(random);  // 1 .. 2.5: some reflect totally
        float no = 1.3f + 0.5f * unit(random), ne = 1.3f + 0.5f * unit(random);
        UniaxialCrystal crystal{axis, no, ne};
        Vec3 tangential = tangentialPart(-nIncident * toIncident, normal);
        std::optional<ExtraordinaryWave> wave =
            extraordinaryWave(tangential, -normal, crystal);
        if (!wave) {
            // No extraordinary wave only where even the smaller index is passed.
            EXPECT_GT(glm::length(tangential), std::min(no, ne) - 1e-4f);
            ++reflected;
            continue;
        }
        ++transmitted;
        glm::dvec3 k(wave->waveVector);
        EXPECT_NEAR(glm::dot(k, crystal.inverseSquareIndex(k)), 1.0, 1e-5);  // k^T M k
        EXPECT_NEAR(glm::distance(tangentialPart(wave->waveVector, normal), tangential),
                    0.0, 1e-5);
        EXPECT_LT(glm::dot(wave->direction, normal), 0.0f);  // the ray goes in
        // The ray is the ellipsoid's normal: along M k.
        glm::dvec3 mk = glm::normalize(crystal.inverseSquareIndex(k));
        EXPECT_NEAR(glm::distance(glm::dvec3(wave->direction), mk), 0.0, 1e-6);
        // Its index lies between n_o and n_e.
        double index = glm::length(k);
        EXPECT_GE(index, std::min(no, ne) - 1e-5);
        EXPECT_LE(index, std::max(no, ne) + 1e-5);
    }
    EXPECT_GT(transmitted, 10000);
    EXPECT_GT(reflected, 100);
}

TEST(Birefringence, EqualIndicesRefractAsSnellsLaw) {
    std::mt19937 random(19);
    for (int i = 0; i < 10000; ++i) {
        Vec3 normal = randomUnit(random), axis = randomUnit(random);
        Vec3 toIncident = randomUnit(random);
        if (glm::dot(normal, toIncident) < 0.0f) toIncident = -toIncident;
        UniaxialCrystal isotropic{axis, 1.5f, 1.5f};
        std::optional<ExtraordinaryWave> wave =
            extraordinaryWave(tangentialPart(-toIncident, normal), -normal, isotropic);
        std::optional<Vec3> snell = refract(toIncident, normal, 1.0f, 1.5f);
        ASSERT_TRUE(wave && snell);
        EXPECT_NEAR(glm::distance(wave->direction, *snell), 0.0, 1e-6);
        EXPECT_NEAR(glm::length(wave->waveVector), 1.5, 1e-6);
    }
}

TEST(Birefringence, ReflectionInsideKeepsTheTangentAndTurnsBack) {
    // An extraordinary wave meeting a face from inside, reflected into the crystal: the
    // other root of the same quadratic, its ray pointing back in.
    UniaxialCrystal calcite{glm::normalize(Vec3(1, 1, 0)), kCalciteOrdinary,
                            kCalciteExtraordinary};
    const Vec3 face(0.0f, 1.0f, 0.0f);  // the crystal below, the wave going up
    std::optional<ExtraordinaryWave> down = extraordinaryWave(
        Vec3(1.2f, 0.0f, 0.3f), -face, calcite);  // a steep wave going down
    ASSERT_TRUE(down);
    Vec3 up = -down->waveVector;  // the same wave travelling up, to the face
    std::optional<ExtraordinaryWave> back =
        extraordinaryWave(tangentialPart(up, face), -face, calcite);
    ASSERT_TRUE(back);
    EXPECT_LT(back->direction.y, 0.0f);
    EXPECT_NEAR(
        glm::distance(tangentialPart(back->waveVector, face), tangentialPart(up, face)),
        0.0, 1e-6);
}

}  // namespace
}  // namespace illum
