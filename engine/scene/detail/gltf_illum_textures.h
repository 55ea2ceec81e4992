#pragma once
// Private to engine/scene/: a material's MaterialTextures as `illum export` writes them
// into its glTF material's extras.illum.textures and the glTF reader reads them back
// (docs/scene-format.md, glTF): every binding by its MaterialTextures member's name, its
// image an index into the file's images, and the model's constants, so that import
// gives back the very bindings exported, those glTF has no slot for included.

#include <array>
#include <optional>
#include <string_view>
#include <utility>

#include "engine/scene/texture.h"

namespace illum::detail {

struct TextureSlot {
    std::string_view name;  // the MaterialTextures member's
    std::optional<TextureBinding> MaterialTextures::*binding;
};

inline constexpr std::array<TextureSlot, 12> kTextureSlots{{
    {"ambient", &MaterialTextures::ambient},
    {"diffuse", &MaterialTextures::diffuse},
    {"specular", &MaterialTextures::specular},
    {"shininess", &MaterialTextures::shininess},
    {"emission", &MaterialTextures::emission},
    {"transparency", &MaterialTextures::transparency},
    {"occlusion", &MaterialTextures::occlusion},
    {"baseColor", &MaterialTextures::baseColor},
    {"metallicRoughness", &MaterialTextures::metallicRoughness},
    {"coverage", &MaterialTextures::coverage},
    {"normal", &MaterialTextures::normal},
    {"bump", &MaterialTextures::bump},
}};

inline constexpr std::array<std::pair<std::string_view, TextureWrap>, 4> kWrapNames{{
    {"repeat", TextureWrap::Repeat},
    {"clamp", TextureWrap::Clamp},
    {"mirror", TextureWrap::Mirror},
    {"black", TextureWrap::Black},
}};

inline constexpr std::array<std::pair<std::string_view, TextureColorSpace>, 2>
    kColorSpaceNames{
        {{"srgb", TextureColorSpace::Srgb}, {"linear", TextureColorSpace::Linear}}};

template <typename Enum, size_t N>
std::string_view nameIn(const std::array<std::pair<std::string_view, Enum>, N>& names,
                        Enum value) {
    for (const auto& [name, named] : names)
        if (named == value) return name;
    return names[0].first;
}

}  // namespace illum::detail
