#pragma once
// Private to engine/scene/: what the readers of textures (MTL maps, glTF textures, the
// JSON scene's {"texture": ...}) share: the scene's images without repeats, and a
// material's bindings attached to it.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/math/types.h"
#include "engine/scene/detail/json_value.h"
#include "engine/scene/material.h"
#include "engine/scene/scene_files.h"
#include "engine/scene/texture.h"

namespace illum::detail {

// The index in `images` of `image`: one already there with the same path and colour
// space (two terms reading one file share it), else `image` appended.
uint32_t addTextureImage(std::vector<TextureImage>& images, TextureImage image);

// Every binding slot of `textures`, set or not.
std::vector<std::optional<TextureBinding>*> bindingsOf(MaterialTextures& textures);

// Appends `textures` to `all` and points `material` at it; nothing when it is empty.
void attachTextures(Material& material, MaterialTextures textures,
                    std::vector<MaterialTextures>& all);

// (s, t, 1) = M (u, v, 1): s = scale.x u + offset.x, t = scale.y v + offset.y.
Mat3 uvScaleOffset(Vec2 scale, Vec2 offset);

// Where the scene file's textured materials go: image paths are relative to `directory`
// and checked (and kept, for MPI) through `files`; images into `images`
// (Scene::textures), bindings into `materialTextures` (Scene::materialTextures).
struct TextureSink {
    std::filesystem::path directory;
    const SceneFiles& files;
    std::vector<TextureImage>& images;
    std::vector<MaterialTextures>& materialTextures;
};

// A material term written as {"texture": "file", "scale": [su, sv], "offset": [ou, ov],
// "wrap": "repeat"|"clamp"|"mirror"|"black", "colorSpace": "srgb"|"linear", "factor":
// ...} (docs/scene-format.md, Textures): its binding, its image added to sink.images once
// the file is found. `factor` is read by `readFactor` (a colour or a number, as the term
// is; 1 when absent) and is also the material's constant for the term.
template <typename ReadFactor>
TextureBinding readTextureTerm(const Value& value, TextureColorSpace colorSpace,
                               ReadFactor readFactor, TextureSink& sink);
// The parts of readTextureTerm that do not depend on the term's type.
TextureBinding readTextureObject(const ObjectReader& object, const Value& value,
                                 TextureColorSpace colorSpace, TextureSink& sink);

// The material keys that are only ever an image, never a constant (docs/scene-format.md,
// Textures): "normalMap" with "normalScale", "bumpMap" with "bumpMultiplier" and
// "coverageMap" (which may name its "channel") with "alphaCutoff", onto `textures`. Each
// map is the texture object without a factor, linear unless told; each strength is
// refused without its map. `object` is the material's, allowing withSurfaceMapKeys.
void readSurfaceMaps(const ObjectReader& object, TextureSink* sink,
                     MaterialTextures& textures);
// `keys` and readSurfaceMaps' keys.
std::vector<std::string_view> withSurfaceMapKeys(std::vector<std::string_view> keys);

template <typename ReadFactor>
TextureBinding readTextureTerm(const Value& value, TextureColorSpace colorSpace,
                               ReadFactor readFactor, TextureSink& sink) {
    ObjectReader object(value,
                        {"texture", "scale", "offset", "wrap", "colorSpace", "factor"});
    TextureBinding binding = readTextureObject(object, value, colorSpace, sink);
    if (auto v = object.find("factor")) binding.factor = Color(readFactor(*v));
    return binding;
}

}  // namespace illum::detail
