#pragma once
// How glTF 2.0's punctual lights and metallic-roughness materials become the chapter's
// terms (docs/scene-format.md, "glTF"). Pure functions: the importer (gltf_file.cpp), the
// exporter (gltf_export.cpp) and the tests use them.

#include <optional>

#include "engine/math/types.h"
#include "engine/scene/light.h"

namespace illum {

// KHR_lights_punctual's intensities are photometric: candela (lm/sr) for point and spot
// lights, lux (lm/m^2) for the sun. The chapter's I_i is taken so that a Lambert
// surface under its diffuse term k_d I_i (N.L) f_rad (§IV.B, f_rad = 1 / d^2 from §II.D
// for glTF's inverse square, 1 for the sun) gives the radiance a physically based
// renderer gives, k_d being the albedo rho (glTF's base colour):
//   lumens to watts at 683 lm/W: a sun of v lux is E = v / 683 W/m^2, a point of v cd
//   a radiant intensity I = v / 683 W/sr;
//   a sun: radiance rho E (N.L) / pi; a point at distance d: rho I (N.L) / (pi d^2);
//   so I_i = E / pi and I_i = I / pi: for both, I_i = v / (683 pi).
// Spots as points (the cone only masks; Blender writes its spot's watts as a point's).
// The image is then radiance in W/(m^2 sr), as Cycles' with the view transform Standard.
inline constexpr double kLumensPerWatt = 683.0;
double intensityFromPhotometric(double candelaOrLux);
// The inverse, for the exporter: v = I_i 683 pi.
double photometricFromIntensity(double intensity);

// KHR_lights_punctual's point and spot falloff is the inverse square windowed by the
// range r: w(d / r) / d^2, w(x) = clamp(1 - x^4, 0, 1). The chapter's (§II.D) is
// 1 / (a0 + a1 d + a2 d^2). The mapping keeps the inverse square (a0 = 0, a2 = 1) and
// adds a1 = rangeLinearFactor() * r, so that both deliver the same light within the
// range: the integral over d in [0, r] of d^2 f(d) is the same. No range: (0, 0, 1).
Attenuation attenuationForRange(std::optional<double> range);
// k, solving k ln(1 + 1/k) = 1 - (integral of w over [0, 1]) = 1/5: about 0.0752.
double rangeLinearFactor();
// glTF's windowed inverse square at distance d, for the tests and the measurements.
double gltfRangeFalloff(double distance, std::optional<double> range);

// KHR_lights_punctual's spot: t = clamp((cos a - cos outer) / (cos inner - cos outer),
// 0, 1), scaled by t^2. The chapter's (§II.E-F): lit within theta_e, scaled by
// (cos a)^a_e. The mapping takes theta_e = outer and the a_e whose curve is closest to
// glTF's in the least-squares sense over the cone's solid angle.
struct SpotConeFit {
    float cosCutoff = 0.0f;          // cos(theta_e) = cos(outer)
    float angularExponent = 0.0f;    // a_e
    float largestDifference = 0.0f;  // max over the cone of |(cos a)^a_e - t^2|
};
SpotConeFit fitSpotCone(double innerConeAngle, double outerConeAngle);
// glTF's angular falloff t^2 at angle `angle` from the axis.
double gltfSpotFalloff(double angle, double innerConeAngle, double outerConeAngle);

// Roughness to n_s: the halfway form (N.H)^n_s that matches a Beckmann lobe of slope
// alpha = roughness^2 near its peak, n_s = 2 / alpha^2 - 2, clamped to
// [1, kMaxGltfShininess]; roughness 1 gives 1.
inline constexpr float kMaxGltfShininess = 10000.0f;
float shininessFromRoughness(float roughness);
// Its inverse on [1, kMaxGltfShininess] (for the exporter).
float roughnessFromShininess(float shininess);

// The metallic-roughness model's two lobes as the chapter's k_d and k_s:
// k_d = base (1 - metallic); k_s = mix(F0 of a dielectric, base, metallic), where the
// dielectric's F0 = min(((ior - 1) / (ior + 1))^2 specularColor, 1) specular
// (KHR_materials_specular; without it specular = 1, specularColor = 1: 0.04 at
// ior 1.5).
struct GltfSurface {
    Color diffuse{0.0f};   // k_d
    Color specular{0.0f};  // k_s
};
GltfSurface surfaceFromMetallicRoughness(Color base, float metallic, float ior,
                                         float specularFactor, Color specularColor);

}  // namespace illum
