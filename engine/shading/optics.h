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

// cos^2(theta_r) = 1 - eta^2 (1 - cos^2(theta_i)), eta = n_i / n_r, written as
// (1 - eta)(1 + eta) + eta^2 cos^2: exact for eta = 1 (cos(theta_r) = cos(theta_i)) and
// no cancellation in 1 - cos^2 at grazing. Negative: total internal reflection.
inline double cos2Refracted(double cosIncident, double eta) {
    return std::fma(eta * cosIncident, eta * cosIncident, (1.0 - eta) * (1.0 + eta));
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
    double cos2 = cos2Refracted(cosIncident, eta);  // eta = 1: T = -L exactly
    if (cos2 < 0.0) return std::nullopt;
    double cosRefracted = std::sqrt(cos2);
    glm::dvec3 transmitted = (eta * cosIncident - cosRefracted) * n - eta * l;
    return Vec3(glm::normalize(transmitted));  // unit already up to rounding
}

// Beyond the chapter (its §V.B-iv-a aside): a uniaxial crystal such as calcite. Its
// ordinary wave has the index n_o in every direction; its extraordinary wave, whose
// normal makes the angle theta with the optic axis a, has n(theta) with 1 / n^2 =
// cos^2(theta) / n_o^2 + sin^2(theta) / n_e^2. So the extraordinary wave vectors k (along
// the wave normal, |k| = n) lie on the ellipsoid k^T M k = 1, M = I / n_e^2 + (1 / n_o^2
// - 1 / n_e^2) a a^T, and the wave's energy, the ray, travels along M k, the ellipsoid's
// normal: off k by the walk-off angle, unless k is along a or across it.
struct UniaxialCrystal {
    Vec3 opticAxis;  // unit, scene space
    float nOrdinary, nExtraordinary;

    // M v.
    glm::dvec3 inverseSquareIndex(const glm::dvec3& v) const {
        double no2 = double(nOrdinary) * nOrdinary,
               ne2 = double(nExtraordinary) * nExtraordinary;
        glm::dvec3 a(opticAxis);
        return v / ne2 + (1.0 / no2 - 1.0 / ne2) * glm::dot(a, v) * a;
    }
};

struct ExtraordinaryWave {
    Vec3 waveVector;  // k, |k| = n(theta)
    Vec3 direction;   // the ray, unit, along M k
};

// The extraordinary wave that an interface with unit normal `into` (pointing to the side
// the wave goes to, in the crystal) makes from an incident wave whose wave vector's
// component along the interface is `tangential` (every wave at an interface keeps it:
// |tangential| = n_i sin(theta_i), Snell's law). k = tangential + s into, with s the root
// of k^T M k = 1 whose ray M k leaves the interface (M k . into = sqrt of the
// discriminant). Empty when there is none: total internal reflection of this wave.
// In double, as refract().
inline std::optional<ExtraordinaryWave> extraordinaryWave(
    const Vec3& tangential, const Vec3& into, const UniaxialCrystal& crystal) {
    glm::dvec3 t(tangential), n(into);
    glm::dvec3 mn = crystal.inverseSquareIndex(n), mt = crystal.inverseSquareIndex(t);
    double a = glm::dot(n, mn), b = glm::dot(t, mn), c = glm::dot(t, mt) - 1.0;
    double discriminant = b * b - a * c;
    if (!(discriminant >= 0.0)) return std::nullopt;
    double s = (std::sqrt(discriminant) - b) / a;
    glm::dvec3 k = t + s * n;
    return ExtraordinaryWave{Vec3(k),
                             Vec3(glm::normalize(crystal.inverseSquareIndex(k)))};
}

// The part of a wave vector along the interface whose unit normal is `normal`.
inline Vec3 tangentialPart(const Vec3& waveVector, const Vec3& normal) {
    glm::dvec3 k(waveVector), n(normal);
    return Vec3(k - glm::dot(k, n) * n);
}

