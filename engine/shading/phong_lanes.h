#pragma once
// The shading core of phong.h over up to 16 points at once, stored as structure of
// arrays so that the compiler vectorizes each light's loop. The same functions as
// shade() (lights.h for each light, addLightTerm for its term), so the same numbers;
// pow is powUnit (fast_pow.h) in both. The ray-cast path shades each 16-ray packet's
// Phong hits through here; a test checks it against shade().

#include <cstdint>
#include <span>
#include <vector>

#include "engine/math/types.h"
#include "engine/scene/material.h"
#include "engine/shading/phong.h"

namespace illum {

inline constexpr int kShadingLanes = 16;

// Scene::materials as structure of arrays, with k_a I_a + I_emiss folded together and
// the environment's specular override applied; built once per render.
struct MaterialTable {
    MaterialTable(const std::vector<Material>& materials,
                  const LightingEnvironment& environment);
    std::vector<float> ambientR, ambientG, ambientB, diffuseR, diffuseG, diffuseB;
    std::vector<float> specularR, specularG, specularB, shininess;
    std::vector<int> halfway;
};

struct ShadingLanes {
    template <typename T>
    using Lanes = T[kShadingLanes];
    alignas(64) Lanes<float> positionX, positionY, positionZ;  // world space
    alignas(64) Lanes<float> normalX, normalY, normalZ;        // N, unit; 0 for none
    alignas(64) Lanes<float> toViewerX, toViewerY, toViewerZ;  // V, unit
    alignas(64) Lanes<float> ambientR, ambientG, ambientB;     // k_a I_a + I_emiss
    alignas(64) Lanes<float> diffuseR, diffuseG, diffuseB;     // k_d
    alignas(64) Lanes<float> specularR, specularG, specularB;  // k_s
    alignas(64) Lanes<float> shininess;                        // n_s
    alignas(64) Lanes<int> halfway;  // 1: (N.H)^n_s, 0: (V.R)^n_s

    // Lane `lane` gets `point`; the environment's specular override applies here.
    void set(int lane, const ShadingPoint& point, const LightingEnvironment& environment);
    // Lane `lane`'s coefficients alone: k_a, k_d, k_s, n_s and I_emiss at the point (a
    // textured material's), with `material`'s specular form.
    void setMaterial(int lane, const Material& material, const Color& ambient,
                     const Color& diffuse, const Color& specular, float shininess,
                     const Color& emission, const LightingEnvironment& environment);
    // The same for the lanes of `lanes` (bit l: lane l) at once, each term's channel c of
    // lane l at [c][l]; the other lanes keep theirs.
    void setMaterials(uint16_t lanes, const Material& material,
                      const float (&ambient)[3][kShadingLanes],
                      const float (&diffuse)[3][kShadingLanes],
                      const float (&specular)[3][kShadingLanes], const float* shininess,
                      const float (&emission)[3][kShadingLanes],
                      const LightingEnvironment& environment);
    // Every lane's material coefficients from the table; points are set separately.
    void setMaterials(const MaterialTable& table, const uint32_t* materialIds);
    // An inactive lane: shadeLanes gives it 0.
    void clear(int lane);
};

// A lane's ambient coefficient: k_a I_a + I_emiss (Lecture 07 §IV.F's constant terms).
inline float ambientTerm(float ka, float ia, float emission) {
    return ka * ia + emission;
}

// Whether a material's specular term is (N.H)^n_s, under the environment's override.
inline bool usesHalfway(const Material& m, const LightingEnvironment& environment) {
    SpecularForm form =
        environment.overrideSpecular ? environment.specular : m.specularForm;
    return form == SpecularForm::Halfway;
}

inline void ShadingLanes::setMaterial(int lane, const Material& m, const Color& ambient,
                                      const Color& diffuse, const Color& specular,
                                      float shininess, const Color& emission,
                                      const LightingEnvironment& environment) {
    ambientR[lane] = ambientTerm(ambient.r, environment.ambientIntensity.r, emission.r);
    ambientG[lane] = ambientTerm(ambient.g, environment.ambientIntensity.g, emission.g);
    ambientB[lane] = ambientTerm(ambient.b, environment.ambientIntensity.b, emission.b);
    diffuseR[lane] = diffuse.r;
    diffuseG[lane] = diffuse.g;
    diffuseB[lane] = diffuse.b;
    specularR[lane] = specular.r;
    specularG[lane] = specular.g;
    specularB[lane] = specular.b;
    this->shininess[lane] = shininess;
    halfway[lane] = usesHalfway(m, environment);
}

struct ColorLanes {
    alignas(64) float r[kShadingLanes], g[kShadingLanes], b[kShadingLanes];
};

// Lecture 07 §IV.F, per lane:
// I = k_a I_a + I_emiss + sum_i f_rad,i f_ang,i I_i [k_d (N.L_i) + k_s spec_i^n_s].
// A one-sample light is one loop over the lanes, vectorized: a point or spot light with
// a0 = 1, a1 = a2 = 0 takes a loop without f_rad; spot cones are only in spot lights'
// loop. A light with a shape is sampled one lane at a time (a sample's place depends on
// the lane's point).
//
// Per light, in environment.lights order, a block of laneSampleCounts(light, lanes)
// entries (one for a one-sample light): the weight the arrival of its k-th sample at
// each lane is multiplied by (shadows); lane i reads the first of its own count of
// them. Empty: every light fully visible, at no cost.
using LaneVisibility = std::span<const ColorLanes>;

void shadeLanes(const ShadingLanes& lanes, const LightingEnvironment& environment,
                ColorLanes& intensity, LaneVisibility visibility = {});

// The most samples any of the 16 lanes' points takes of `light` (lightSampleCount),
// with each lane's count in counts[lane].
int laneSampleCounts(const Light& light, const ShadingLanes& lanes,
                     int (&counts)[kShadingLanes]);

}  // namespace illum
