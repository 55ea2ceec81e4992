// Extremes of the lighting parameters (Lecture 07 §II, §IV): n_s, the k coefficients,
// radial and angular attenuation; what the scene reader rejects; float against double for
// attenuation and pow. See docs/stability.md for the table these tests check.

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <random>
#include <vector>

#include "engine/math/fast_pow.h"
#include "engine/shading/lights.h"
#include "engine/shading/phong.h"
#include "engine/shading/phong_lanes.h"
#include "tests/extremes/extremes_support.h"

namespace illum::extremes {
namespace {

// shade() and shadeLanes() (all 16 lanes the same point) of one point.
struct BothPaths {
    Color scalar, lanes;
};

BothPaths shadeBoth(const ShadingPoint& point, const LightingEnvironment& environment) {
    ShadingLanes lanes;
    for (int i = 0; i < kShadingLanes; ++i) lanes.set(i, point, environment);
    ColorLanes out;
    shadeLanes(lanes, environment, out);
    return {shade(point, environment), Color(out.r[5], out.g[5], out.b[5])};
}

// ---- n_s from 1 to 10^6
// ------------------------------------------------------------------

TEST(ExtremeShininess, HighlightIsExactlyOneWhereTheCosineIsOneForAnyExponent) {
    Vec3 n(0, 0, 1);
    for (float ns : {1.0f, 2.0f, 100.0f, 1e4f, 1e5f, 1e6f}) {
        for (SpecularForm form : {SpecularForm::Phong, SpecularForm::Halfway}) {
            // L = V = N: V.R = 1 and N.H = 1 exactly.
            EXPECT_EQ(specularFactor(form, n, n, n, ns), 1.0f) << ns;
            EXPECT_EQ(powUnit(1.0f, ns), 1.0f) << ns;
        }
    }
}

TEST(ExtremeShininess, HighlightStaysFiniteAndInRangeUpToAMillion) {
    std::mt19937 random(7);
    std::normal_distribution<float> gauss;
    for (float ns : {1.0f, 10.0f, 1e3f, 1e6f}) {
        for (int i = 0; i < 2000; ++i) {
            Vec3 n(0, 0, 1);
            Vec3 l = glm::normalize(
                Vec3(gauss(random), gauss(random), std::abs(gauss(random))));
            Vec3 v = glm::normalize(
                Vec3(gauss(random), gauss(random), std::abs(gauss(random))));
            for (SpecularForm form : {SpecularForm::Phong, SpecularForm::Halfway}) {
                float s = specularFactor(form, n, l, v, ns);
                ASSERT_TRUE(std::isfinite(s));
                ASSERT_GE(s, 0.0f);
                ASSERT_LE(s, 1.0f);
            }
        }
    }
}

TEST(ExtremeShininess, RenderWithAMillionIsFiniteInBothPathsAndBothForms) {
    for (SpecularForm form : {SpecularForm::Phong, SpecularForm::Halfway}) {
        Material shiny = plainMaterial(Color(0.5f), Color(1.0f), 1e6f);
        shiny.specularForm = form;
        Scene scene =
            floorScene(PointLight{Color(1.0f), Vec3(0, 2, 0), Attenuation{}}, shiny);
        for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud,
                                 ShadingMode::FastPhong, ShadingMode::Phong}) {
            scene.settings.shading = mode;
            raycastChecked(scene);
            rasterChecked(scene);
        }
    }
}

// ---- k coefficients 0 and 1
// ----------------------------------------------------------------

