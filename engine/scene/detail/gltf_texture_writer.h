#pragma once
// Private to engine/scene/: the textures of `illum export` (gltf_export_textures.cpp).
// A material's bindings go into the glTF slots that can say them (baseColorTexture,
// metallicRoughnessTexture, normalTexture, emissiveTexture, occlusionTexture,
// KHR_materials_transmission's texture, alpha MASK/BLEND, samplers, texCoord,
// KHR_texture_transform), for every glTF reader, and all of them into
// extras.illum.textures (detail/gltf_illum_textures.h), for illum's; what has no slot is
// a warning naming the material and the map. Each image's file bytes are copied as they
// are (no decoding), read through SceneFiles as the renderer reads them.

#include <cstddef>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "engine/scene/gltf_export.h"
#include "engine/scene/scene.h"
#include "engine/scene/scene_files.h"

namespace illum::detail {

// RFC 4648's base64 of `bytes`, for data URIs.
std::string base64(const std::string& bytes);

class GltfTextureWriter {
  public:
    using Json = nlohmann::ordered_json;
    // Appends an image's bytes as a buffer view of the binary chunk; returns its index.
    using AddView = std::function<size_t(const std::string& bytes)>;

    GltfTextureWriter(const Scene& scene, const SceneFiles& files,
                      GltfContainer container, AddView addView)
        : scene_(scene), files_(files), container_(container), addView_(addView) {}

    // Material `m`'s textures into `material` (its glTF object, factors as
    // gltfMaterial wrote them) and `illum` (its extras.illum); what the glTF slots leave
    // out into `warnings`.
    void addMaterial(const Material& m, Json& material, Json& illum,
                     std::vector<std::string>& warnings);

    bool empty() const { return images_.empty(); }
    bool transformed() const { return transformed_; }  // KHR_texture_transform is used
    const Json& images() const { return images_; }
    const Json& samplers() const { return samplers_; }
    const Json& textures() const { return textures_; }

  private:
    size_t imageIndex(uint32_t sceneImage);
    // A glTF textureInfo for `binding`: its texture (image and sampler), texCoord and
    // KHR_texture_transform. `problems` gets what it cannot say.
    Json textureInfo(const TextureBinding& binding, std::vector<std::string>& problems);
    Json illumBinding(const TextureBinding& binding);

    const Scene& scene_;
    const SceneFiles& files_;
    GltfContainer container_;
    AddView addView_;
    std::map<std::string, size_t> imageOfPath_;  // a source file's bytes once
    std::map<std::tuple<int, int, int>, size_t> samplerOf_;
    std::map<std::pair<size_t, size_t>, size_t> textureOf_;  // (image, sampler)
    std::vector<std::string> imageProblems_;                 // per glTF image
    Json images_ = Json::array(), samplers_ = Json::array(), textures_ = Json::array();
    bool transformed_ = false;
};

}  // namespace illum::detail
