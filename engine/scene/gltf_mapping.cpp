#include "engine/scene/gltf_mapping.h"

#include <algorithm>
#include <cmath>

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
    // The squared difference integrated over the cone's solid angle (sin a da), by the
    // midpoint rule in the angle.
    constexpr int kSteps = 512;
    auto difference = [&](double exponent, double angle) {
        return std::pow(std::cos(angle), exponent) -
               gltfSpotFalloff(angle, innerConeAngle, outerConeAngle);
    };
    auto error = [&](double exponent) {
        double sum = 0.0;
        for (int i = 0; i < kSteps; ++i) {
            double angle = (i + 0.5) * outerConeAngle / kSteps;
            double e = difference(exponent, angle);
            sum += e * e * std::sin(angle);
        }
        return sum;
    };
    // At the largest exponent worth having, cos(a)^a_e is about 1e-4 at a twentieth of
    // the cone: far narrower than any glTF cone.
    double cosTwentieth = std::cos(outerConeAngle / 20.0);
    double largest = cosTwentieth < 1.0 ? std::log(1e-4) / std::log(cosTwentieth) : 1e6;
    double exponent = minimize(error, 0.0, std::min(largest, 1e6));
    SpotConeFit fit;
    fit.cosCutoff = float(std::cos(outerConeAngle));
    fit.angularExponent = float(exponent);
    for (int i = 0; i <= 4 * kSteps; ++i) {
        double angle = i * outerConeAngle / (4 * kSteps);
        fit.largestDifference =
            std::max(fit.largestDifference, float(std::abs(difference(exponent, angle))));
    }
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