TEST(ExtremeCoefficients, ZeroGivesBlackAndOneGivesTheClosedForm) {
    Material m;
    m.ambient = m.diffuse = m.specular = Color(0.0f);
    std::vector<Light> lights{PointLight{Color(1.0f), Vec3(0, 0, 2), Attenuation{}}};
    LightingEnvironment environment{lights, Color(1.0f)};
    ShadingPoint point{Vec3(0.0f), Vec3(0, 0, 1), Vec3(0, 0, 1), &m};
    BothPaths zero = shadeBoth(point, environment);
    EXPECT_EQ(zero.scalar, Color(0.0f));
    EXPECT_EQ(zero.lanes, Color(0.0f));
    // k = 1, I_a = 1, light straight above, V = N: I = 1 + 1 (N.L) + 1 (1)^n_s = 3.
    m.ambient = m.diffuse = m.specular = Color(1.0f);
    m.shininess = 50.0f;
    BothPaths one = shadeBoth(point, environment);
    EXPECT_EQ(one.scalar, Color(3.0f));
    EXPECT_EQ(one.lanes, Color(3.0f));
    for (float k : {0.0f, 1.0f}) {
        Material rendered = plainMaterial(Color(k), Color(k), 20.0f);
        rendered.ambient = Color(k);
        Scene scene =
            floorScene(PointLight{Color(1.0f), Vec3(0, 2, 0), Attenuation{}}, rendered);
        RenderResult result = raycastChecked(scene);
        rasterChecked(scene);
        if (k == 0.0f) {
            // Only the background (0.3 at most) remains.
            EXPECT_LE(maxChannel(result.image), 0.3 + 1e-6);
        }
    }
}

// ---- what the scene reader rejects
// ---------------------------------------------------------

std::string withMaterial(const std::string& material) {
    return R"({"camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0], "width": 4, "height": 4},
               "materials": {"m": )" +
           material + R"(},
               "objects": [{"type": "sphere", "material": "m"}]})";
}

std::string withLight(const std::string& light) {
    return R"({"camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0], "width": 4, "height": 4},
               "lights": [)" +
           light + R"(],
               "objects": [{"type": "sphere"}]})";
}

TEST(ExtremeValidation, OutOfRangeParametersAreRejectedWithTheirKeyAndRange) {
    struct Case {
        std::string text, expected;
    };
    std::vector<Case> cases{
        {withMaterial(R"({"shininess": 0.999})"),
         "materials.m.shininess: expected a number >= 1, got 0.999"},
        {withMaterial(R"({"shininess": -5})"),
         "materials.m.shininess: expected a number >= 1"},
        {withMaterial(R"({"diffuse": -0.1})"),
         "materials.m.diffuse: expected a colour: [r, g, b] or one number, each >= 0; "
         "got -0.1"},
        {withMaterial(R"({"specular": [1, -1, 1]})"),
         "materials.m.specular: expected a colour"},
        {withMaterial(R"({"ambient": -1e-30})"),
         "materials.m.ambient: expected a colour"},
        {withMaterial(R"({"transparency": 1.0001})"), "materials.m.transparency"},
        {withMaterial(R"({"transparency": -0.5})"), "materials.m.transparency"},
        {withMaterial(R"({"refractiveIndex": 0})"), "materials.m.refractiveIndex"},
        {withMaterial(R"({"refractiveIndex": 100.5})"), "materials.m.refractiveIndex"},
        {withLight(
             R"({"type": "point", "position": [0, 3, 0], "attenuation": [0, 0, 0]})"),
         "lights[0].attenuation: expected [a0, a1, a2] with a0, a1, a2 >= 0, not all "
         "zero (a0 = a1 = a2 = 0 would make f_rad = 1/0); got [0,0,0]"},
        {withLight(
             R"({"type": "point", "position": [0, 3, 0], "attenuation": [1, -1e-9, 0]})"),
         "lights[0].attenuation: expected [a0, a1, a2]"},
        {withLight(
             R"({"type": "spot", "position": [0, 3, 0], "axis": [0, -1, 0], "cutoff": 180.01})"),
         "lights[0].cutoff: expected a number in [0, 180], got 180.01"},
        {withLight(
             R"({"type": "spot", "position": [0, 3, 0], "axis": [0, -1, 0], "cutoff": -1})"),
         "lights[0].cutoff"},
        {withLight(
             R"({"type": "spot", "position": [0, 3, 0], "axis": [0, -1, 0], "cutoff": 30, "exponent": -1})"),
         "lights[0].exponent: expected a number >= 0"},
    };
    for (const Case& c : cases) {
        std::string error = sceneErrorOf(c.text);
        EXPECT_NE(error.find(c.expected), std::string::npos)
            << "expected '" << c.expected << "' in '" << error << "'";
    }
    // The limits themselves are accepted.
    EXPECT_EQ(sceneErrorOf(withMaterial(R"({"shininess": 1})")), "");
    EXPECT_EQ(sceneErrorOf(withMaterial(
                  R"({"shininess": 1e6, "ambient": 0, "diffuse": 1, "specular": 1})")),
              "");
    EXPECT_EQ(
        sceneErrorOf(withMaterial(R"({"transparency": 1, "refractiveIndex": 100})")), "");
    EXPECT_EQ(
        sceneErrorOf(withMaterial(R"({"transparency": 0, "refractiveIndex": 0.01})")),
        "");
    EXPECT_EQ(
        sceneErrorOf(withLight(
            R"({"type": "spot", "position": [0, 3, 0], "axis": [0, -1, 0], "cutoff": 0, "exponent": 1e4})")),
        "");
    EXPECT_EQ(
        sceneErrorOf(withLight(
            R"({"type": "spot", "position": [0, 3, 0], "axis": [0, -1, 0], "cutoff": 180, "exponent": 0})")),
        "");
    EXPECT_EQ(
        sceneErrorOf(withLight(
            R"({"type": "point", "position": [0, 3, 0], "attenuation": [1e-30, 1e30, 1e-30]})")),
        "");
}

