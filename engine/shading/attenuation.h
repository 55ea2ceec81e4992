#pragma once
// Lecture 07 §II.D-F: radial and angular attenuation of a light's intensity.

#include <algorithm>
#include <cmath>

#include "engine/math/types.h"
#include "engine/scene/light.h"

namespace illum {

// The largest f_rad returned: 2^100 (about 1.27e30). Where 1 / (a0 + a1 d + a2 d^2) is
// larger (d -> 0 with a0 = 0, or a tiny a0) the true value can pass FLT_MAX, and an Inf
// f_rad would make an Inf (or, times a zero k, NaN) pixel that the renderer replaces by
// black. Clamped, the pixel is merely very bright, as it should look. docs/stability.md.
inline constexpr float kMaxRadialAttenuation = 0x1p100f;

// Lecture 07 §II.D: f_rad(d) = 1 / (a0 + a1 d + a2 d^2), d the light-to-point distance.
// Point and spot lights only; directional lights are not attenuated (f_rad = 1).
// Horner's form a0 + d (a1 + d a2) does not overflow d^2 when d a2 is small (d = 1e20
// with a2 = 1e-30); a denominator that overflows gives 0, below FLT_MIN anyway.
// No arithmetic where there is no attenuation (a0 = 1, a1 = a2 = 0): the same 1.
inline float radialAttenuation(const Attenuation& attenuation, float distance) {
    if (attenuation.isNone()) return 1.0f;
    float denominator =
        attenuation.a0 + distance * (attenuation.a1 + distance * attenuation.a2);
    return 1.0f / std::max(denominator, 1.0f / kMaxRadialAttenuation);
}

// The distance |offset| and direction offset / |offset| without overflow or underflow of
// |offset|^2 (a light 1e20 away squares to 1e40, above FLT_MAX; 1e-20 to 0): the offset is
// scaled by its largest component first. `present` is false where that component is below
// FLT_MIN (the light is on the point: no direction, unlit). The distance is capped at
// FLT_MAX so that f_rad stays a number.
struct LightOffset {
    Vec3 direction;
    float distance;
    bool present;
};

inline LightOffset lightOffset(const Vec3& offset) {
    float largest = std::max({std::abs(offset.x), std::abs(offset.y), std::abs(offset.z)});
    bool present = largest >= 1.17549435e-38f;  // FLT_MIN
    Vec3 scaled = offset * (1.0f / (present ? largest : 1.0f));  // largest component +-1
    float scaledLength = std::sqrt(glm::dot(scaled, scaled));   // in [1, sqrt 3]
    float distance = std::min(largest * scaledLength, 3.40282347e38f);
    return {scaled * (1.0f / (present ? scaledLength : 1.0f)), distance, present};
}

// Lecture 07 §II.F: 0 outside the cone (V_obj . V_light < cos theta_e), else
// (V_obj . V_light)^a_e. `fromLight` is V_obj, the unit vector from the light to the point.
inline float angularAttenuation(const SpotLight& spot, const Vec3& fromLight) {
    float cosAlpha = glm::dot(fromLight, spot.axis);
    if (cosAlpha < spot.cosCutoff) return 0.0f;
    if (spot.angularExponent == 0.0f) return 1.0f;
    return std::pow(std::max(cosAlpha, 0.0f), spot.angularExponent);
}

}  // namespace illum
