// glTF textures onto a material's bindings (engine/scene/texture.h): its images, in
// files, in a .glb's buffer views or as data URIs; samplers' wraps; KHR_texture_transform
// (docs/scene-format.md, Textures).

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "engine/scene/detail/gltf_illum_textures.h"
#include "engine/scene/detail/gltf_reader.h"
#include "engine/scene/detail/text.h"
#include "engine/scene/detail/texture_images.h"
#include "engine/scene/settings.h"

namespace illum::detail {
namespace {

TextureRef refOf(const tinygltf::TextureInfo& info) {
    return {info.index, info.texCoord, &info.extensions, {}};
}
TextureRef refOf(const tinygltf::NormalTextureInfo& info) {
    return {info.index, info.texCoord, &info.extensions, {}};
}
TextureRef refOf(const tinygltf::OcclusionTextureInfo& info) {
    return {info.index, info.texCoord, &info.extensions, {}};
}

// A finite number of an object, or `fallback`.
double numberOr(const tinygltf::Value& object, const char* key, double fallback) {
    if (!object.IsObject() || !object.Has(key)) return fallback;
    const tinygltf::Value& value = object.Get(key);
    double x = value.IsNumber() ? value.GetNumberAsDouble() : fallback;
    return std::isfinite(x) ? x : fallback;
}

// An index as written, or -1 when it is none (not an integer in int's range).
int indexOr(const tinygltf::Value& object, const char* key, int fallback) {
    double x = numberOr(object, key, double(fallback));
    return x >= -1.0 && x <= 1e9 && x == std::floor(x) ? int(x) : -1;
}

// A textureInfo inside an extension (KHR_materials_transmission's
// transmissionTexture), or none.
TextureRef extensionRef(const tinygltf::ExtensionMap& extensions, const char* extension,
                        const char* key) {
    TextureRef ref;
    auto found = extensions.find(extension);
    if (found == extensions.end() || !found->second.Has(key)) return ref;
    const tinygltf::Value& info = found->second.Get(key);
    ref.index = indexOr(info, "index", -1);
    ref.texCoord = indexOr(info, "texCoord", 0);
    if (info.Has("extensions") && info.Get("extensions").IsObject()) {
        const tinygltf::Value& nested = info.Get("extensions");
        for (const std::string& name : nested.Keys())
            ref.ownExtensions[name] = nested.Get(name);
    }
    return ref;
}

double extensionNumberOf(const tinygltf::ExtensionMap& extensions, const char* extension,
                         const char* key, double fallback) {
    auto found = extensions.find(extension);
    return found == extensions.end() ? fallback : numberOr(found->second, key, fallback);
}

// A uri's %XX escapes decoded (glTF's uris are URI references: "my%20wood.png").
std::string percentDecoded(const std::string& uri) {
    std::string text;
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() &&
            std::isxdigit((unsigned char)uri[i + 1]) &&
            std::isxdigit((unsigned char)uri[i + 2])) {
            text += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            text += uri[i];
        }
    }
    return text;
}

TextureWrap wrapOf(int mode) {
    switch (mode) {
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
            return TextureWrap::Clamp;
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
            return TextureWrap::Mirror;
        default:
            return TextureWrap::Repeat;
    }
}

// KHR_texture_transform's T R S, in glTF's (u, v) with v down the image, turned into the
// stored coordinates' (v = 1 - v_glTF, t up the image): F K F with F (u, v) = (u, 1 - v).
Mat3 textureTransform(const tinygltf::Value& transform) {
    auto pair = [&](const char* key, Vec2 fallback) {
        if (!transform.Has(key)) return fallback;
        const tinygltf::Value& v = transform.Get(key);
        if (!v.IsArray() || v.ArrayLen() < 2 || !v.Get(0).IsNumber() ||
            !v.Get(1).IsNumber())
            return fallback;
        Vec2 pair(float(v.Get(0).GetNumberAsDouble()),
                  float(v.Get(1).GetNumberAsDouble()));
        return std::isfinite(pair.x) && std::isfinite(pair.y) ? pair : fallback;
    };
    Vec2 offset = pair("offset", Vec2(0.0f)), scale = pair("scale", Vec2(1.0f));
    float rotation = float(numberOr(transform, "rotation", 0.0));
    float c = std::cos(rotation), s = std::sin(rotation);
    // Column-major: u' = c u + s v, v' = -s u + c v (the extension's matrix).
    Mat3 rotate(c, -s, 0.0f, s, c, 0.0f, 0.0f, 0.0f, 1.0f);
    Mat3 k =
        uvScaleOffset(Vec2(1.0f), offset) * rotate * uvScaleOffset(scale, Vec2(0.0f));
    Mat3 flip = uvScaleOffset(Vec2(1.0f, -1.0f), Vec2(0.0f, 1.0f));
    return flip * k * flip;
}

