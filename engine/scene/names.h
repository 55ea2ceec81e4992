#pragma once
// The names of the enumerations as scene files and the command line spell them.

#include <optional>
#include <string_view>

#include "engine/scene/scene.h"

namespace illum {

inline std::string_view name(ShadingMode mode) {
    switch (mode) {
        case ShadingMode::Flat: return "flat";
        case ShadingMode::Gouraud: return "gouraud";
        case ShadingMode::FastPhong: return "fast-phong";
        case ShadingMode::Phong: return "phong";
    }
    return "phong";
}

inline std::string_view name(SpecularForm form) {
    return form == SpecularForm::Halfway ? "halfway" : "phong";
}

inline std::string_view name(TransparencyModel model) {
    return model == TransparencyModel::Blend ? "blend" : "refract";
}

inline std::string_view name(BvhLayout layout) {
    return layout == BvhLayout::Compact ? "compact" : "fast";
}

inline std::optional<ShadingMode> parseShadingMode(std::string_view text) {
    if (text == "flat") return ShadingMode::Flat;
    if (text == "gouraud") return ShadingMode::Gouraud;
    if (text == "fast-phong") return ShadingMode::FastPhong;
    if (text == "phong") return ShadingMode::Phong;
    return std::nullopt;
}

inline std::optional<SpecularForm> parseSpecularForm(std::string_view text) {
    if (text == "phong") return SpecularForm::Phong;
    if (text == "halfway") return SpecularForm::Halfway;
    return std::nullopt;
}

inline std::optional<TransparencyModel> parseTransparencyModel(std::string_view text) {
    if (text == "refract") return TransparencyModel::Refract;
    if (text == "blend") return TransparencyModel::Blend;
    return std::nullopt;
}

inline std::optional<BvhLayout> parseBvhLayout(std::string_view text) {
    if (text == "fast") return BvhLayout::Fast;
    if (text == "compact") return BvhLayout::Compact;
    return std::nullopt;
}

}  // namespace illum
