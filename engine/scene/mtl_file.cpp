// MTL materials as the chapter's: tinyobj's reading of an OBJ's MTL files through
// SceneFiles, and the MTL illum models mapped onto Lecture 07's terms with mirror
// reflection and Fresnel (docs/scene-format.md, illum models).

#include <algorithm>
#include <cmath>
#include <istream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>
#include <utility>

#include "engine/scene/detail/obj_data.h"
#include "engine/scene/detail/scene_sections.h"
#include "engine/scene/detail/text.h"

namespace illum::detail {

bool MtlReader::operator()(const std::string& mtlName,
                           std::vector<tinyobj::material_t>* materials,
                           std::map<std::string, int>* nameToIndex, std::string* warning,
                           std::string* error) {
    std::string problem;
    std::optional<FileBytes> file = files_.read(directory_ + "/" + mtlName, problem);
    if (!file) {
        if (warning) {
            *warning += "Material file [ " + mtlName +
                        " ] not found in a path : " + directory_ + "/\n";
        }
        missingFiles.push_back(mtlName);
        return false;
    }
    TextViewBuffer buffer(file->bytes());
    std::istream stream(&buffer);
    tinyobj::LoadMtl(nameToIndex, materials, &stream, warning, error);
    scanIllum(file->bytes());
    return true;
}

// Reads the lines as tinyobj's LoadMtl does: trailing blanks, then '\r', are dropped.
void MtlReader::scanIllum(const std::string& text) {
    TextViewBuffer buffer(text);
    std::istream in(&buffer);
    std::string line, name;
    while (std::getline(in, line)) {
        line.erase(line.find_last_not_of(" \t") + 1);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        size_t start = std::min(line.find_first_not_of(" \t"), line.size());
        std::string_view token = std::string_view(line).substr(start);
        auto startsWithKey = [&](std::string_view key) {
            return token.size() > key.size() && token.substr(0, key.size()) == key &&
                   (token[key.size()] == ' ' || token[key.size()] == '\t');
        };
        if (startsWithKey("newmtl")) name = std::string(token.substr(7));
        if (startsWithKey("illum")) namesWithIllum.insert(name);
    }
}

namespace {

using Json = nlohmann::ordered_json;  // writes numbers in messages as the scene file does

float finiteOr(float x, float fallback) { return std::isfinite(x) ? x : fallback; }

Color mtlColor(const tinyobj::real_t rgb[3],
               float max = std::numeric_limits<float>::max()) {
    Color color;
    for (int i = 0; i < 3; ++i)
        color[i] = std::clamp(finiteOr(float(rgb[i]), 0.0f), 0.0f, max);
    return color;
}

float meanOf(Color c) { return (c.r + c.g + c.b) / 3.0f; }
float maxOf(Color c) { return std::max({c.r, c.g, c.b}); }

bool isTransparentIllum(int illum) {
    return illum == 4 || illum == 6 || illum == 7 || illum == 9;
}

// illum 4, 6, 7, 9. K_t = 1 - d when d < 1 (tinyobj reads Tr as d = 1 - Tr), with Tf as
// the tint. When d is 1 or missing but Tf is below 1, the file means Tf as transparency:
// K_t = 1 - mean(Tf), and the tint keeps Tf's hue at full strength (Tf / max(Tf)) so
// the light is not dimmed twice. Tf 0 0 0 is tinyobj's value for "no Tf" and is ignored.
void applyMtlTransparency(Material& material, const tinyobj::material_t& mtl, int illum) {
    Color filter = mtlColor(mtl.transmittance, 1.0f);
    float dissolve = std::clamp(finiteOr(float(mtl.dissolve), 1.0f), 0.0f, 1.0f);
    bool hasFilter = maxOf(filter) > 0.0f;
    if (dissolve < 1.0f) {
        material.transparency = 1.0f - dissolve;
        material.transmissionFilter = hasFilter ? filter : Color(1.0f);
    } else if (hasFilter && meanOf(filter) < 1.0f) {
        material.transparency = 1.0f - meanOf(filter);
        material.transmissionFilter = filter / maxOf(filter);
    }
    float ior = finiteOr(float(mtl.ior), 1.0f);
    bool refracts = illum == 4 || illum == 6 || illum == 7;
    material.refractiveIndex = refracts && ior > 0.0f ? std::min(ior, 100.0f) : 1.0f;
}

// The MTL illum models, mapped to Lecture 07's model with mirror reflection and Fresnel
// (docs/scene-format.md, illum models): the reflecting ones mirror with k_r = Ks.
void applyIllumModel(Material& material, const tinyobj::material_t& mtl, int illum) {
    switch (illum) {
        case 0:  // constant colour Kd, no lighting
            material.emission += material.diffuse;
            material.ambient = material.diffuse = material.specular = Color(0.0f);
            break;
        case 1:  // ambient + diffuse
            material.specular = Color(0.0f);
            break;
        default:  // 2 and 10 Phong; the others reflect, refract or both
            if (isTransparentIllum(illum)) applyMtlTransparency(material, mtl, illum);
            if (illum == 3 || illum == 4 || illum == 5 || illum == 6 || illum == 8) {
                material.reflectance = glm::clamp(material.specular, 0.0f, 1.0f);
            }
            if (illum == 5 || illum == 7) material.fresnel = FresnelMode::Schlick;
            break;
    }
}

Material materialFromMtl(const tinyobj::material_t& mtl, int illum,
                         const std::string& name) {
    Material material;
    material.name = name;
    material.ambient = mtlColor(mtl.ambient);
    material.diffuse = mtlColor(mtl.diffuse);
    material.specular = mtlColor(mtl.specular);
    material.emission = mtlColor(mtl.emission);
    // n_s >= 1; MTL files often write Ns 0.
    material.shininess = std::max(finiteOr(float(mtl.shininess), 1.0f), 1.0f);
    applyIllumModel(material, mtl, illum);
    return material;
}

std::vector<std::string> textureNames(const tinyobj::material_t& mtl) {
    std::vector<std::string> names;
    for (const std::string* name :
         {&mtl.ambient_texname, &mtl.diffuse_texname, &mtl.specular_texname,
          &mtl.specular_highlight_texname, &mtl.bump_texname, &mtl.displacement_texname,
          &mtl.alpha_texname, &mtl.reflection_texname, &mtl.roughness_texname,
          &mtl.metallic_texname, &mtl.sheen_texname, &mtl.emissive_texname,
          &mtl.normal_texname}) {
        if (!name->empty()) names.push_back(*name);
    }
    return names;
}

// The material's illum model: 2 (Phong) when the MTL gives none or one outside 0..10.
int illumOf(const ObjData& obj, const tinyobj::material_t& mtl, const ObjSource& source,
            ObjResult& result) {
    const std::string where = source.fileName + ": material '" + mtl.name + "'";
    int illum = obj.namesWithIllum.count(mtl.name) ? mtl.illum : 2;
    if (illum < 0 || illum > 10) {
        result.warnings.push_back(where + " has illum " + std::to_string(illum) +
                                  "; read as illum 2 (Phong)");
        illum = 2;
    }
    if (!isTransparentIllum(illum) && mtl.dissolve < 1.0f) {
        result.warnings.push_back(where + " has d " + Json(mtl.dissolve).dump() +
                                  " but illum " + std::to_string(illum) +
                                  ", which is opaque; d is ignored");
    }
    return illum;
}

// Ka, Kd and Ks as written (before the illum model moves them), one warning per key with
// a component above 1 once weighted by the material's 1 - K_t (reflectanceAboveOne()).
void warnOfMtlReflectancesAboveOne(const tinyobj::material_t& mtl, float transparency,
                                   const ObjSource& source, ObjResult& result) {
    for (auto [key, rgb] : {std::pair{"Ka", mtl.ambient}, std::pair{"Kd", mtl.diffuse},
                            std::pair{"Ks", mtl.specular}}) {
        std::string problem = reflectanceAboveOne(mtlColor(rgb), transparency);
        if (!problem.empty()) {
            result.warnings.push_back(source.fileName + ": material '" + mtl.name +
                                      "': " + key + ": " + problem);
        }
    }
}

}  // namespace

std::vector<uint32_t> convertMaterials(const ObjData& obj, const ObjSource& source,
                                       uint32_t firstId, ObjResult& result) {
    std::vector<uint32_t> sceneIds(obj.materials.size(), 0);
    std::vector<std::string> textures;
    for (size_t i = 0; i < obj.materials.size(); ++i) {
        const tinyobj::material_t& mtl = obj.materials[i];
        if (mtl.name.empty()) continue;
        int illum = illumOf(obj, mtl, source, result);
        result.materials.push_back(
            materialFromMtl(mtl, illum, source.fileName + ":" + mtl.name));
        warnOfMtlReflectancesAboveOne(mtl, result.materials.back().transparency, source,
                                      result);
        sceneIds[i] = firstId + uint32_t(result.materials.size() - 1);
        for (std::string& name : textureNames(mtl)) {
            if (std::find(textures.begin(), textures.end(), name) == textures.end()) {
                textures.push_back(std::move(name));
            }
        }
    }
    if (!textures.empty()) {
        result.warnings.push_back(source.fileName + ": texture maps are ignored: " +
                                  listWithLimit(textures, 8));
    }
    return sceneIds;
}

}  // namespace illum::detail