// ---- radial attenuation
// ---------------------------------------------------------------------

double radialDouble(const Attenuation& a, double d) {
    return 1.0 / (double(a.a0) + double(a.a1) * d + double(a.a2) * d * d);
}

TEST(ExtremeAttenuation, LightOnTheSurfaceIsFiniteAndNeverBlackensThePixel) {
    // d = 0 exactly: no direction to the light, unlit by it (ambient only), in both
    // paths.
    Material m = plainMaterial(Color(1.0f));
    std::vector<Light> lights{PointLight{Color(1.0f), Vec3(0.0f), Attenuation{0, 0, 1}}};
    LightingEnvironment environment{lights, Color(1.0f)};
    ShadingPoint point{Vec3(0.0f), Vec3(0, 0, 1), Vec3(0, 0, 1), &m};
    BothPaths at0 = shadeBoth(point, environment);
    EXPECT_EQ(at0.scalar, Color(0.1f));
    EXPECT_EQ(at0.lanes, Color(0.1f));
    // d -> 0 with f_rad = 1/d^2: the true value passes FLT_MAX; both cores clamp f_rad
    // to kMaxRadialAttenuation (lights.h, the same function in both), so the pixel is
    // very bright (white once displayed), not Inf, and the two give the same bytes.
    for (float d : {1e-3f, 1e-10f, 1e-19f, 1e-25f, 1e-37f}) {
        lights[0] = PointLight{Color(1.0f), Vec3(0, 0, d), Attenuation{0, 0, 1}};
        BothPaths near = shadeBoth(point, environment);
        for (int c = 0; c < 3; ++c) {
            EXPECT_TRUE(std::isfinite(near.scalar[c])) << d;
            EXPECT_GT(near.scalar[c], 1.0f) << d;
        }
        EXPECT_EQ(near.lanes, near.scalar) << d;
    }
    EXPECT_EQ(radialAttenuation(Attenuation{0, 0, 1}, 0.0f), kMaxRadialAttenuation);
    EXPECT_EQ(radialAttenuation(Attenuation{1e-40f, 0, 0}, 1.0f), kMaxRadialAttenuation);
    // A point light lying on the rendered floor, inverse-square: finite everywhere.
    Scene scene =
        floorScene(PointLight{Color(1.0f), Vec3(0, 0, 0), Attenuation{0, 0, 1}});
    raycastChecked(scene);
    rasterChecked(scene);
    scene.lights[0] =
        PointLight{Color(1.0f), Vec3(0, 1e-30f, 0), Attenuation{1e-30f, 0, 1e30f}};
    raycastChecked(scene);
    rasterChecked(scene);
}