// One of `names` by name; `what` names the list in the message.
template <typename Enum, size_t N>
Enum readNameIn(const Value& value, const char* what,
                const std::array<std::pair<std::string_view, Enum>, N>& names) {
    std::string text = readString(value);
    std::vector<std::string_view> all;
    for (const auto& [name, named] : names) {
        if (name == text) return named;
        all.push_back(name);
    }
    value.fail("unknown " + std::string(what) + " '" + text +
               "'; expected one of: " + joinNames(all));
}

}  // namespace

MaterialTextures GltfReader::illumTextures(const Json& json, const std::string& key,
                                           Scene& scene) {
    Value value(json, key, path_);
    std::vector<std::string_view> keys = {"occlusionStrength",
                                          "baseColorFactor",
                                          "metallicFactor",
                                          "roughnessFactor",
                                          "ior",
                                          "specularWeight",
                                          "specularColor",
                                          "alphaCutoff",
                                          "blend",
                                          "normalScale",
                                          "bumpMultiplier"};
    for (const TextureSlot& slot : kTextureSlots) keys.push_back(slot.name);
    ObjectReader object(value, keys);
    MaterialTextures textures;
    for (const TextureSlot& slot : kTextureSlots) {
        std::optional<Value> v = object.find(std::string(slot.name));
        if (!v) continue;
        ObjectReader binding(*v, {"image", "colorSpace", "uvSet", "uvTransform", "wrapS",
                                  "wrapT", "factor", "channel", "filter"});
        TextureBinding read;
        Value image = binding.require("image");
        const int images = int(model_.images.size());
        if (images == 0) image.fail("expected an index into images, but there are none");
        const TextureColorSpace colorSpace =
            readNameIn(binding.require("colorSpace"), "colour space", kColorSpaceNames);
        read.image =
            imageId(readInteger(image, 0, images - 1), colorSpace, v->path(), scene);
        if (auto u = binding.find("uvSet")) read.uvSet = uint32_t(readInteger(*u, 0, 15));
        if (auto u = binding.find("uvTransform")) {
            if (!isNumberArray(u->json(), 9, kAnyFinite))
                u->fail("expected 9 finite numbers (a 3x3 matrix, column by column)");
            for (int i = 0; i < 9; ++i)
                read.uvTransform[i / 3][i % 3] = u->json()[size_t(i)].get<float>();
        }
        if (auto u = binding.find("wrapS"))
            read.wrapS = readNameIn(*u, "wrap mode", kWrapNames);
        if (auto u = binding.find("wrapT"))
            read.wrapT = readNameIn(*u, "wrap mode", kWrapNames);
        if (auto u = binding.find("factor")) read.factor = readColor(*u);
        if (auto u = binding.find("channel")) read.channel = readInteger(*u, 0, 3);
        if (auto u = binding.find("filter")) read.filter = readNamed<TextureFilter>(*u);
        textures.*slot.binding = read;
    }
    if (auto v = object.find("occlusionStrength"))
        textures.occlusionStrength = readNumber(*v, kUnit);
    if (auto v = object.find("baseColorFactor")) textures.baseColorFactor = readColor(*v);
    if (auto v = object.find("metallicFactor"))
        textures.metallicFactor = readNumber(*v, kUnit);
    if (auto v = object.find("roughnessFactor"))
        textures.roughnessFactor = readNumber(*v, kUnit);
    if (auto v = object.find("ior")) textures.ior = readNumber(*v, kPositive);
    if (auto v = object.find("specularWeight"))
        textures.specularWeight = readNumber(*v, kUnit);
    if (auto v = object.find("specularColor")) textures.specularColor = readColor(*v);
    if (auto v = object.find("alphaCutoff")) textures.alphaCutoff = readNumber(*v, kUnit);
    if (auto v = object.find("blend")) textures.blend = readBool(*v);
    if (auto v = object.find("normalScale")) textures.normalScale = readNumber(*v);
    if (auto v = object.find("bumpMultiplier")) textures.bumpMultiplier = readNumber(*v);
    return textures;
}

