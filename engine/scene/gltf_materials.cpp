// glTF materials mapped onto the chapter's terms (gltf_mapping.h), each once
// (detail/gltf_reader.h).

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <limits>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "engine/scene/detail/gltf_reader.h"
#include "engine/scene/detail/text.h"
#include "engine/scene/detail/texture_images.h"
#include "engine/scene/gltf_mapping.h"
#include "engine/scene/mesh.h"
#include "engine/scene/settings.h"

namespace illum::detail {

namespace {

// A number in an extension's object, or `fallback`.
double extensionNumber(const tinygltf::ExtensionMap& extensions, const char* extension,
                       const char* key, double fallback) {
    auto found = extensions.find(extension);
    if (found == extensions.end() || !found->second.Has(key)) return fallback;
    const tinygltf::Value& value = found->second.Get(key);
    return value.IsNumber() ? value.GetNumberAsDouble() : fallback;
}

Color extensionColor(const tinygltf::ExtensionMap& extensions, const char* extension,
                     const char* key, Color fallback) {
    auto found = extensions.find(extension);
    if (found == extensions.end() || !found->second.Has(key)) return fallback;
    const tinygltf::Value& value = found->second.Get(key);
    if (!value.IsArray() || value.ArrayLen() < 3) return fallback;
    Color color;
    for (int i = 0; i < 3; ++i) {
        if (!value.Get(i).IsNumber()) return fallback;
        color[i] = float(value.Get(i).GetNumberAsDouble());
    }
    return color;
}

}  // namespace

// The mapping of docs/scene-format.md's glTF table; values outside their ranges are
// clamped into them, as a viewer would.
GltfReader::Specular GltfReader::specularOf(const tinygltf::Material& source) {
    Specular specular;
    double ior = extensionNumber(source.extensions, "KHR_materials_ior", "ior", 1.5);
    specular.ior = ior >= 1.0 && ior <= 10.0 ? float(ior) : 1.5f;
    double weight = extensionNumber(source.extensions, "KHR_materials_specular",
                                    "specularFactor", 1.0);
    specular.weight = std::isfinite(weight) ? float(std::clamp(weight, 0.0, 1.0)) : 0.0f;
    specular.color =
        glm::clamp(extensionColor(source.extensions, "KHR_materials_specular",
                                  "specularColorFactor", Color(1.0f)),
                   Color(0.0f), Color(1e6f));
    return specular;
}

Material GltfReader::mapMaterial(size_t m) const {
    const tinygltf::Material& source = model_.materials[m];
    IllumExtras extras(source.extras_json_string, index("materials", m), path_);
    extras.take("textures");  // read by materialId
    if (extras.present()) {
        Material material = detail::readMaterial(
            extras.value(),
            fileName_ + ":" +
                (source.name.empty() ? index("materials", m) : source.name));
        warnOfReflectancesAboveOne(
            material, fileName_ + ": " + index("materials", m) + ".extras.illum",
            warnings_);
        return material;
    }
    const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
    auto unit = [](double x) {
        return std::isfinite(x) ? float(std::clamp(x, 0.0, 1.0)) : 0.0f;
    };
    auto unitColor = [&](Color c) { return Color(unit(c.r), unit(c.g), unit(c.b)); };
    Material material;
    material.name =
        fileName_ + ":" + (source.name.empty() ? index("materials", m) : source.name);
    Color base = colorOf(pbr.baseColorFactor, Color(1.0f));
    if (std::string problem = reflectanceAboveOne(base); !problem.empty()) {
        warn(index("materials", m) + ".pbrMetallicRoughness.baseColorFactor: " + problem +
             "; such components are read as 1");
    }
    base = unitColor(base);
    float alpha = pbr.baseColorFactor.size() == 4 ? unit(pbr.baseColorFactor[3]) : 1.0f;
    const Specular specular = specularOf(source);
    GltfSurface surface = surfaceFromMetallicRoughness(
        base, unit(pbr.metallicFactor), specular.ior, specular.weight, specular.color);
    material.diffuse = surface.diffuse;
    material.ambient = surface.diffuse;  // ambient light reflects as diffuse light does
    material.specular = surface.specular;
    material.specularForm = SpecularForm::Halfway;
    material.shininess = shininessFromRoughness(unit(pbr.roughnessFactor));
    double strength = extensionNumber(
        source.extensions, "KHR_materials_emissive_strength", "emissiveStrength", 1.0);
    if (!(strength >= 0.0 && strength < 1e30)) strength = 1.0;
    // I_emiss as it is: radiance in W/(m^2 sr), the lights' scale (gltf_mapping.h).
    // Blender writes an emission of colour c and strength S as c S, which Cycles renders
    // as c S.
    material.emission =
        unitColor(colorOf(source.emissiveFactor, Color(0.0f))) * float(strength);
    material.refractiveIndex = specular.ior;
    float transmission = unit(extensionNumber(
        source.extensions, "KHR_materials_transmission", "transmissionFactor", 0.0));
    const bool blends = source.alphaMode == "BLEND";
    material.transparency = std::max(transmission, blends ? 1.0f - alpha : 0.0f);
    // A textured BLEND has K_t = max(transmission, 1 - alpha x texel) at each point
    // (mapTextures), so it is a transparent thin wall even where alpha is 1.
    const bool textureBlends = blends && pbr.baseColorTexture.index >= 0;
    if (material.transparency > 0.0f || textureBlends) {
        double thickness = extensionNumber(source.extensions, "KHR_materials_volume",
                                           "thicknessFactor", 0.0);
        bool volume = transmission > 0.0f && std::isfinite(thickness) && thickness > 0.0;
        // glTF: transmission without a volume is a thin wall; so is an alpha blend. Read
        // with GltfVolume::Closed, the mesh's shape decides (closedSurfaces()).
        material.thin = !volume;
        if (transmission > 0.0f && !volume && volume_ == GltfVolume::Closed)
            material.thin = std::nullopt;
        Color filter = base;
        if (volume) {
            Color attenuation =
                unitColor(extensionColor(source.extensions, "KHR_materials_volume",
                                         "attenuationColor", Color(1.0f)));
            double distance = extensionNumber(source.extensions, "KHR_materials_volume",
                                              "attenuationDistance",
                                              std::numeric_limits<double>::infinity());
            if (std::isfinite(distance) && distance > 0.0) {
                // attenuationColor is what white light becomes over attenuationDistance;
                // the thickness is crossed at two surfaces, each filtering half of it.
                double exponent = thickness / (2.0 * distance);
                for (int c = 0; c < 3; ++c)
                    filter[c] *= float(std::pow(double(attenuation[c]), exponent));
            }
        }
        material.transmissionFilter = unitColor(filter);
    }
    return material;
}

bool GltfReader::maskedOut(int material) const {
    if (material < 0) return false;
    const tinygltf::Material& source = model_.materials[size_t(material)];
    if (source.alphaMode != "MASK" ||
        source.pbrMetallicRoughness.baseColorTexture.index >= 0 ||
        IllumExtras(source.extras_json_string, "", path_).present())
        return false;
    // As mapTextures reads the two for a textured MASK: clamped to [0, 1], 0 if not
    // finite.
    auto unit = [](double x) {
        return std::isfinite(x) ? float(std::clamp(x, 0.0, 1.0)) : 0.0f;
    };
    const std::vector<double>& factor = source.pbrMetallicRoughness.baseColorFactor;
    float alpha = factor.size() == 4 ? unit(factor[3]) : 1.0f;
    return alpha < unit(source.alphaCutoff);
}

bool GltfReader::transmitsWithoutVolume(size_t m) const {
    const tinygltf::ExtensionMap& extensions = model_.materials[m].extensions;
    double transmission = extensionNumber(extensions, "KHR_materials_transmission",
                                          "transmissionFactor", 0.0);
    double thickness =
        extensionNumber(extensions, "KHR_materials_volume", "thicknessFactor", 0.0);
    return std::isfinite(transmission) && transmission > 0.0 &&
           !(std::isfinite(thickness) && thickness > 0.0);
}

bool GltfReader::closedThinGlass(const TriangleMesh& mesh) const {
    if (volume_ != GltfVolume::Spec || mesh.thin || thinGlassIds_.empty()) return false;
    auto glass = [&](uint32_t id) { return thinGlassIds_.count(id) > 0; };
    if (std::none_of(mesh.materialIds.begin(), mesh.materialIds.end(), glass))
        return false;
    std::vector<uint8_t> closed = closedSurfaces(mesh);
    for (size_t t = 0; t < closed.size(); ++t) {
        if (closed[t] && glass(mesh.materialIds[t])) return true;
    }
    return false;
}

uint32_t GltfReader::materialId(int material, Scene& scene) {
    auto found = materialIds_.find(material);
    if (found != materialIds_.end()) return found->second;
    Material mapped;
    if (material < 0) {
        if (!scene.materials.empty()) return materialIds_[material] = 0;  // the scene's
        mapped.name = "default";  // illum's grey, not glTF's rough metal
    } else {
        mapped = mapMaterial(size_t(material));
        const std::string key = index("materials", size_t(material));
        IllumExtras extras(model_.materials[size_t(material)].extras_json_string, key,
                           path_);
        // illum's own file: its extras.illum.textures, exactly as exported (what glTF's
        // slots say of them too, and what they have no slot for).
        if (!extras.present()) {
            attachTextures(mapped, mapTextures(size_t(material), mapped, scene),
                           scene.materialTextures);
        } else if (Json textures = extras.take("textures"); !textures.is_null()) {
            attachTextures(mapped,
                           illumTextures(textures, key + ".extras.illum.textures", scene),
                           scene.materialTextures);
        }
    }
    uint32_t id = uint32_t(scene.materials.size());
    if (material >= 0 && mapped.thin == true &&
        transmitsWithoutVolume(size_t(material)) &&
        !IllumExtras(model_.materials[size_t(material)].extras_json_string, "", path_)
             .present()) {
        thinGlassIds_.insert(id);  // not illum's own "thin", which says what it means
    }
    scene.materials.push_back(std::move(mapped));
    materialIds_[material] = id;
    return id;
}

}  // namespace illum::detail
