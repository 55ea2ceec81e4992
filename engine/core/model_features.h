#pragma once
// Parts of the lighting model that a render path can be compiled without.
//
// The renderer is compiled with all of them and skips at run time, per light or per
// render, what the scene does not use (a point light with a0 = 1, a1 = a2 = 0 takes the
// loop without the attenuation arithmetic; an opaque scene without fog never calls the
// transmission pass). Bench-only builds compiled with some of them left out
// (compiled_features.h) measure that skipping at run time costs nothing against not
// having the code at all (bench/feature_cost.py).

#include <cstdint>

namespace illum {

enum ModelFeature : uint32_t {
    kSpotCones = 1u << 0,          // §II.F: the cone test and (V_obj . V_light)^a_e
    kRadialAttenuation = 1u << 1,  // §II.D: f_rad = 1 / (a0 + a1 d + a2 d^2)
    kFog = 1u << 2,                // §VI: exponential fog per segment
    kTransmission = 1u << 3,       // §V: the K_t blend, secondary rays, the medium stack
    kVertexShading = 1u << 4,      // §IX: flat, Gouraud and fast Phong from the vertices
    // Beyond the chapter:
    kShadows = 1u << 5,           // shadow rays towards the lights (render.shadows)
    kMirrorReflection = 1u << 6,  // mirror rays (k_r) and Fresnel's split of K_t
    kStripLights = 1u << 7,       // strip lights' samples and tubes (§II.A's question)
};

inline constexpr uint32_t kAllModelFeatures = kSpotCones | kRadialAttenuation | kFog |
                                              kTransmission | kVertexShading | kShadows |
                                              kMirrorReflection | kStripLights;

}  // namespace illum
