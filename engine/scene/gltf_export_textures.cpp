// The textures of `illum export` (detail/gltf_texture_writer.h): the inverse of the
// glTF reader's (gltf_textures.cpp) for the slots glTF has, and every binding in
// extras.illum.textures.

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/error.h"
#include "engine/scene/detail/gltf_illum_textures.h"
#include "engine/scene/detail/gltf_texture_writer.h"
#include "engine/scene/settings.h"

namespace illum::detail {
namespace {

using Json = nlohmann::ordered_json;

// glTF's sampler codes.
constexpr int kNearest = 9728, kRepeat = 10497, kClampToEdge = 33071,
              kMirroredRepeat = 33648;

Json array(Color c) { return Json::array({c.r, c.g, c.b}); }

// The image type glTF names, from the bytes' signature; "" for neither PNG nor JPEG.
std::string mimeTypeOf(const std::string& bytes) {
    if (bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) return "image/png";
    if (bytes.compare(0, 3, "\xff\xd8\xff") == 0) return "image/jpeg";
    return "";
}

int wrapCode(TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::Clamp:
            return kClampToEdge;
        case TextureWrap::Mirror:
            return kMirroredRepeat;
        default:  // Repeat; Black has no glTF mode (textureInfo says so)
            return kRepeat;
    }
}

// The reader's stored transform M (t up the image) back in glTF's (u, v), K = F M F,
// and K = T(offset) R(rotation) S(scale) as KHR_texture_transform writes it; nullopt
// when K is no such product (a shear).
struct UvTransform {
    Vec2 offset{0.0f}, scale{1.0f};
    float rotation = 0.0f;
};
std::optional<UvTransform> gltfTransform(const Mat3& stored) {
    const Mat3 flip(1.0f, 0.0f, 0.0f, 0.0f, -1.0f, 0.0f, 0.0f, 1.0f, 1.0f);
    const Mat3 k = flip * stored * flip;
    UvTransform t;
    t.offset = Vec2(k[2]);
    t.scale.x = glm::length(Vec2(k[0]));
    // Column 0 is scale.x (cos r, -sin r), column 1 scale.y (sin r, cos r).
    t.rotation = t.scale.x > 0.0f ? std::atan2(-k[0].y, k[0].x) : 0.0f;
    const float c = std::cos(t.rotation), s = std::sin(t.rotation);
    t.scale.y = k[1].x * s + k[1].y * c;
    const Vec2 rebuilt0 = t.scale.x * Vec2(c, -s), rebuilt1 = t.scale.y * Vec2(s, c);
    const float scale =
        1e-5f * std::max({1.0f, glm::length(Vec2(k[0])), glm::length(Vec2(k[1]))});
    if (glm::length(rebuilt0 - Vec2(k[0])) > scale ||
        glm::length(rebuilt1 - Vec2(k[1])) > scale || k[0].z != 0.0f || k[1].z != 0.0f ||
        k[2].z != 1.0f)
        return std::nullopt;
    return t;
}

bool sameLookup(const TextureBinding& a, const TextureBinding& b) {
    return a.image == b.image && a.uvSet == b.uvSet && a.uvTransform == b.uvTransform &&
           a.wrapS == b.wrapS && a.wrapT == b.wrapT && a.filter == b.filter;
}

// What each slot's glTF readers decode its image as.
constexpr TextureColorSpace kSrgb = TextureColorSpace::Srgb,
                            kLinear = TextureColorSpace::Linear;

}  // namespace

std::string base64(const std::string& bytes) {
    static const char* kDigits =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string text;
    text.reserve((bytes.size() + 2) / 3 * 4);
    for (size_t i = 0; i < bytes.size(); i += 3) {
        uint32_t chunk = uint32_t(uint8_t(bytes[i])) << 16;
        if (i + 1 < bytes.size()) chunk |= uint32_t(uint8_t(bytes[i + 1])) << 8;
        if (i + 2 < bytes.size()) chunk |= uint32_t(uint8_t(bytes[i + 2]));
        text += kDigits[(chunk >> 18) & 63];
        text += kDigits[(chunk >> 12) & 63];
        text += i + 1 < bytes.size() ? kDigits[(chunk >> 6) & 63] : '=';
        text += i + 2 < bytes.size() ? kDigits[chunk & 63] : '=';
    }
    return text;
}