TEST(ExtremeAttenuation, LightAtTenToTheTwentyLightsWithTheRightAttenuation) {
    // |offset|^2 = 1e40 overflows float: the distance is computed scale-safely, so an
    // unattenuated light 1e20 above still gives N.L = 1.
    Material m = plainMaterial(Color(1.0f));
    m.ambient = Color(0.0f);
    ShadingPoint point{Vec3(0.0f), Vec3(0, 0, 1), Vec3(0, 0, 1), &m};
    for (float d : {1e19f, 1e20f, 1e30f, 1e37f}) {
        std::vector<Light> lights{PointLight{Color(1.0f), Vec3(0, 0, d), Attenuation{}}};
        LightingEnvironment environment{lights, Color(0.0f)};
        BothPaths far = shadeBoth(point, environment);
        EXPECT_FLOAT_EQ(far.scalar.r, 1.0f) << d;
        EXPECT_FLOAT_EQ(far.lanes.r, 1.0f) << d;
        lights[0] = SpotLight{Color(1.0f), Vec3(0, 0, d), Vec3(0, 0, -1),
                              0.5f,        2.0f,          Attenuation{}};
        far = shadeBoth(point, environment);
        EXPECT_FLOAT_EQ(far.scalar.r, 1.0f) << d;
        EXPECT_FLOAT_EQ(far.lanes.r, 1.0f) << d;
        // Inverse-square at 1e20: 1e-40 in double, below FLT_MIN; float gives 0 or a
        // denormal, an absolute error below FLT_MIN.
        lights[0] = PointLight{Color(1.0f), Vec3(0, 0, d), Attenuation{0, 0, 1}};
        far = shadeBoth(point, environment);
        EXPECT_LE(std::abs(double(far.scalar.r) - radialDouble(Attenuation{0, 0, 1}, d)),
                  FLT_MIN);
        EXPECT_LE(std::abs(double(far.lanes.r) - radialDouble(Attenuation{0, 0, 1}, d)),
                  FLT_MIN);
    }
    Scene scene = floorScene(PointLight{Color(1.0f), Vec3(0, 1e20f, 0), Attenuation{}});
    scene.ambientIntensity = Color(0.0f);
    RenderResult lit = raycastChecked(scene);
    rasterChecked(scene);
    EXPECT_GT(maxChannel(lit.image), 0.7);  // k_d 0.8, N.L = 1
    scene.lights[0] =
        PointLight{Color(1.0f), Vec3(0, 1e20f, 0), Attenuation{1e-30f, 1e30f, 1e30f}};
    raycastChecked(scene);
    rasterChecked(scene);
}

// Float vs double: radialAttenuation over a0, a1, a2 in {0, 1e-30 .. 1e30} and d in
// 1e-20 .. 1e20. Where the double value is a normal float, the float form (Horner,
// a0 + d (a1 + d a2)) is within 4 ulp; below FLT_MIN its absolute error is below
// FLT_MIN; above kMaxRadialAttenuation it gives the clamp. The naive a0 + a1 * d + a2 * d
// * d (evaluated left to right, so a2 d first) is counted too: it also passes; d * d * a2
// would overflow for d > 1.8e19.
TEST(ExtremeFloatVsDouble, RadialAttenuation) {
    const float coefficients[] = {0.0f, 1e-30f, 1e-6f, 1.0f, 1e6f, 1e30f};
    double worstRelative = 0.0;
    int naiveWrong = 0, cases = 0;
    for (float a0 : coefficients)
        for (float a1 : coefficients)
            for (float a2 : coefficients) {
                if (a0 == 0 && a1 == 0 && a2 == 0) continue;
                Attenuation a{a0, a1, a2};
                for (int e = -80; e <= 80; ++e) {
                    float d = float(std::pow(10.0, e / 4.0));
                    double exact = radialDouble(a, d);
                    float value = radialAttenuation(a, d);
                    ++cases;
                    ASSERT_TRUE(std::isfinite(value));
                    if (exact >= kMaxRadialAttenuation) {
                        EXPECT_EQ(value, kMaxRadialAttenuation)
                            << a0 << " " << a1 << " " << a2 << " " << d;
                    } else if (exact >= FLT_MIN) {
                        double relative = std::abs(value - exact) / exact;
                        worstRelative = std::max(worstRelative, relative);
                        EXPECT_LE(relative, 4 * FLT_EPSILON)
                            << a0 << " " << a1 << " " << a2 << " " << d;
                    } else {
                        EXPECT_LE(std::abs(value - exact), FLT_MIN);
                    }
                    float naive = 1.0f / (a0 + a1 * d + a2 * d * d);
                    if (exact >= FLT_MIN && exact < kMaxRadialAttenuation &&
                        !(std::abs(naive - exact) <= 4 * FLT_EPSILON * exact))
                        ++naiveWrong;
                }
            }
    std::printf(
        "radial attenuation: %d cases, worst relative error %.3g (float Horner form); "
        "naive form wrong in %d\n",
        cases, worstRelative, naiveWrong);
    RecordProperty("worstRelative", std::to_string(worstRelative));
}

