#pragma once
// Lecture 07 §II.D-F: radial and angular attenuation of a light's intensity.

#include <cmath>

#include "engine/math/types.h"
#include "engine/scene/light.h"

namespace illum {

// Lecture 07 §II.D: f_rad(d) = 1 / (a0 + a1 d + a2 d^2), d the light-to-point distance.
// Point and spot lights only; directional lights are not attenuated (f_rad = 1).
inline float radialAttenuation(const Attenuation& attenuation, float distance) {
    return 1.0f / (attenuation.a0 + distance * (attenuation.a1 + distance * attenuation.a2));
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