size_t GltfTextureWriter::imageIndex(uint32_t sceneImage) {
    const TextureImage& image = scene_.textures.at(sceneImage);
    if (auto found = imageOfPath_.find(image.path); found != imageOfPath_.end())
        return found->second;
    // The bytes the renderer reads (openTextures): the model's own, or the file's
    // through SceneFiles.
    std::string bytes;
    if (image.bytes) {
        bytes.assign(image.bytes->begin(), image.bytes->end());
    } else {
        std::string problem;
        std::optional<FileBytes> read = files_.read(image.path, problem);
        if (!read)
            throw Error(image.where + ": cannot read texture file '" + image.path +
                        "': " + problem);
        bytes = read->bytes();
    }
    const std::string mimeType = mimeTypeOf(bytes);
    Json json = Json::object();
    if (container_ == GltfContainer::Binary) {
        json["bufferView"] = addView_(bytes);
        json["mimeType"] = mimeType.empty() ? "application/octet-stream" : mimeType;
    } else {
        json["uri"] =
            "data:" + (mimeType.empty() ? "application/octet-stream" : mimeType) +
            ";base64," + base64(bytes);
    }
    images_.push_back(json);
    imageProblems_.push_back(
        mimeType.empty() ? "its image '" + image.path +
                               "' is neither PNG nor JPEG, which glTF's textures take"
                         : "");
    imageOfPath_[image.path] = images_.size() - 1;
    return images_.size() - 1;
}

Json GltfTextureWriter::textureInfo(const TextureBinding& binding,
                                    std::vector<std::string>& problems) {
    const size_t image = imageIndex(binding.image);
    if (!imageProblems_[image].empty()) problems.push_back(imageProblems_[image]);
    if (binding.wrapS == TextureWrap::Black || binding.wrapT == TextureWrap::Black)
        problems.push_back("glTF has no black wrap (written as clamp to edge)");
    const bool nearest = binding.filter == TextureFilter::Closest;
    auto samplerKey =
        std::tuple(wrapCode(binding.wrapS), wrapCode(binding.wrapT), nearest ? 1 : 0);
    auto [sampler, newSampler] = samplerOf_.try_emplace(samplerKey, samplers_.size());
    if (newSampler) {
        Json json = {{"wrapS", std::get<0>(samplerKey)},
                     {"wrapT", std::get<1>(samplerKey)}};
        if (nearest) json["magFilter"] = kNearest;  // the reader's TextureFilter::Closest
        samplers_.push_back(json);
    }
    auto [texture, newTexture] =
        textureOf_.try_emplace({image, sampler->second}, textures_.size());
    if (newTexture)
        textures_.push_back({{"source", image}, {"sampler", sampler->second}});
    Json info = {{"index", texture->second}};
    if (binding.uvSet != 0) info["texCoord"] = binding.uvSet;
    if (binding.uvTransform != Mat3(1.0f)) {
        std::optional<UvTransform> transform = gltfTransform(binding.uvTransform);
        if (transform) {
            Json extension = {{"offset", {transform->offset.x, transform->offset.y}},
                              {"scale", {transform->scale.x, transform->scale.y}}};
            if (transform->rotation != 0.0f) extension["rotation"] = transform->rotation;
            info["extensions"] = {{"KHR_texture_transform", extension}};
            transformed_ = true;
        } else {
            problems.push_back(
                "its UV transform shears, which KHR_texture_transform cannot");
        }
    }
    return info;
}

Json GltfTextureWriter::illumBinding(const TextureBinding& binding) {
    Json transform = Json::array();
    for (int column = 0; column < 3; ++column)
        for (int row = 0; row < 3; ++row)
            transform.push_back(binding.uvTransform[column][row]);
    Json json = {{"image", imageIndex(binding.image)},
                 {"colorSpace",
                  nameIn(kColorSpaceNames, scene_.textures[binding.image].colorSpace)},
                 {"uvSet", binding.uvSet},
                 {"uvTransform", transform},
                 {"wrapS", nameIn(kWrapNames, binding.wrapS)},
                 {"wrapT", nameIn(kWrapNames, binding.wrapT)},
                 {"factor", array(binding.factor)},
                 {"channel", binding.channel}};
    if (binding.filter) json["filter"] = name(*binding.filter);
    return json;
}