// ---- spot lights: theta_e 0..180, a_e 0..1e4
// ----------------------------------------------

TEST(ExtremeSpot, CutoffAndExponentLimits) {
    Material m = plainMaterial(Color(1.0f));
    m.ambient = Color(0.0f);
    auto spotAt = [](float cutoffDegrees, float exponent, Vec3 axis) {
        return SpotLight{Color(1.0f),
                         Vec3(0, 0, 1),
                         glm::normalize(axis),
                         std::cos(radians(cutoffDegrees)),
                         exponent,
                         Attenuation{}};
    };
    ShadingPoint onAxis{Vec3(0.0f), Vec3(0, 0, 1), Vec3(0, 0, 1), &m};
    ShadingPoint offAxis{Vec3(0.5f, 0, 0), Vec3(0, 0, 1), Vec3(0, 0, 1), &m};
    for (float cutoff : {0.0f, 1e-3f, 30.0f, 90.0f, 179.999f, 180.0f}) {
        for (float exponent : {0.0f, 1e-6f, 1.0f, 100.0f, 1e4f}) {
            std::vector<Light> lights{spotAt(cutoff, exponent, Vec3(0, 0, -1))};
            LightingEnvironment environment{lights, Color(0.0f)};
            BothPaths on = shadeBoth(onAxis, environment);
            // On the axis cos(alpha) = 1: lit with f_ang = 1 at any cutoff, 0 included.
            EXPECT_FLOAT_EQ(on.scalar.r, 1.0f) << cutoff << " " << exponent;
            EXPECT_FLOAT_EQ(on.lanes.r, 1.0f) << cutoff << " " << exponent;
            BothPaths off = shadeBoth(offAxis, environment);
            float cosAlpha = 1.0f / std::sqrt(1.25f);
            float expected = cutoff < 26.0f
                                 ? 0.0f
                                 : std::pow(cosAlpha, exponent) * cosAlpha;  // f_ang N.L
            EXPECT_NEAR(off.scalar.r, expected, 1e-6f + 1e-5f * expected)
                << cutoff << " " << exponent;
            EXPECT_NEAR(off.lanes.r, expected, 1e-6f + 1e-5f * expected)
                << cutoff << " " << exponent;
        }
    }
    // theta_e = 180 lights everything in front of the light and behind it (cos >= -1),
    // but a_e > 0 gives 0 behind (cos^a_e of a negative cosine is taken at 0).
    std::vector<Light> back{spotAt(180.0f, 2.0f, Vec3(0, 0, 1))};
    EXPECT_EQ(shadeBoth(onAxis, LightingEnvironment{back, Color(0.0f)}).scalar.r, 0.0f);
    EXPECT_EQ(shadeBoth(onAxis, LightingEnvironment{back, Color(0.0f)}).lanes.r, 0.0f);
    back[0] = spotAt(180.0f, 0.0f, Vec3(0, 0, 1));
    EXPECT_EQ(shadeBoth(onAxis, LightingEnvironment{back, Color(0.0f)}).scalar.r, 1.0f);
    EXPECT_EQ(shadeBoth(onAxis, LightingEnvironment{back, Color(0.0f)}).lanes.r, 1.0f);
    for (float cutoff : {0.0f, 90.0f, 180.0f}) {
        for (float exponent : {0.0f, 1e4f}) {
            Scene scene =
                floorScene(SpotLight{Color(1.0f), Vec3(0, 2, 0), Vec3(0, -1, 0),
                                     std::cos(radians(cutoff)), exponent, Attenuation{}});
            raycastChecked(scene);
            rasterChecked(scene);
        }
    }
}

