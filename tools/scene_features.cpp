#include "tools/scene_features.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <variant>

#include "engine/core/overloaded.h"
#include "engine/shading/lights.h"

namespace illum {

namespace {

// "glass, water and 3 more".
std::string namesWithLimit(const std::vector<std::string>& names, size_t limit = 4) {
    std::string text;
    for (size_t i = 0; i < std::min(names.size(), limit); ++i)
        text += (i ? ", " : "") + names[i];
    if (names.size() > limit)
        text += " and " + std::to_string(names.size() - limit) + " more";
    return text;
}

// "1 light", "2 lights": `what` is the plural; its final s goes for one.
std::string count(size_t n, const std::string& what) {
    bool one = n == 1 && !what.empty() && what.back() == 's';
    return std::to_string(n) + " " + (one ? what.substr(0, what.size() - 1) : what);
}

}  // namespace

SceneFeatures sceneFeatures(const Scene& scene) {
    SceneFeatures f;
    bool shadows = scene.settings.shadows;
    for (const Light& light : scene.lights) {
        auto shaped = [&](int samples, float errorTarget) {  // a light with a shape
            f.shadowCastingShaped += castsShadows(light, shadows);
            if (!f.shapeSamples.empty()) f.shapeSamples += ", ";
            char target[32];
            std::snprintf(target, sizeof target, "%g", double(errorTarget));
            f.shapeSamples += samples > 0
                                  ? std::to_string(samples)
                                  : std::string("auto (error target ") + target + ")";
        };  // one case per kind: a new kind comes here
        std::visit(Overloaded{[&](const PointLight& point) {
                                  ++f.pointLights;
                                  f.attenuatedLights += !point.attenuation.isNone();
                                  f.shadowCastingLights += castsShadows(light, shadows);
                              },
                              [&](const DirectionalLight&) {
                                  ++f.directionalLights;
                                  f.shadowCastingLights += castsShadows(light, shadows);
                              },
                              [&](const SpotLight& spot) {
                                  ++f.spotLights;
                                  f.attenuatedLights += !spot.attenuation.isNone();
                                  f.angularExponents += spot.angularExponent > 0.0f;
                                  f.shadowCastingLights += castsShadows(light, shadows);
                              },
                              [&](const StripLight& strip) {
                                  ++f.stripLights;
                                  shaped(strip.samples, strip.errorTarget);
                              },
                              [&](const QuadLight& quad) {
                                  ++f.quadLights;
                                  shaped(quad.samples, quad.errorTarget);
                              },
                              [&](const DiscLight& disc) {
                                  ++f.discLights;
                                  shaped(disc.samples, disc.errorTarget);
                              },
                              [&](const SphereLight& sphere) {
                                  ++f.sphereLights;
                                  shaped(sphere.samples, sphere.errorTarget);
                              },
                              [&](const MeshLight& mesh) {
                                  ++f.meshLights;
                                  shaped(mesh.samples, mesh.errorTarget);
                              },
                              [&](const EnvironmentLight& sky) {
                                  ++f.environmentLights;
                                  shaped(sky.samples, sky.errorTarget);
                              }},
                   light);
    }
    for (const Material& m : scene.materials) {
        bool specular = m.specular != Color(0.0f);
        f.specularMaterials += specular;
        SpecularForm form =
            scene.settings.overrideSpecular ? scene.settings.specular : m.specularForm;
        f.halfwayMaterials += specular && form == SpecularForm::Halfway;
        f.emissiveMaterials += m.emission != Color(0.0f);
        f.transparentMaterials += mayTransmit(m, scene.materialTextures);
        f.birefringentMaterials += m.transparency > 0.0f && m.birefringent();
        bool mirror = m.reflectance != Color(0.0f);
        f.mirrorMaterials += mirror;
        FresnelMode fresnel = scene.settings.fresnel.value_or(m.fresnel);
        f.fresnelMaterials +=
            fresnel != FresnelMode::Off && (mirror || m.transparency > 0.0f);
    }
    if (f.transparentMaterials > 0) {
        // Per material: on a medium somewhere, on a thin sheet somewhere.
        std::vector<uint8_t> medium(scene.materials.size(), 0),
            thin(scene.materials.size(), 0);
        auto use = [&](uint32_t materialId, bool thinSheet) {
            if (!mayTransmit(scene.materials[materialId], scene.materialTextures)) return;
            (thinSheet ? thin : medium)[materialId] = 1;
        };
        for (const TriangleMesh& mesh : scene.meshes) {
            std::vector<uint8_t> thinTriangles =
                thinSheetTriangles(mesh, scene.materials, scene.materialTextures);
            for (size_t t = 0; t < thinTriangles.size(); ++t) {
                f.thinSheetTriangles += thinTriangles[t];
                use(mesh.materialIds[t], thinTriangles[t]);
            }
        }
        for (const AnalyticSphere& sphere : scene.spheres) {
            bool thinSheet = isThinSheet(sphere, scene.materials);
            f.thinSpheres += thinSheet;
            use(sphere.materialId, thinSheet);
        }
        for (size_t m = 0; m < scene.materials.size(); ++m) {
            const Material& material = scene.materials[m];
            if (medium[m] && material.refractiveIndex != 1.0f)
                f.refractingMaterials.push_back(material.name);
            if (thin[m]) f.thinMaterials.push_back(material.name);
        }
    }
    f.fog = scene.fog.enabled();
    f.vertexShading =
        scene.settings.shading != ShadingMode::Phong && scene.triangleCount() > 0;
    f.triangles = scene.triangleCount();
    f.spheres = scene.spheres.size();
    f.materials = scene.materials.size();
    f.meshes = scene.meshes.size();
    return f;
}

uint32_t SceneFeatures::usedModelFeatures() const {
    return (spotLights ? kSpotCones : 0u) | (attenuatedLights ? kRadialAttenuation : 0u) |
           (fog ? kFog : 0u) | (transparentMaterials ? kTransmission : 0u) |
           (vertexShading ? kVertexShading : 0u) |
           (shadowCastingLights + shadowCastingShaped ? kShadows : 0u) |
           (mirrorMaterials || fresnelMaterials ? kMirrorReflection : 0u) |
           (stripLights + quadLights + discLights + sphereLights + meshLights +
                    environmentLights
                ? kStripLights
                : 0u);
}

std::vector<std::string> SceneFeatures::describe() const {
    std::vector<std::string> lines;
    lines.push_back("lights: " + std::to_string(pointLights) + " point, " +
                    std::to_string(directionalLights) + " directional, " +
                    std::to_string(spotLights) + " spot");
    std::string kinds;
    if (stripLights) kinds += std::to_string(stripLights) + " strip";
    if (quadLights)
        kinds += (kinds.empty() ? "" : ", ") + std::to_string(quadLights) + " quad";
    if (discLights)
        kinds += (kinds.empty() ? "" : ", ") + std::to_string(discLights) + " disc";
    if (sphereLights)
        kinds += (kinds.empty() ? "" : ", ") + std::to_string(sphereLights) + " sphere";
    if (meshLights)
        kinds += (kinds.empty() ? "" : ", ") + std::to_string(meshLights) + " mesh";
    if (environmentLights)
        kinds += (kinds.empty() ? "" : ", ") + std::to_string(environmentLights) +
                 " environment";
    lines.push_back(
        kinds.empty() ? "lights with a shape: none"
                      : "lights with a shape: " + kinds + "; samples per shaded point " +
                            shapeSamples + "; " + std::to_string(shadowCastingShaped) +
                            " cast shadows (a ray per sample); seen as emission");
    lines.push_back(
        attenuatedLights
            ? "radial attenuation: " + count(attenuatedLights, "lights")
            : "radial attenuation: none (a0 = 1, a1 = a2 = 0 on every point and spot "
              "light)");
    lines.push_back(spotLights ? "spot cones: " + count(spotLights, "lights") + ", " +
                                     std::to_string(angularExponents) + " with a_e > 0"
                               : "spot cones: none");
    if (shadowCastingLights > 0) {
        lines.push_back("shadows: " + count(shadowCastingLights, "lights") +
                        (shadowCastingLights == 1 ? " casts" : " cast") +
                        " them (a shadow ray per lit point and light)" +
                        (shadowCastingShaped
                             ? ", and " + count(shadowCastingShaped, "shaped lights") +
                                   " (a ray per sample)"
                             : ""));
    } else if (shadowCastingShaped > 0) {
        lines.push_back("shadows: " + count(shadowCastingShaped, "shaped lights") +
                        (shadowCastingShaped == 1 ? " casts" : " cast") +
                        " them (a ray per sample), no other light");
    } else {
        lines.push_back("shadows: none (render.shadows off, no light's castShadows)");
    }
    lines.push_back("specular: " + count(specularMaterials, "materials") + " (" +
                    std::to_string(halfwayMaterials) + " halfway" + ")");
    lines.push_back("emission: " + count(emissiveMaterials, "materials"));
    auto named = [](const std::vector<std::string>& names, const std::string& what) {
        return std::to_string(names.size()) + " " + what +
               (names.empty() ? "" : ": " + namesWithLimit(names));
    };
    lines.push_back(
        transparentMaterials
            ? "transparency: " + count(transparentMaterials, "materials") + " (" +
                  named(refractingMaterials, "refracting") +
                  (thinMaterials.empty()
                       ? std::string()
                       : "; " + named(thinMaterials, "thin, bending nothing")) +
                  (birefringentMaterials > 0
                       ? "; " + std::to_string(birefringentMaterials) +
                             " birefringent: two rays into each"
                       : std::string()) +
                  "); transmission rays only from these"
            : "transparency: none; no secondary ray is traced");
    if (transparentMaterials > 0) {
        lines.push_back(thinSheetTriangles + thinSpheres > 0
                            ? "thin sheets: " + count(thinSheetTriangles, "triangles") +
                                  ", " + count(thinSpheres, "spheres") +
                                  " (open or \"thin\": they blend and tint, no medium)"
                            : "thin sheets: none; every transparent surface is a medium");
    }
    lines.push_back(mirrorMaterials + fresnelMaterials > 0
                        ? "mirror reflection: " + count(mirrorMaterials, "materials") +
                              " with k_r > 0, " + count(fresnelMaterials, "materials") +
                              " with Fresnel; mirror rays from these only"
                        : "mirror reflection: none");
    lines.push_back(fog ? "fog: on" : "fog: none");
    return lines;
}

}  // namespace illum
