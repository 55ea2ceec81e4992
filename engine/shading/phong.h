#pragma once
// The shading core: Lecture 07 §IV, with the slips DEVELOPERS.md corrects.
// Plain functions of plain values, called by the ray-cast and raster paths alike.

#include <algorithm>
#include <span>

#include "engine/math/types.h"
#include "engine/scene/light.h"
#include "engine/scene/material.h"
#include "engine/shading/shading_point.h"

namespace illum {

// Scene-wide inputs to shade(): the lights and I_a, and an optional specular override.
struct LightingEnvironment {
    std::span<const Light> lights;
    Color ambientIntensity{0.0f};   // I_a
    bool overrideSpecular = false;  // use `specular` instead of each material's form
    SpecularForm specular = SpecularForm::Phong;
};

// Lecture 07 §IV.C-iv: R = 2 (N.L) N - L, the mirror direction of L about N.
inline Vec3 reflect(const Vec3& toLight, const Vec3& normal) {
    return 2.0f * glm::dot(normal, toLight) * normal - toLight;
}

// Lecture 07 §IV.B: Lambert's cosine, N.L where positive, else 0.
inline float lambert(const Vec3& normal, const Vec3& toLight) {
    return std::max(glm::dot(normal, toLight), 0.0f);
}

// Lecture 07 §IV.C: the specular factor, (V.R)^n_s (Phong) or (N.H)^n_s with
// H = (L + V) / |L + V| (halfway); 0 where N.L <= 0 or the cosine is <= 0.
float specularFactor(SpecularForm form, const Vec3& normal, const Vec3& toLight,
                     const Vec3& toViewer, float shininess);

// Lecture 07 §IV.F with colour (§IV.G):
// I = k_a I_a + I_emiss + sum_i f_rad,i f_ang,i I_i [k_d (N.L_i) + k_s spec_i^n_s].
// No shadows: the chapter leaves them out of scope.
Color shade(const ShadingPoint& point, const LightingEnvironment& environment);

}  // namespace illum