void GltfTextureWriter::addMaterial(const Material& m, Json& material, Json& illum,
                                    std::vector<std::string>& warnings) {
    if (!m.textured()) return;
    const MaterialTextures& t = scene_.materialTextures.at(m.textures);
    // Each binding that no glTF slot carries, and each slot that says it only in part.
    std::vector<std::pair<std::string, std::string>> left;  // (map, why)
    auto slot = [&](const TextureBinding& binding, const char* map,
                    TextureColorSpace space) {
        std::vector<std::string> problems;
        Json info = textureInfo(binding, problems);
        if (scene_.textures[binding.image].colorSpace != space)
            problems.push_back(std::string("glTF reads this slot as ") +
                               (space == kSrgb ? "sRGB" : "linear"));
        for (const std::string& problem : problems) left.emplace_back(map, problem);
        return info;
    };
    Json& pbr = material["pbrMetallicRoughness"];
    Json extensions = material.value("extensions", Json::object());
    // Base colour: glTF's own, else the chapter's k_d (an MTL map_Kd), as the reader
    // takes a glTF base colour with metallic 0 for k_d = base.
    const std::optional<TextureBinding>& base = t.baseColor ? t.baseColor : t.diffuse;
    if (base) {
        pbr["baseColorTexture"] =
            slot(*base, t.baseColor ? "base colour" : "diffuse", kSrgb);
        pbr["baseColorFactor"] = {base->factor.r, base->factor.g, base->factor.b, 1.0f};
    }
    if (t.baseColor && t.diffuse)
        left.emplace_back("diffuse", "the base colour texture takes glTF's only slot");
    // Coverage: glTF's alpha is the base colour texture's A times the factor's.
    if (t.coverage) {
        if (base && sameLookup(*t.coverage, *base) && t.coverage->channel == 3) {
            pbr["baseColorFactor"][3] = t.coverage->factor.r;
            material["alphaMode"] = t.blend ? "BLEND" : "MASK";
            if (!t.blend) material["alphaCutoff"] = t.alphaCutoff;
        } else {
            left.emplace_back("coverage",
                              "glTF's alpha is only the base colour texture's alpha "
                              "channel");
        }
    }
    if (t.metallicRoughness) {
        pbr["metallicRoughnessTexture"] =
            slot(*t.metallicRoughness, "metallic-roughness", kLinear);
        pbr["roughnessFactor"] = t.metallicRoughness->factor.g;
        pbr["metallicFactor"] = t.metallicRoughness->factor.b;
    }
    if (t.normal) {
        material["normalTexture"] = slot(*t.normal, "normal", kLinear);
        material["normalTexture"]["scale"] = t.normalScale;
    }
    if (t.emission) {
        material["emissiveTexture"] = slot(*t.emission, "emission", kSrgb);
        const Color factor = t.emission->factor;
        const float strength = std::max({factor.r, factor.g, factor.b, 1.0f});
        material["emissiveFactor"] = array(factor / strength);
        extensions.erase("KHR_materials_emissive_strength");
        if (strength > 1.0f)
            extensions["KHR_materials_emissive_strength"] = {
                {"emissiveStrength", strength}};
    }
    if (t.occlusion) {
        material["occlusionTexture"] = slot(*t.occlusion, "occlusion", kLinear);
        material["occlusionTexture"]["strength"] = t.occlusionStrength;
        if (t.occlusion->channel != 0 || t.occlusion->factor != Color(1.0f))
            left.emplace_back("occlusion", "glTF's occlusion is the R channel, unscaled");
    }
    if (t.transparency) {
        Json& transmission = extensions["KHR_materials_transmission"];
        transmission["transmissionTexture"] =
            slot(*t.transparency, "transparency (K_t)", kLinear);
        transmission["transmissionFactor"] = t.transparency->factor.r;
        if (t.transparency->channel != 0)
            left.emplace_back("transparency (K_t)",
                              "glTF's transmission is the R channel");
    }
    for (const auto& [binding, map] : {std::pair{&t.ambient, "ambient (k_a, MTL map_Ka)"},
                                       {&t.specular, "specular (k_s, MTL map_Ks)"},
                                       {&t.shininess, "shininess (n_s, MTL map_Ns)"},
                                       {&t.bump, "bump (height map)"}}) {
        if (*binding) {
            imageIndex((*binding)->image);
            left.emplace_back(map, "glTF has no slot for it");
        }
    }
    if (!extensions.empty()) material["extensions"] = extensions;
    // Every binding, exactly, for illum's reader.
    Json all = Json::object();
    for (const TextureSlot& s : kTextureSlots) {
        if (const std::optional<TextureBinding>& binding = t.*s.binding)
            all[std::string(s.name)] = illumBinding(*binding);
    }
    all["occlusionStrength"] = t.occlusionStrength;
    all["baseColorFactor"] = array(t.baseColorFactor);
    all["metallicFactor"] = t.metallicFactor;
    all["roughnessFactor"] = t.roughnessFactor;
    all["ior"] = t.ior;
    all["specularWeight"] = t.specularWeight;
    all["specularColor"] = array(t.specularColor);
    all["alphaCutoff"] = t.alphaCutoff;
    all["blend"] = t.blend;
    all["normalScale"] = t.normalScale;
    all["bumpMultiplier"] = t.bumpMultiplier;
    illum["textures"] = all;
    for (const auto& [map, why] : left) {
        warnings.push_back("material '" + m.name + "': " + map + " map: " + why +
                           "; kept exactly in extras.illum, which only illum reads");
    }
}

}  // namespace illum::detail
