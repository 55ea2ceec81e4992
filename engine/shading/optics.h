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
//
// Evaluated in double from the float inputs, rounded to float once at the end. Near the
// critical angle cos(theta_r) = sqrt(radicand) amplifies the radicand's absolute rounding
// error d to sqrt(d): in float (d ~ 2^-24, from N.L and eta) T was off by up to ~3e-4 rad
// and TIR was decided wrongly within ~1e-7 of the critical cosine; in double the error is
// the final rounding (~1e-7 rad) everywhere. It runs once per secondary ray, next to an
// Embree traversal, so the cost is nil (docs/stability.md,
// ExtremeFloatVsDouble.Refraction).
inline std::optional<Vec3> refract(const Vec3& toIncident, const Vec3& normal,
                                   float nIncident, float nRefracted) {
    glm::dvec3 l(toIncident), n(normal);
    double eta = double(nIncident) / double(nRefracted);
    double cosIncident = std::clamp(glm::dot(n, l), 0.0, 1.0);
    // 1 - eta^2 (1 - cos^2) written as (1 - eta)(1 + eta) + eta^2 cos^2: exact for eta =
    // 1 (cos(theta_r) = cos(theta_i), T = -L) and no cancellation in 1 - cos^2 at
    // grazing.
    double cos2Refracted =
        std::fma(eta * cosIncident, eta * cosIncident, (1.0 - eta) * (1.0 + eta));
    if (cos2Refracted < 0.0) return std::nullopt;
    double cosRefracted = std::sqrt(cos2Refracted);
    glm::dvec3 transmitted = (eta * cosIncident - cosRefracted) * n - eta * l;
    return Vec3(glm::normalize(transmitted));  // unit already up to rounding
}

}  // namespace illum