// Data URIs, decoded by tinygltf, are kept by image index; buffer-view images are read
// from their buffer once it is checked.
bool GltfReader::keepImage(tinygltf::Image* image, const int imageIndex, std::string*,
                           std::string*, int, int, const unsigned char* bytes, int size,
                           void* reader) {
    if (image->bufferView >= 0 || size <= 0) return true;
    static_cast<GltfReader*>(reader)->dataUriImages_[imageIndex] =
        std::make_shared<const std::vector<uint8_t>>(bytes, bytes + size);
    return true;
}

uint32_t GltfReader::imageId(int i, TextureColorSpace colorSpace, const std::string& key,
                             Scene& scene) {
    if (i < 0 || size_t(i) >= model_.images.size()) {
        fail(key + ".source", "expected an index into images (" +
                                  std::to_string(model_.images.size()) +
                                  " of them), got " + std::to_string(i));
    }
    const tinygltf::Image& image = model_.images[size_t(i)];
    const std::string imageKey = index("images", size_t(i));
    TextureImage texture;
    texture.where = fileName_ + ": " + imageKey;
    texture.colorSpace = colorSpace;
    if (image.bufferView >= 0) {
        const tinygltf::BufferView& view = model_.bufferViews[size_t(image.bufferView)];
        const std::vector<unsigned char>& data = model_.buffers[size_t(view.buffer)].data;
        if (view.byteOffset > data.size() ||
            view.byteLength > data.size() - view.byteOffset)
            fail(imageKey + ".bufferView", "the image does not fit in its buffer");
        const unsigned char* start = data.data() + view.byteOffset;
        texture.bytes =
            std::make_shared<const std::vector<uint8_t>>(start, start + view.byteLength);
        texture.path = path_ + "#" + imageKey;
    } else if (auto found = dataUriImages_.find(i); found != dataUriImages_.end()) {
        texture.bytes = found->second;
        texture.path = path_ + "#" + imageKey;
    } else {
        if (image.uri.empty()) fail(imageKey, "an image needs a uri or a bufferView");
        std::string uri = percentDecoded(image.uri);
        fs::path path = fs::path(uri).is_absolute() ? fs::path(uri)
                                                    : fs::path(path_).parent_path() / uri;
        texture.path = path.string();
        if (std::string problem = files_.keep(texture.path); !problem.empty())
            fail(imageKey + ".uri",
                 "cannot open texture file '" + texture.path + "': " + problem);
    }
    return addTextureImage(scene.textures, std::move(texture));
}

std::optional<TextureBinding> GltfReader::textureBinding(const TextureRef& ref,
                                                         const std::string& key,
                                                         TextureColorSpace colorSpace,
                                                         Color factor, Scene& scene) {
    if (ref.index < 0) return std::nullopt;
    if (size_t(ref.index) >= model_.textures.size()) {
        fail(key + ".index", "expected an index into textures (" +
                                 std::to_string(model_.textures.size()) +
                                 " of them), got " + std::to_string(ref.index));
    }
    const tinygltf::Texture& texture = model_.textures[size_t(ref.index)];
    const std::string textureKey = index("textures", size_t(ref.index));
    TextureBinding binding;
    binding.image = imageId(texture.source, colorSpace, textureKey, scene);
    binding.factor = factor;
    int texCoord = ref.texCoord;
    const tinygltf::ExtensionMap& extensions = ref.extensionsOf();
    if (auto found = extensions.find("KHR_texture_transform");
        found != extensions.end()) {
        binding.uvTransform = textureTransform(found->second);
        texCoord = indexOr(found->second, "texCoord", texCoord);
    }
    if (texCoord < 0 || texCoord > 15)
        fail(key + ".texCoord",
             "expected a TEXCOORD set 0..15, got " + std::to_string(texCoord));
    binding.uvSet = uint32_t(texCoord);
    if (texture.sampler >= 0) {
        if (size_t(texture.sampler) >= model_.samplers.size()) {
            fail(textureKey + ".sampler", "expected an index into samplers (" +
                                              std::to_string(model_.samplers.size()) +
                                              " of them), got " +
                                              std::to_string(texture.sampler));
        }
        const tinygltf::Sampler& sampler = model_.samplers[size_t(texture.sampler)];
        binding.wrapS = wrapOf(sampler.wrapS);
        binding.wrapT = wrapOf(sampler.wrapT);
        // A NEAREST magFilter asks for the texels' own squares (pixel art, masks, ID
        // maps): closest, as Blender's importer makes it "Closest". Its minFilter, and a
        // LINEAR magFilter, leave the render's filter (render.textureFilter) to decide.
        if (sampler.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST)
            binding.filter = TextureFilter::Closest;
    }
    return binding;
}

