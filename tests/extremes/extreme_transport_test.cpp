// Extremes of transmission and fog (Lecture 07 §V-VI): eta 0.01..100, normal to grazing
// incidence, the critical angle, K_t 0 and 1, maxDepth 0 and 100, fog density 0..1e6 and
// surfaces at 1e-6..1e12; float against double for refraction and fog.

#include <gtest/gtest.h>

#include <cfloat>
#include <chrono>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "engine/math/transform.h"
#include "engine/shading/fog.h"
#include "engine/shading/optics.h"
#include "tests/extremes/extremes_support.h"
#include "tests/test_scenes.h"

namespace illum::extremes {
namespace {

// The refract() of before docs/stability.md's fix, all in float: kept here to measure it.
std::optional<Vec3> refractInFloat(const Vec3& toIncident, const Vec3& normal,
                                   float nIncident, float nRefracted) {
    float eta = nIncident / nRefracted;
    float cosIncident = std::clamp(glm::dot(normal, toIncident), 0.0f, 1.0f);
    float cos2Refracted =
        std::fma(eta * cosIncident, eta * cosIncident, (1.0f - eta) * (1.0f + eta));
    if (cos2Refracted < 0.0f) return std::nullopt;
    float cosRefracted = std::sqrt(cos2Refracted);
    Vec3 transmitted = (eta * cosIncident - cosRefracted) * normal - eta * toIncident;
    return glm::normalize(transmitted);
}

// The reference: Snell's law in long double from the same float inputs.
std::optional<glm::dvec3> refractReference(const Vec3& toIncident, const Vec3& normal,
                                           float nIncident, float nRefracted) {
    long double lx = toIncident.x, ly = toIncident.y, lz = toIncident.z;
    long double nx = normal.x, ny = normal.y, nz = normal.z;
    long double eta = (long double)nIncident / (long double)nRefracted;
    long double c = std::clamp(nx * lx + ny * ly + nz * lz, 0.0L, 1.0L);
    long double r = 1.0L - eta * eta * (1.0L - c * c);
    if (r < 0.0L) return std::nullopt;
    long double k = eta * c - std::sqrt(r);
    long double tx = k * nx - eta * lx, ty = k * ny - eta * ly, tz = k * nz - eta * lz;
    long double length = std::sqrt(tx * tx + ty * ty + tz * tz);
    return glm::dvec3(double(tx / length), double(ty / length), double(tz / length));
}

double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// L at incidence cosine c in the xz-plane, N = +z.
Vec3 incidentAt(double c) {
    return Vec3(float(std::sqrt(std::max(0.0, 1.0 - c * c))), 0.0f, float(c));
}

// ---- eta 0.01..100 and incidence normal..grazing --------------------------------------

TEST(ExtremeRefraction, EtaAndIncidenceLimitsGiveUnitVectorsObeyingSnell) {
    Vec3 n(0, 0, 1);
    for (float eta : {0.01f, 0.1f, 0.5f, 1.0f, 1.5f, 2.0f, 10.0f, 100.0f}) {
        for (double c : {1.0, 0.9, 0.5, 0.1, 1e-3, 1e-5, 1e-7, 0.0}) {
            Vec3 l = incidentAt(c);
            std::optional<Vec3> t = refract(l, n, eta, 1.0f);
            std::optional<glm::dvec3> reference = refractReference(l, n, eta, 1.0f);
            ASSERT_EQ(bool(t), bool(reference)) << "eta " << eta << " cos " << c;
            if (!t) continue;
            ASSERT_TRUE(std::isfinite(t->x) && std::isfinite(t->y) &&
                        std::isfinite(t->z));
            EXPECT_NEAR(glm::length(*t), 1.0f, 1e-6f);
            EXPECT_LE(t->z, 0.0f);  // crosses the surface (or grazes it)
            EXPECT_LT(angleBetween(glm::dvec3(*t), *reference), 1e-6)
                << "eta " << eta << " cos " << c;
            if (c == 1.0) {
                EXPECT_EQ(*t, Vec3(0, 0, -1));  // normal incidence goes straight on
            }
        }
    }
    // eta = 0.01 (into a dense medium): T is within asin(0.01) of -N at any incidence.
    std::optional<Vec3> t = refract(incidentAt(1e-7), n, 1.0f, 100.0f);
    ASSERT_TRUE(t);
    EXPECT_LT(angleBetween(glm::dvec3(*t), glm::dvec3(0, 0, -1)), std::asin(0.01) + 1e-6);
}

TEST(ExtremeRefraction, AtTheCriticalAngleTheDecisionMatchesExactArithmetic) {
    // For each eta, the floats of cos(theta_i) nearest to the critical cosine
    // sqrt(1 - 1/eta^2): either TIR, or a unit T nearly tangent to the surface; and the
    // choice is the one long double makes from the same inputs.
    Vec3 n(0, 0, 1);
    int refracted = 0, reflected = 0;
    for (float eta : {1.01f, 1.333f, 1.5f, 2.0f, 10.0f, 100.0f}) {
        double critical = std::sqrt(1.0 - 1.0 / (double(eta) * double(eta)));
        float c = float(critical);
        for (int step = -8; step <= 8; ++step) {
            float cs = c;
            for (int k = 0; k < std::abs(step); ++k)
                cs = std::nextafter(cs, step > 0 ? 2.0f : -1.0f);
            Vec3 l(std::sqrt(std::max(0.0f, std::fma(-cs, cs, 1.0f))), 0.0f, cs);
            std::optional<Vec3> t = refract(l, n, eta, 1.0f);
            std::optional<glm::dvec3> reference = refractReference(l, n, eta, 1.0f);
            EXPECT_EQ(bool(t), bool(reference)) << "eta " << eta << " step " << step;
            if (t) {
                ++refracted;
                EXPECT_NEAR(glm::length(*t), 1.0f, 1e-6f);
                EXPECT_LE(t->z, 0.0f);
                if (reference) {
                    EXPECT_LT(angleBetween(glm::dvec3(*t), *reference), 1e-6);
                }
            } else {
                ++reflected;
            }
        }
    }
    EXPECT_GT(refracted, 0);
    EXPECT_GT(reflected, 0);
}

// Float vs double near the critical angle: the error of T against long double over
// cos(theta_i) within 1e-9..1e-2 (relative) of the critical cosine, for the double
// refract() (asserted <= 1e-6 rad, decisions all right) and the float form it replaced
// (measured and printed: ~1e-4 rad, some decisions wrong). Also the cost of each.
TEST(ExtremeFloatVsDouble, Refraction) {
    Vec3 n(0, 0, 1);
    double worstDouble = 0.0, worstFloat = 0.0;
    int wrongDouble = 0, wrongFloat = 0, cases = 0;
    std::vector<Vec3> inputs;
    std::vector<float> etas;
    for (float eta : {1.01f, 1.333f, 1.5f, 2.4f, 10.0f, 100.0f}) {
        double critical = std::sqrt(1.0 - 1.0 / (double(eta) * double(eta)));
        for (int e = -90; e <= -20; ++e) {
            for (double sign : {-1.0, 1.0}) {
                double c = critical * (1.0 + sign * std::pow(10.0, e / 10.0));
                if (c <= 0.0 || c >= 1.0) continue;
                Vec3 l = incidentAt(c);
                inputs.push_back(l);
                etas.push_back(eta);
                std::optional<glm::dvec3> reference = refractReference(l, n, eta, 1.0f);
                std::optional<Vec3> viaDouble = refract(l, n, eta, 1.0f);
                std::optional<Vec3> viaFloat = refractInFloat(l, n, eta, 1.0f);
                ++cases;
                wrongDouble += bool(viaDouble) != bool(reference);
                wrongFloat += bool(viaFloat) != bool(reference);
                if (reference && viaDouble)
                    worstDouble = std::max(
                        worstDouble, angleBetween(glm::dvec3(*viaDouble), *reference));
                if (reference && viaFloat)
                    worstFloat = std::max(
                        worstFloat, angleBetween(glm::dvec3(*viaFloat), *reference));
            }
        }
    }
    // Cost: nanoseconds per call over the same inputs.
    auto timeIt = [&](auto&& f) {
        float sink = 0.0f;
        auto start = std::chrono::steady_clock::now();
        for (int round = 0; round < 2000; ++round)
            for (size_t i = 0; i < inputs.size(); ++i)
                if (auto t = f(inputs[i], n, etas[i], 1.0f)) sink += t->x;
        double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                .count();
        volatile float keep = sink;
        (void)keep;
        return seconds * 1e9 / (2000.0 * double(inputs.size()));
    };
    double nsDouble = timeIt([](auto&&... a) { return refract(a...); });
    double nsFloat = timeIt([](auto&&... a) { return refractInFloat(a...); });
    std::printf(
        "refraction near the critical angle, %d cases: double form worst %.3g rad, %d "
        "wrong TIR decisions, %.1f ns/call; float form worst %.3g rad, %d wrong, %.1f "
        "ns/call\n",
        cases, worstDouble, wrongDouble, nsDouble, worstFloat, wrongFloat, nsFloat);
    EXPECT_EQ(wrongDouble, 0);
    EXPECT_LE(worstDouble, 1e-6);
}

// ---- K_t 0 and 1, maxDepth 0 and 100
// ----------------------------------------------------

// A checkered floor with a glass sphere and a glass box over it, 48 x 32.
Scene glassScene(float kt, float index) {
    Scene scene;
    scene.camera =
        CameraSettings{Vec3(0, 1.5f, 5), Vec3(0, 0.7f, 0), Vec3(0, 1, 0), 45.0f, 48, 32};
    scene.ambientIntensity = Color(0.3f);
    scene.background = Color(0.2f, 0.3f, 0.5f);
    scene.materials = {plainMaterial(Color(0.8f)), plainMaterial(Color(0.1f)),
                       testing::glassMaterial(kt, index)};
    scene.lights = {PointLight{Color(0.9f), Vec3(3, 5, 4), Attenuation{}}};
    scene.meshes.push_back(makeCheckerboard(Vec2(8, 8), glm::ivec2(8, 8), 0, 1));
    scene.spheres = {AnalyticSphere{"ball", Vec3(-0.7f, 0.8f, 0), 0.8f, 2}};
    TriangleMesh box = makeBox(Vec3(1.0f, 1.4f, 0.6f), 2);
    for (Vec3& p : box.positions) p += Vec3(1.0f, 0.7f, 0.3f);
    scene.meshes.push_back(box);
    return scene;
}

TEST(ExtremeTransparency, ZeroIsOpaqueAndOneShowsOnlyWhatIsBehind) {
    // K_t = 0: no secondary ray, the same picture as opaque glass material.
    Scene zero = glassScene(0.0f, 1.5f);
    RenderResult opaque = raycastChecked(zero);
    EXPECT_EQ(opaque.stats.secondaryRays, 0u);
    rasterChecked(zero);
    // K_t = 1, eta = 1, Tf = 1, no fog: I = I_trans exactly, so a pixel seeing only the
    // glass shows what is behind it; with only the background behind, the background.
    Scene one;
    one.camera =
        CameraSettings{Vec3(0, 0, 3), Vec3(0, 0, 0), Vec3(0, 1, 0), 30.0f, 16, 16};
    one.background = Color(0.25f, 0.5f, 0.75f);
    one.ambientIntensity = Color(1.0f);
    one.materials = {testing::glassMaterial(1.0f, 1.0f)};
    one.materials[0].ambient = Color(1.0f);
    one.lights = {PointLight{Color(1.0f), Vec3(0, 0, 3), Attenuation{}}};
    one.spheres = {AnalyticSphere{"glass", Vec3(0.0f), 1.0f, 0}};
    for (TransparencyModel model :
         {TransparencyModel::Refract, TransparencyModel::Blend}) {
        one.settings.transparency = model;
        RenderResult result = raycastChecked(one);
        EXPECT_GT(result.stats.secondaryRays, 0u);
        for (const Color& c : result.image.pixels()) EXPECT_EQ(c, one.background);
    }
    RenderResult raster = rasterChecked(one);
    for (const Color& c : raster.image.pixels()) EXPECT_NEAR(c.b, 0.75f, 1e-6f);
    // And K_t = 1 with glass over the floor renders finite pictures in both models.
    Scene full = glassScene(1.0f, 1.5f);
    raycastChecked(full);
    full.settings.transparency = TransparencyModel::Blend;
    raycastChecked(full);
    rasterChecked(full);
}

TEST(ExtremeTransparency, MaxDepthZeroShowsTheBackgroundAndOneHundredIsBounded) {
    Scene scene = glassScene(0.9f, 1.5f);
    scene.settings.maxDepth = 0;
    RenderResult none = raycastChecked(scene, diagnosticOptions());
    EXPECT_EQ(none.stats.secondaryRays, 0u);
    EXPECT_GT(none.stats.depthCutoffs, 0u);
    // The camera inside a glass sphere (index 2), off its centre: a ray meeting the
    // surface beyond 30 degrees is totally reflected, and inside a sphere every bounce
    // meets it at the same angle, so those paths run to the limit: each pixel's path
    // stays at most 100 secondary rays, and the cut-off is counted.
    Scene deep = glassScene(0.9f, 2.0f);
    deep.spheres[0] = AnalyticSphere{"around", Vec3(0.5f, 1.2f, 4.6f), 1.0f, 2};
    deep.settings.maxDepth = 100;
    RenderResult hundred = raycastChecked(deep, diagnosticOptions());
    EXPECT_GT(hundred.stats.totalInternalReflections, 0u);
    EXPECT_GT(hundred.stats.depthCutoffs, 0u);
    uint32_t longest = 0;
    for (const PathCounters& p : hundred.diagnostics)
        longest = std::max(longest, p.secondaryRays);
    EXPECT_LE(longest, 100u);
    EXPECT_EQ(longest, 100u);
    RenderResult again = raycastChecked(deep);
    EXPECT_EQ(again.image.pixels(), hundred.image.pixels());  // deterministic
}

// ---- eta limits and the critical angle rendered
// -------------------------------------------

TEST(ExtremeRefraction, RendersWithEtaFromOneHundredthToOneHundred) {
    for (float index : {0.01f, 0.5f, 1.0f, 2.0f, 100.0f}) {
        Scene scene = glassScene(0.8f, index);
        RenderResult result = raycastChecked(scene);
        EXPECT_GT(result.stats.secondaryRays, 0u);
        rasterChecked(scene);
    }
}

// ---- fog: rho 0..1e6, surfaces at 1e-6..1e12
// ----------------------------------------------

TEST(ExtremeFog, DensityAndDistanceLimits) {
    Color seen(0.9f, 0.2f, 0.1f), atmosphere(0.5f);
    for (float rho : {0.0f, 1e-12f, 1e-6f, 1.0f, 1e6f}) {
        for (float d : {0.0f, 1e-6f, 1.0f, 1e6f, 1e12f, INFINITY}) {
            if (rho == 0.0f && std::isinf(d))
                continue;  // rho = 0 is no fog: never applied
            float f = fogFactor(rho, d);
            ASSERT_TRUE(std::isfinite(f)) << rho << " " << d;
            EXPECT_GE(f, 0.0f);
            EXPECT_LE(f, 1.0f);
            Color blended = applyFog(seen, f, atmosphere);
            for (int c = 0; c < 3; ++c) {
                EXPECT_TRUE(std::isfinite(blended[c]));
                EXPECT_GE(blended[c], std::min(seen[c], atmosphere[c]) - 1e-7f);
                EXPECT_LE(blended[c], std::max(seen[c], atmosphere[c]) + 1e-7f);
            }
        }
    }
    EXPECT_EQ(fogFactor(0.0f, 1e12f), 1.0f);
    EXPECT_EQ(fogFactor(1e6f, 1e12f), 0.0f);
    EXPECT_EQ(fogFactor(1e6f, 1e-6f), std::exp(-1.0f));
    // Rendered: a quad at 1e-6 (just in front of the eye, filling the view), and one at
    // 1e12, at each density.
    for (float distance : {1e-6f, 1.0f, 1e12f}) {
        for (float rho : {0.0f, 1e-6f, 1.0f, 1e6f}) {
            Scene scene;
            scene.camera =
                CameraSettings{Vec3(0.0f), Vec3(0, 0, -1), Vec3(0, 1, 0), 60.0f, 17,
                               13};  // odd: pixel (8, 6) on the axis
            scene.materials = {plainMaterial(Color(0.8f))};
            scene.lights = {DirectionalLight{Color(1.0f), Vec3(0, 0, -1)}};
            scene.ambientIntensity = Color(0.2f);
            TriangleMesh quad = makeQuad(Vec2(8 * distance, 8 * distance), 0);
            for (Vec3& p : quad.positions) p = Vec3(p.x, p.z, -distance);  // face +z
            for (Vec3& v : quad.normals) v = Vec3(0, 0, 1);
            scene.meshes.push_back(quad);
            scene.fog = Fog{rho, Color(0.5f), true};
            RenderResult result = raycastChecked(scene);
            rasterChecked(scene);
            const Color& centre = result.image.at(8, 6);
            double f = std::exp(-double(rho) * double(distance));
            double expected =
                f * 0.82 + (1.0 - f) * 0.5;  // k_a I_a + k_d N.L = 0.02 + 0.8
            EXPECT_NEAR(centre.g, expected, 1e-5 * std::max(1.0, double(rho) * distance))
                << "rho " << rho << " d " << distance;
        }
    }
}

// Float vs double: fogFactor and the blend against double over rho in 1e-12..1e6 and d in
// 1e-6..1e12. f: relative error <= 1.5e-7 |rho d| + 2.4e-7 where f >= FLT_MIN (the
// product's rounding, amplified by exp), else absolute < FLT_MIN. Blend: error <= 4.8e-7
// of max(I_obj, I_atmo) everywhere (1 - f in float loses 1 - f's relative precision for
// rho d < 2^-24, but the blend's absolute error stays within an ulp).
TEST(ExtremeFloatVsDouble, Fog) {
    double worstFactor = 0.0, worstBlend = 0.0;
    for (int i = -12 * 4; i <= 6 * 4; ++i) {
        for (int j = -6 * 4; j <= 12 * 4; ++j) {
            float rho = float(std::pow(10.0, i / 4.0)),
                  d = float(std::pow(10.0, j / 4.0));
            double x = double(rho) * double(d);
            double exact = std::exp(-x);
            float f = fogFactor(rho, d);
            if (exact >= FLT_MIN) {
                double relative = std::abs(f - exact) / exact;
                worstFactor = std::max(worstFactor, relative / (1.0 + x));
                EXPECT_LE(relative, 1.5e-7 * x + 2.4e-7) << rho << " " << d;
            } else {
                EXPECT_LE(std::abs(f - exact), FLT_MIN);
            }
            for (float seen : {0.0f, 0.3f, 1.0f, 100.0f}) {
                float atmosphere = 0.5f;
                float blended = applyFog(Color(seen), f, Color(atmosphere)).r;
                double exactBlend = exact * seen + (1.0 - exact) * atmosphere;
                double error =
                    std::abs(blended - exactBlend) / std::max(seen, atmosphere);
                worstBlend = std::max(worstBlend, error);
                EXPECT_LE(error, 4.8e-7 + 1.5e-7 * x * exact)
                    << rho << " " << d << " " << seen;
            }
        }
    }
    std::printf(
        "fog: factor worst relative / (1 + rho d) %.3g; blend worst %.3g of max(I, "
        "I_atmo)\n",
        worstFactor, worstBlend);
}

}  // namespace
}  // namespace illum::extremes
