#pragma once
// Lecture 07 §V.B: the directions a transmitted ray takes. Both refractive indices are
// passed, not their ratio (pbrt, Mitsuba and Embree each define eta differently).
// Conventions: `toIncident` is L, the unit vector from the surface back along the
// incoming ray; `normal` is N, unit, on L's side (N.L >= 0).

#include <algorithm>
#include <cmath>
#include <optional>

#include "engine/math/types.h"

namespace illum {

// Lecture 07 §IV.C-iv: R = 2 (N.L) N - L.
inline Vec3 mirrorDirection(const Vec3& toIncident, const Vec3& normal) {
    return 2.0f * glm::dot(normal, toIncident) * normal - toIncident;
}

// Lecture 07 §V.B-v: T = (eta cos(theta_i) - cos(theta_r)) N - eta L, eta = n_i / n_r,
// cos(theta_r) = sqrt(1 - eta^2 (1 - cos^2(theta_i))). Empty when the radicand is
// negative: total internal reflection, and the caller reflects.
inline std::optional<Vec3> refract(const Vec3& toIncident, const Vec3& normal,
                                   float nIncident, float nRefracted) {
    float eta = nIncident / nRefracted;
    float cosIncident = std::clamp(glm::dot(normal, toIncident), 0.0f, 1.0f);
    // 1 - eta^2 (1 - cos^2) written as (1 - eta)(1 + eta) + eta^2 cos^2: exact for eta = 1
    // (cos(theta_r) = cos(theta_i), T = -L) and no cancellation in 1 - cos^2 at grazing.
    float cos2Refracted =
        std::fma(eta * cosIncident, eta * cosIncident, (1.0f - eta) * (1.0f + eta));
    if (cos2Refracted < 0.0f) return std::nullopt;
    float cosRefracted = std::sqrt(cos2Refracted);
    Vec3 transmitted = (eta * cosIncident - cosRefracted) * normal - eta * toIncident;
    return glm::normalize(transmitted);  // unit already up to rounding
}

}  // namespace illum
