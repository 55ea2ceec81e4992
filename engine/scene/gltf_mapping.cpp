#include "engine/scene/gltf_mapping.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace illum {
namespace {

// Golden-section search for the minimum of a unimodal f on [low, high].
template <typename F>
double minimize(F f, double low, double high, int steps = 200) {
    const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
    double a = low, b = high;
    double c = b - ratio * (b - a), d = a + ratio * (b - a);
    double fc = f(c), fd = f(d);
    for (int i = 0; i < steps && b - a > 1e-12 * std::max(1.0, b); ++i) {
        if (fc < fd) {
            b = d, d = c, fd = fc;
            c = b - ratio * (b - a), fc = f(c);
        } else {
            a = c, c = d, fc = fd;
            d = a + ratio * (b - a), fd = f(d);
        }
    }
    return (a + b) / 2.0;
}

}  // namespace

double intensityFromPhotometric(double candelaOrLux) {
    return candelaOrLux / (kLumensPerWatt * std::numbers::pi);
}

double photometricFromIntensity(double intensity) {
    return intensity * (kLumensPerWatt * std::numbers::pi);
}

double rangeLinearFactor() {
    // k ln(1 + 1/k) rises from 0 (k -> 0) to 1 (k -> inf): bisect for 1/5.
    static const double factor = [] {
        double low = 1e-6, high = 10.0;
        for (int i = 0; i < 200; ++i) {
            double k = (low + high) / 2.0;
            (k * std::log1p(1.0 / k) < 0.2 ? low : high) = k;
        }
        return (low + high) / 2.0;
    }();
    return factor;
}

Attenuation attenuationForRange(std::optional<double> range) {
    Attenuation attenuation{0.0f, 0.0f, 1.0f};
    if (range) attenuation.a1 = float(rangeLinearFactor() * *range);
    return attenuation;
}

double gltfRangeFalloff(double distance, std::optional<double> range) {
    double window = 1.0;
    if (range) window = std::clamp(1.0 - std::pow(distance / *range, 4.0), 0.0, 1.0);
    return window / (distance * distance);
}

double gltfSpotFalloff(double angle, double innerConeAngle, double outerConeAngle) {
    double cosOuter = std::cos(outerConeAngle);
    double span = std::max(1e-3, std::cos(innerConeAngle) - cosOuter);  // as the spec
    double t = std::clamp((std::cos(angle) - cosOuter) / span, 0.0, 1.0);
    return t * t;
}

SpotConeFit fitSpotCone(double innerConeAngle, double outerConeAngle) {
    // The chapter's curve: (cos a)^a_e within theta_e, 0 beyond.
    auto chapter = [](double angle, double cutoff, double exponent) {
        return angle <= cutoff ? std::pow(std::cos(angle), exponent) : 0.0;
    };
    // The squared difference integrated over the cone's solid angle (sin a da), by the
    // midpoint rule in the angle, over [0, inner] and over [inner, outer] apart: glTF's
    // falloff lies in the second, however narrow.
    constexpr int kSteps = 64;
    auto difference = [&](double angle, double cutoff, double exponent) {
        return chapter(angle, cutoff, exponent) -
               gltfSpotFalloff(angle, innerConeAngle, outerConeAngle);
    };
    auto error = [&](double cutoff, double exponent) {
        double sum = 0.0;
        for (auto [from, to] : {std::pair{0.0, innerConeAngle},
                                std::pair{innerConeAngle, outerConeAngle}}) {
            double step = (to - from) / kSteps;
            for (int i = 0; i < kSteps && step > 0.0; ++i) {
                double angle = from + (i + 0.5) * step;
                double e = difference(angle, cutoff, exponent);
                sum += e * e * std::sin(angle) * step;
            }
        }
        return sum;
    };
    // At the largest exponent worth having, cos(a)^a_e is about 1e-4 at a twentieth of
    // the cone: far narrower than any glTF cone.
    double cosTwentieth = std::cos(outerConeAngle / 20.0);
    double largest = cosTwentieth < 1.0 ? std::log(1e-4) / std::log(cosTwentieth) : 1e6;
    largest = std::min(largest, 1e6);
    auto bestExponent = [&](double cutoff) {
        return minimize([&](double e) { return error(cutoff, e); }, 0.0, largest, 50);
    };
    // theta_e between the inner and the outer angle, a_e for each.
    double cutoff = minimize([&](double c) { return error(c, bestExponent(c)); },
                             innerConeAngle, outerConeAngle, 40);
    double exponent = bestExponent(cutoff);
    SpotConeFit fit;
    fit.cosCutoff = float(std::cos(cutoff));
    fit.angularExponent = float(exponent);
    // The largest difference: on a fine grid, and on both sides of theta_e's edge.
    auto consider = [&](double angle) {
        angle = std::clamp(angle, 0.0, outerConeAngle);
        fit.largestDifference = std::max(
            fit.largestDifference, float(std::abs(difference(angle, cutoff, exponent))));
    };
    for (int i = 0; i <= 16 * kSteps; ++i) consider(i * outerConeAngle / (16 * kSteps));
    consider(cutoff);
    consider(std::nextafter(cutoff, outerConeAngle + 1.0));
    return fit;
}

float shininessFromRoughness(float roughness) {
    double alpha = double(std::clamp(roughness, 0.0f, 1.0f));
    alpha *= alpha;
    if (alpha * alpha * (double(kMaxGltfShininess) + 2.0) <= 2.0)
        return kMaxGltfShininess;
    return float(std::clamp(2.0 / (alpha * alpha) - 2.0, 1.0, double(kMaxGltfShininess)));
}

float roughnessFromShininess(float shininess) {
    double n = std::clamp(double(shininess), 1.0, double(kMaxGltfShininess));
    double alpha = std::sqrt(2.0 / (n + 2.0));  // alpha^2 = 2 / (n_s + 2)
    return float(std::sqrt(alpha));
}

GltfSurface surfaceFromMetallicRoughness(Color base, float metallic, float ior,
                                         float specularFactor, Color specularColor) {
    float m = std::clamp(metallic, 0.0f, 1.0f);
    float reflectance = (ior - 1.0f) / (ior + 1.0f);
    Color dielectric =
        glm::min(Color(reflectance * reflectance) * specularColor, Color(1.0f)) *
        specularFactor;
    return {base * (1.0f - m), glm::mix(dielectric, base, m)};
}

}  // namespace illum
