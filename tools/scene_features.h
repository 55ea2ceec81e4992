#pragma once
// What a scene uses of the model, for `illum info` and for rendering only what is needed.

#include <cstddef>
#include <string>
#include <vector>

#include "engine/core/model_features.h"
#include "engine/scene/scene.h"

namespace illum {

struct SceneFeatures {
    size_t pointLights = 0, directionalLights = 0, spotLights = 0;
    size_t attenuatedLights =
        0;  // point and spot lights with a0, a1, a2 other than 1, 0, 0
    size_t angularExponents = 0;   // spot lights with a_e > 0
    size_t specularMaterials = 0;  // k_s > 0
    size_t halfwayMaterials = 0;   // (N.H)^n_s, after the render's override
    size_t emissiveMaterials = 0;
    size_t transparentMaterials = 0;  // K_t > 0: transmission rays from these only
    // K_t > 0 and n != 1 on some surface that is a medium (not a thin sheet); their
    // names, and those of the transparent materials on some thin sheet (which bend
    // nothing). A material on both kinds of surface is in both.
    std::vector<std::string> refractingMaterials, thinMaterials;
    size_t birefringentMaterials = 0;  // K_t > 0 and n_e set: two transmitted rays
    size_t thinSheetTriangles = 0;  // transparent, and no medium (thinSheetTriangles())
    size_t thinSpheres = 0;
    size_t shadowCastingLights = 0;  // castsShadows() under render.shadows
    size_t stripLights = 0, quadLights = 0, discLights = 0,  // lights with a shape
        sphereLights = 0, meshLights = 0, environmentLights = 0;
    size_t shadowCastingShaped = 0;  // of the lights with a shape
    std::string shapeSamples;        // each one's samples: "16, auto (error target 0.02)"
    size_t mirrorMaterials = 0;      // k_r > 0
    size_t fresnelMaterials = 0;     // Fresnel on (after render.fresnel), K_t or k_r > 0
    bool fog = false;
    bool vertexShading = false;  // flat, Gouraud or fast Phong on some mesh
    size_t triangles = 0, spheres = 0, materials = 0, meshes = 0;

    // The model features (model_features.h) the render needs; the rest it skips.
    uint32_t usedModelFeatures() const;

    // One line per feature in use and per one left out, for people.
    std::vector<std::string> describe() const;
};

SceneFeatures sceneFeatures(const Scene& scene);

}  // namespace illum
