// MTL materials as the chapter's: tinyobj's reading of an OBJ's MTL files through
// SceneFiles, and the MTL illum models mapped onto Lecture 07's terms with mirror
// reflection and Fresnel (docs/scene-format.md, illum models).

#include <algorithm>
#include <cmath>
#include <istream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string_view>
#include <utility>

#include "engine/scene/detail/obj_data.h"
#include "engine/scene/detail/scene_sections.h"
#include "engine/scene/detail/text.h"
#include "engine/scene/detail/texture_images.h"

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
    scanLines(file->bytes(), directory_ + "/" + mtlName);
    return true;
}

// Reads the lines as tinyobj's LoadMtl does: trailing blanks, then '\r', are dropped.
void MtlReader::scanLines(const std::string& text, const std::string& path) {
    // The maps' keys, and the colours' a map multiplies (whether they were written).
    static const std::set<std::string_view> kMapKeys = {
        "map_Ka",   "map_Kd",   "map_Ks", "map_Ns", "map_d", "map_Ke", "bump",
        "map_Bump", "map_bump", "norm",   "Ka",     "Kd",    "Ks",     "Ke"};
    TextViewBuffer buffer(text);
    std::istream in(&buffer);
    std::string line, name;
    for (int number = 1; std::getline(in, line); ++number) {
        line.erase(line.find_last_not_of(" \t") + 1);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        size_t start = std::min(line.find_first_not_of(" \t"), line.size());
        std::string_view token = std::string_view(line).substr(start);
        auto startsWithKey = [&](std::string_view key) {
            return token.size() > key.size() && token.substr(0, key.size()) == key &&
                   (token[key.size()] == ' ' || token[key.size()] == '\t');
        };
        if (startsWithKey("newmtl")) {
            name = std::string(token.substr(7));
            mapLines[name].file = path;
        }
        if (startsWithKey("illum")) namesWithIllum.insert(name);
        std::string_view key = token.substr(0, token.find_first_of(" \t"));
        if (kMapKeys.count(key)) mapLines[name].lines.emplace(std::string(key), number);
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

// An MTL map's file as SceneFiles reads it: relative to its MTL's folder, with a
// Windows exporter's '\\' read as '/'.
std::string mapPath(std::string name, const MtlMapLines& lines, const ObjSource& source) {
    std::replace(name.begin(), name.end(), '\\', '/');
    if (fs::path(name).is_absolute()) return name;
    fs::path mtl(lines.file.empty() ? source.path : lines.file);
    fs::path directory = mtl.parent_path();
    return (directory.empty() ? fs::path(name) : directory / name).string();
}

// "chair.mtl:12: map_Kd": the first of `keys` the material's MTL lines hold.
std::string mapWhere(const MtlMapLines& lines, std::initializer_list<const char*> keys,
                     const ObjSource& source) {
    std::string file =
        fs::path(lines.file.empty() ? source.path : lines.file).filename().string();
    for (const char* key : keys) {
        auto found = lines.lines.find(key);
        if (found != lines.lines.end())
            return file + ":" + std::to_string(found->second) + ": " + key;
    }
    return file + ": " + *keys.begin();
}

// One map of an MTL material (docs/scene-format.md, Textures): -o and -s into its
// uvTransform, -clamp its wraps, -colorspace its colour space; the term's constant is
// its factor, as the MTL multiplies a map by its K. A map whose file cannot be read is
// warned of and left out: the term keeps its constant, as before textures were read.
std::optional<TextureBinding> readMtlMap(const std::string& name,
                                         const tinyobj::texture_option_t& option,
                                         std::initializer_list<const char*> keys,
                                         TextureColorSpace colorSpace, Color factor,
                                         const MtlMapLines& lines,
                                         const ObjSource& source, ObjResult& result) {
    if (name.empty()) return std::nullopt;
    const std::string path = mapPath(name, lines, source);
    const std::string where = mapWhere(lines, keys, source);
    if (std::string problem = source.files.keep(path); !problem.empty()) {
        result.warnings.push_back(where + ": cannot open texture file '" + path +
                                  "': " + problem + "; the term uses its constant alone");
        return std::nullopt;
    }
    std::string space = lowerCase(option.colorspace);
    if (space == "linear") colorSpace = TextureColorSpace::Linear;
    if (space == "srgb") colorSpace = TextureColorSpace::Srgb;
    TextureBinding binding;
    binding.image = addTextureImage(result.textures, {path, where, colorSpace, {}});
    binding.uvTransform =
        uvScaleOffset(Vec2(finiteOr(float(option.scale[0]), 1.0f),
                           finiteOr(float(option.scale[1]), 1.0f)),
                      Vec2(finiteOr(float(option.origin_offset[0]), 0.0f),
                           finiteOr(float(option.origin_offset[1]), 0.0f)));
    binding.wrapS = binding.wrapT =
        option.clamp ? TextureWrap::Clamp : TextureWrap::Repeat;
    binding.factor = factor;
    binding.channel = option.imfchan == 'g' ? 1 : option.imfchan == 'b' ? 2 : 0;
    return binding;
}

// The material's maps onto the chapter's terms, after its illum model moved them: illum
// 0's diffuse is its emission, illum 1 has no specular.
MaterialTextures readMtlMaps(const tinyobj::material_t& mtl, const Material& material,
                             int illum, const MtlMapLines& lines, const ObjSource& source,
                             ObjResult& result) {
    const auto srgb = TextureColorSpace::Srgb, linear = TextureColorSpace::Linear;
    auto map = [&](const std::string& name, const tinyobj::texture_option_t& option,
                   std::initializer_list<const char*> keys, TextureColorSpace space,
                   Color factor) {
        return readMtlMap(name, option, keys, space, factor, lines, source, result);
    };
    // A map whose colour is not written is the image alone, as Blender's OBJ exporter
    // means it (it writes map_Kd without Kd, map_Ke without Ke) and its importer reads
    // it; not tinyobj's Kd 0.6 or Ke 0.
    auto written = [&](const char* key, const Color& colour) {
        return lines.lines.count(key) ? colour : Color(1.0f);
    };
    MaterialTextures maps;
    maps.ambient = map(mtl.ambient_texname, mtl.ambient_texopt, {"map_Ka"}, srgb,
                       written("Ka", material.ambient));
    maps.diffuse = map(mtl.diffuse_texname, mtl.diffuse_texopt, {"map_Kd"}, srgb,
                       illum == 0 ? material.emission : written("Kd", material.diffuse));
    maps.specular = map(mtl.specular_texname, mtl.specular_texopt, {"map_Ks"}, srgb,
                        written("Ks", material.specular));
    maps.shininess = map(mtl.specular_highlight_texname, mtl.specular_highlight_texopt,
                         {"map_Ns"}, linear, Color(material.shininess));
    maps.emission = map(mtl.emissive_texname, mtl.emissive_texopt, {"map_Ke"}, srgb,
                        written("Ke", material.emission));
    // map_d: the cut-out's coverage; K_t stays 1 - d.
    maps.coverage =
        map(mtl.alpha_texname, mtl.alpha_texopt, {"map_d"}, linear, Color(1.0f));
    maps.bump = map(mtl.bump_texname, mtl.bump_texopt, {"bump", "map_Bump", "map_bump"},
                    linear, Color(1.0f));
    maps.bumpMultiplier = finiteOr(float(mtl.bump_texopt.bump_multiplier), 1.0f);
    maps.normal =
        map(mtl.normal_texname, mtl.normal_texopt, {"norm"}, linear, Color(1.0f));
    maps.normalScale = finiteOr(float(mtl.normal_texopt.bump_multiplier), 1.0f);
    if (illum == 0) {
        if (!maps.emission) maps.emission = maps.diffuse;
        maps.ambient.reset(), maps.diffuse.reset(), maps.specular.reset();
    }
    if (illum == 1) maps.specular.reset();
    return maps;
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
    for (size_t i = 0; i < obj.materials.size(); ++i) {
        const tinyobj::material_t& mtl = obj.materials[i];
        if (mtl.name.empty()) continue;
        int illum = illumOf(obj, mtl, source, result);
        result.materials.push_back(
            materialFromMtl(mtl, illum, source.fileName + ":" + mtl.name));
        warnOfMtlReflectancesAboveOne(mtl, result.materials.back().transparency, source,
                                      result);
        sceneIds[i] = firstId + uint32_t(result.materials.size() - 1);
        auto lines = obj.mapLines.find(mtl.name);
        MaterialTextures maps = readMtlMaps(
            mtl, result.materials.back(), illum,
            lines == obj.mapLines.end() ? MtlMapLines{} : lines->second, source, result);
        attachTextures(result.materials.back(), std::move(maps), result.materialTextures);
    }
    return sceneIds;
}

}  // namespace illum::detail