// ---- pow for huge exponents, float vs double
// ------------------------------------------------

// std::pow (float) and powUnit against pow in double of the same float x, for n_s up to
// 1e6. Bounds: std::pow 2 ulp; powUnit 4e-7 (1 + |y log2 x|) (fast_pow.h states 2e-7);
// where the double result is below FLT_MIN, an absolute error below FLT_MIN.
TEST(ExtremeFloatVsDouble, PowForHugeExponents) {
    double worstStd = 0.0, worstFast = 0.0;
    for (float y : {1.0f, 10.0f, 100.0f, 1e3f, 1e4f, 1e5f, 1e6f}) {
        for (int i = 0; i <= 4000; ++i) {
            // x from 1 - 1e-9 (rounds to 1) down to ~0: dense near 1, where highlights
            // live.
            float x = float(1.0 - std::pow(10.0, -9.0 + 9.0 * i / 4000.0));
            double exact = std::pow(double(x), double(y));
            float viaStd = std::pow(x, y), viaFast = powUnit(x, y);
            ASSERT_TRUE(std::isfinite(viaStd) && std::isfinite(viaFast));
            if (exact < FLT_MIN) {
                EXPECT_LE(std::abs(viaStd - exact), FLT_MIN);
                EXPECT_LE(std::abs(viaFast - exact), FLT_MIN);
                continue;
            }
            double magnitude = std::abs(double(y) * std::log2(double(x)));
            double relStd = std::abs(viaStd - exact) / exact;
            double relFast = std::abs(viaFast - exact) / exact;
            worstStd = std::max(worstStd, relStd);
            worstFast = std::max(worstFast, relFast / (1.0 + magnitude));
            EXPECT_LE(relStd, 2 * FLT_EPSILON) << x << "^" << y;
            EXPECT_LE(relFast, 4e-7 * (1.0 + magnitude)) << x << "^" << y;
        }
    }
    std::printf(
        "pow: std::pow worst relative %.3g; powUnit worst relative / (1 + |y log2 x|) "
        "%.3g\n",
        worstStd, worstFast);
}

// The whole specular factor in float (dot products, R or H, pow) against the same formula
// in double from the same float vectors. The float cosine's rounding (a few 2^-24) is
// multiplied by n_s in the exponent: relative error ~ n_s * 2^-23. Bound asserted:
// 1e-5 + n_s * 2e-7 where the factor is >= 0.01 (Phong) — inherent to a float cosine; see
// docs/stability.md.
TEST(ExtremeFloatVsDouble, SpecularFactorConditioningGrowsWithShininess) {
    std::mt19937 random(11);
    std::uniform_real_distribution<float> small(-1.0f, 1.0f);
    for (float ns : {1.0f, 100.0f, 1e4f, 1e6f}) {
        double worst = 0.0;
        float spread =
            3.0f / std::sqrt(ns);  // angles where the highlight is non-negligible
        for (int i = 0; i < 20000; ++i) {
            Vec3 n(0, 0, 1);
            Vec3 v = glm::normalize(Vec3(0.3f, 0.1f, 1.0f));
            // L near the mirror of V so that V.R is near 1.
            Vec3 l = glm::normalize(Vec3(-0.3f + spread * small(random),
                                         -0.1f + spread * small(random), 1.0f));
            float s = specularFactor(SpecularForm::Phong, n, l, v, ns);
            glm::dvec3 N(n), L(l), V(v);
            glm::dvec3 R = 2.0 * glm::dot(N, L) * N - L;
            double c = glm::dot(V, R);
            double exact = c > 0 ? std::pow(std::min(c, 1.0), double(ns)) : 0.0;
            if (exact < 0.01) continue;  // the visible highlight
            worst = std::max(worst, std::abs(s - exact) / exact);
        }
        std::printf("specular factor n_s = %g: worst relative error %.3g\n", double(ns),
                    worst);
        EXPECT_LE(worst, 1e-5 + double(ns) * 2e-7) << ns;
    }
}

}  // namespace
}  // namespace illum::extremes