// Fresnel reflectance of an unpolarized wave at a smooth dielectric interface (Lecture
// 07 §IV.C-iii names Fresnel's law as the source of w(phi)): the mean of the s and p
// reflectances, from cos(theta_i) = N.L and the two indices; 1 under total internal
// reflection. The transmitted share is 1 - F (no absorption at the interface).
struct FresnelTerms {
    double s, p;  // perpendicular and parallel polarizations
    double unpolarized() const { return 0.5 * (s + p); }
};

// What Fresnel's split at an interface gives: F with cos(theta_t), computed together
// from one cos^2(theta_t) (cos2Refracted, in double), as Mitsuba's fresnel() returns
// them. Under total internal reflection F = 1 and there is no cos(theta_t).
struct FresnelSplit {
    float reflectance;    // F, in [0, 1]
    double cosRefracted;  // cos(theta_t) in [0, 1]; 0 under total internal reflection
    bool totalInternalReflection;
};

namespace detail {

// The s and p reflectances from both cosines (cos(theta_t) >= 0, no total reflection).
inline FresnelTerms fresnelTerms(double cosI, double cosT, double ni, double nt) {
    double rs = (ni * cosI - nt * cosT) / (ni * cosI + nt * cosT);
    double rp = (nt * cosI - ni * cosT) / (nt * cosI + ni * cosT);
    return {rs * rs, rp * rp};
}

}  // namespace detail

// Schlick's approximation F0 + (1 - F0)(1 - cos)^5, with F0 the reflectance at normal
// incidence: ((n_i - n_r) / (n_i + n_r))^2 for an interface, or a metal's colour k_r.
// Leaving a denser medium it takes the transmitted angle's cosine (1 under total internal
// reflection), as Schlick's paper does.
inline float schlick(float f0, float cosine) {
    float m = 1.0f - std::clamp(cosine, 0.0f, 1.0f);
    float m2 = m * m;
    return f0 + (1.0f - f0) * m2 * m2 * m;
}

// `exact` (the Fresnel equations) or Schlick's approximation of them (above). With equal
// indices there is no interface: F = 0, cos(theta_t) = cos(theta_i).
inline FresnelSplit fresnelSplit(bool exact, float cosIncident, float nIncident,
                                 float nRefracted) {
    double cosI = std::clamp(double(cosIncident), 0.0, 1.0);
    if (nIncident == nRefracted) return {0.0f, cosI, false};
    double cos2T = cos2Refracted(cosI, double(nIncident) / double(nRefracted));
    if (cos2T < 0.0) return {1.0f, 0.0, true};
    double cosT = std::sqrt(cos2T);
    if (exact) {
        FresnelTerms terms = detail::fresnelTerms(cosI, cosT, nIncident, nRefracted);
        return {float(terms.unpolarized()), cosT, false};
    }
    float r = (nIncident - nRefracted) / (nIncident + nRefracted);
    // Leaving a denser medium Schlick's curve takes the transmitted angle's cosine.
    float cosine =
        nIncident > nRefracted ? float(cosT) : std::clamp(cosIncident, 0.0f, 1.0f);
    return {schlick(r * r, cosine), cosT, false};
}

inline FresnelTerms fresnelDielectric(float cosIncident, float nIncident,
                                      float nRefracted) {
    if (nIncident == nRefracted) return {0.0, 0.0};  // no interface
    FresnelSplit split = fresnelSplit(true, cosIncident, nIncident, nRefracted);
    if (split.totalInternalReflection) return {1.0, 1.0};
    return detail::fresnelTerms(std::clamp(double(cosIncident), 0.0, 1.0),
                                split.cosRefracted, nIncident, nRefracted);
}

inline float fresnelExact(float cosIncident, float nIncident, float nRefracted) {
    return fresnelSplit(true, cosIncident, nIncident, nRefracted).reflectance;
}

inline float fresnelSchlick(float cosIncident, float nIncident, float nRefracted) {
    return fresnelSplit(false, cosIncident, nIncident, nRefracted).reflectance;
}

}  // namespace illum
