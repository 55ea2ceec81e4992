#pragma once
// The shading core: Lecture 07 §IV, with the notes' slips corrected: ambient is
// k_a I_a (not k_d I_a), the halfway term is (N.H)^n_s with H = (L + V) / |L + V|.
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

// Fast Phong (Lecture 07 §IX.C-ii): what is computed at each vertex, per light, and
// interpolated across the triangle instead of being recomputed per pixel.
struct LightVectors {
    Vec3 toLight{0.0f};    // L_i, unit at the vertex (renormalized after interpolating)
    float attenuation = 0.0f;  // f_rad,i f_ang,i at the vertex
};

// L_i and f_rad,i f_ang,i at `position` for every light, in environment.lights order.
void lightVectorsAt(const LightingEnvironment& environment, const Vec3& position,
                    std::span<LightVectors> out);

// The model of shade() from given vectors: N and V unit, `lights` holding interpolated
// L_i (renormalized here) and attenuations. H_i = (L_i + V) / |L_i + V| and R_i follow
// from them, so interpolating L_i, V and N is interpolating H_i too.
Color shadeWithLightVectors(const Material& material, const LightingEnvironment& environment,
                            const Vec3& normal, const Vec3& toViewer,
                            std::span<const LightVectors> lights);

}  // namespace illum