MaterialTextures GltfReader::mapTextures(size_t m, const Material& material,
                                         Scene& scene) {
    const tinygltf::Material& source = model_.materials[m];
    const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
    const std::string key = index("materials", m);
    const auto srgb = TextureColorSpace::Srgb, linear = TextureColorSpace::Linear;
    // Factors as the material's mapping reads them: clamped to [0, 1], 0 if not finite.
    auto unit = [](double x) {
        return std::isfinite(x) ? float(std::clamp(x, 0.0, 1.0)) : 0.0f;
    };
    MaterialTextures textures;
    const std::string pbrKey = key + ".pbrMetallicRoughness";
    Color base(1.0f);
    for (int c = 0; c < 3 && pbr.baseColorFactor.size() >= 3; ++c)
        base[c] = unit(pbr.baseColorFactor[size_t(c)]);
    textures.baseColor = textureBinding(refOf(pbr.baseColorTexture),
                                        pbrKey + ".baseColorTexture", srgb, base, scene);
    // factor * texel: G the roughness, B the metallic, as glTF's factors scale them.
    textures.metallicRoughness = textureBinding(
        refOf(pbr.metallicRoughnessTexture), pbrKey + ".metallicRoughnessTexture", linear,
        Color(1.0f, unit(pbr.roughnessFactor), unit(pbr.metallicFactor)), scene);
    textures.normal = textureBinding(refOf(source.normalTexture), key + ".normalTexture",
                                     linear, Color(1.0f), scene);
    if (std::isfinite(source.normalTexture.scale))
        textures.normalScale = float(source.normalTexture.scale);
    textures.emission =
        textureBinding(refOf(source.emissiveTexture), key + ".emissiveTexture", srgb,
                       material.emission, scene);
    // Occlusion (R) onto the ambient term: k_a (1 + strength (R - 1)).
    textures.occlusion =
        textureBinding(refOf(source.occlusionTexture), key + ".occlusionTexture", linear,
                       Color(1.0f), scene);
    if (textures.occlusion) {
        const double strength = source.occlusionTexture.strength;
        if (!(std::isfinite(strength) && strength >= 0.0 && strength <= 1.0)) {
            std::ostringstream text;
            text << "expected a number in [0, 1], got " << strength;
            fail(key + ".occlusionTexture.strength", text.str());
        }
        textures.occlusionStrength = float(strength);
    }
    const char* transmission = "KHR_materials_transmission";
    textures.transparency = textureBinding(
        extensionRef(source.extensions, transmission, "transmissionTexture"),
        key + ".extensions." + transmission + ".transmissionTexture", linear,
        Color(unit(extensionNumberOf(source.extensions, transmission,
                                     "transmissionFactor", 0.0))),
        scene);
    // The model's constants (texture.h): a bound texture's factor is its binding's, so
    // metallic is the material's factor only where no texture gives it; the dielectric
    // specular is the material's own, as its untextured constants have it.
    textures.metallicFactor =
        textures.metallicRoughness ? 1.0f : unit(pbr.metallicFactor);
    const Specular specular = specularOf(source);
    textures.ior = specular.ior;
    textures.specularWeight = specular.weight;
    textures.specularColor = specular.color;
    // Alpha: the base colour texture's A times the factor's; MASK cuts below the cutoff,
    // BLEND reads it as opacity.
    if (textures.baseColor &&
        (source.alphaMode == "MASK" || source.alphaMode == "BLEND")) {
        textures.coverage = textures.baseColor;
        textures.coverage->channel = 3;
        textures.coverage->factor =
            Color(pbr.baseColorFactor.size() == 4 ? unit(pbr.baseColorFactor[3]) : 1.0f);
        textures.alphaCutoff = unit(source.alphaCutoff);
        textures.blend = source.alphaMode == "BLEND";
    }
    return textures;
}

}  // namespace illum::detail
