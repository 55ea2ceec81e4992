#include "engine/scene/detail/texture_images.h"

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/core/error.h"
#include "engine/scene/detail/text.h"

namespace illum::detail {
namespace {

Vec2 readPair(const Value& value) {
    if (!isNumberArray(value.json(), 2, kAnyFinite)) {
        value.fail("expected [u, v] of two finite numbers, got " +
                   shortText(value.json()));
    }
    return {value.json()[0].get<float>(), value.json()[1].get<float>()};
}

// One of readSurfaceMaps' maps: the texture object, its strength left to `strength`'s
// own key (a "factor" here is refused, saying so), and for a coverage its channel.
TextureBinding readMap(const Value& value, const std::string& strength, bool withChannel,
                       TextureSink& sink) {
    if (!value.json().is_object())
        failType(value, "an image, {\"texture\": \"file\", ...}");
    if (value.json().contains("factor")) {
        value.member("factor").fail("not read for this map; the material's " + strength +
                                    " sets its strength");
    }
    std::vector<std::string_view> keys{"texture", "scale", "offset", "wrap",
                                       "colorSpace"};
    if (withChannel) keys.push_back("channel");
    ObjectReader object(value, keys);
    TextureBinding binding =
        readTextureObject(object, value, TextureColorSpace::Linear, sink);
    if (auto v = object.find("channel")) binding.channel = readInteger(*v, 0, 3);
    return binding;
}

}  // namespace

void readSurfaceMaps(const ObjectReader& object, TextureSink* sink,
                     MaterialTextures& textures) {
    struct SurfaceMap {
        const char *key, *strengthKey;
        std::optional<TextureBinding>& binding;
        float& strength;
        Interval interval;
        bool withChannel;
    };
    // normalScale as glTF's scale and bumpMultiplier as MTL's -bm, either sign (a
    // negative one turns the relief over); alphaCutoff as glTF's, in [0, 1].
    for (const SurfaceMap& map :
         {SurfaceMap{"normalMap", "normalScale", textures.normal, textures.normalScale,
                     kAnyFinite, false},
          SurfaceMap{"bumpMap", "bumpMultiplier", textures.bump, textures.bumpMultiplier,
                     kAnyFinite, false},
          SurfaceMap{"coverageMap", "alphaCutoff", textures.coverage,
                     textures.alphaCutoff, kUnit, true}}) {
        std::optional<Value> image = object.find(map.key);
        if (image) {
            if (!sink) image->fail("textures are read in a scene file's materials only");
            map.binding = readMap(*image, map.strengthKey, map.withChannel, *sink);
        }
        if (std::optional<Value> strength = object.find(map.strengthKey)) {
            if (!image) strength->fail(std::string("given without a ") + map.key);
            map.strength = readNumber(*strength, map.interval);
        }
    }
}

std::vector<std::string_view> withSurfaceMapKeys(std::vector<std::string_view> keys) {
    keys.insert(keys.end(), {"normalMap", "normalScale", "bumpMap", "bumpMultiplier",
                             "coverageMap", "alphaCutoff"});
    return keys;
}

TextureBinding readTextureObject(const ObjectReader& object, const Value& value,
                                 TextureColorSpace colorSpace, TextureSink& sink) {
    Value file = object.require("texture");
    std::string name = readString(file);
    if (name.empty()) file.fail("expected the path of an image file, got \"\"");
    fs::path path = fs::path(name).is_absolute() ? fs::path(name) : sink.directory / name;
    if (std::string problem = sink.files.keep(path.string()); !problem.empty())
        file.fail("cannot open texture file '" + path.string() + "': " + problem);
    if (auto v = object.find("colorSpace")) {
        colorSpace =
            readChoice(*v, "colour space",
                       {std::pair{std::string_view("srgb"), TextureColorSpace::Srgb},
                        {"linear", TextureColorSpace::Linear}});
    }
    TextureBinding binding;
    binding.image = addTextureImage(
        sink.images, {path.string(), value.file() + ": " + value.path(), colorSpace, {}});
    Vec2 scale(1.0f), offset(0.0f);
    if (auto v = object.find("scale")) scale = readPair(*v);
    if (auto v = object.find("offset")) offset = readPair(*v);
    binding.uvTransform = uvScaleOffset(scale, offset);
    if (auto v = object.find("wrap")) {
        binding.wrapS = binding.wrapT =
            readChoice(*v, "wrap mode",
                       {std::pair{std::string_view("repeat"), TextureWrap::Repeat},
                        {"clamp", TextureWrap::Clamp},
                        {"mirror", TextureWrap::Mirror},
                        {"black", TextureWrap::Black}});
    }
    return binding;
}

uint32_t addTextureImage(std::vector<TextureImage>& images, TextureImage image) {
    for (size_t i = 0; i < images.size(); ++i) {
        if (images[i].path == image.path && images[i].colorSpace == image.colorSpace)
            return uint32_t(i);
    }
    images.push_back(std::move(image));
    return uint32_t(images.size() - 1);
}

std::vector<std::optional<TextureBinding>*> bindingsOf(MaterialTextures& t) {
    return {&t.ambient,           &t.diffuse,      &t.specular,  &t.shininess,
            &t.emission,          &t.transparency, &t.occlusion, &t.baseColor,
            &t.metallicRoughness, &t.coverage,     &t.normal,    &t.bump};
}

void attachTextures(Material& material, MaterialTextures textures,
                    std::vector<MaterialTextures>& all) {
    if (textures.empty()) return;
    material.textures = uint32_t(all.size());
    all.push_back(std::move(textures));
}

Mat3 uvScaleOffset(Vec2 scale, Vec2 offset) {
    Mat3 m(1.0f);
    m[0][0] = scale.x;
    m[1][1] = scale.y;
    m[2] = Vec3(offset, 1.0f);
    return m;
}

}  // namespace illum::detail
