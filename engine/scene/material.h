#pragma once
// Surface coefficients of Lecture 07 §IV-V. Colours are linear RGB.

#include <optional>
#include <string>

#include "engine/math/types.h"

namespace illum {

// Lecture 07 §IV.C: Phong (V.R)^n_s, or the halfway approximation (N.H)^n_s.
enum class SpecularForm { Phong, Halfway };

// How much a surface reflects into its mirror ray, and a transparent one splits K_t
// between the mirror and the transmitted ray: Off is the chapter's constant weights
// (w(phi) = k_s, a constant K_t); Schlick's approximation or the exact unpolarized
// dielectric Fresnel equations (shading/optics.h).
enum class FresnelMode { Off, Schlick, Exact };

struct Material {
    std::string name;
    Color ambient{0.1f};     // k_a, per surface (the notes' k_d I_a is a slip)
    Color diffuse{0.8f};     // k_d
    Color specular{0.0f};    // k_s
    float shininess = 1.0f;  // n_s >= 1
    Color emission{0.0f};    // I_emiss
    // Beyond the chapter: whether its surfaces also light the scene, as a mesh light of
    // radiance `emission` (light.h's MeshLight); unset: render.emissiveLights.
    std::optional<bool> emitsLight{};
    SpecularForm specularForm = SpecularForm::Phong;
    float transparency = 0.0f;       // K_t in [0, 1]; 0 is opaque
    Color transmissionFilter{1.0f};  // MTL Tf: tints light passing through, in [0, 1]
    float refractiveIndex = 1.0f;    // n of the material's inside; > 0
    // Beyond the chapter (its §V.B-iv-a aside): a uniaxial crystal such as calcite splits
    // the transmitted ray in two. Its ordinary index n_o is refractiveIndex; a positive
    // extraordinaryIndex n_e makes it birefringent, the extraordinary wave's index going
    // from n_o along opticAxis to n_e across it. 0 is isotropic.
    float extraordinaryIndex = 0.0f;
    Vec3 opticAxis{0.0f, 1.0f, 0.0f};  // unit, object space: each object turns it

    bool birefringent() const { return extraordinaryIndex > 0.0f; }
    // Transparent surfaces: true makes them thin sheets (blend and tint, no medium, no
    // bending), false media; unset: decided by the surface's shape (closedSurfaces()).
    // An object's own "thin" comes first.
    std::optional<bool> thin{};
    // Mirror reflection, beyond the chapter: I += k_r I_mirror, the mirror ray traced
    // with the transmission rays' depth budget. 0 is none.
    Color reflectance{0.0f};  // k_r in [0, 1]
    FresnelMode fresnel = FresnelMode::Off;
    // Its textured terms: an index into Scene::materialTextures, or kNoTextures.
    uint32_t textures = kNoTextures;
    static constexpr uint32_t kNoTextures = 0xffffffffu;

    bool textured() const { return textures != kNoTextures; }
};

}  // namespace illum
