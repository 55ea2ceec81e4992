#pragma once
// Render settings as people spell them, and their limits, in one place: the scene file
// parser, the command line and the sweep all read names from these tables and call
// validate() after they set values, so a limit cannot be bypassed by one of them.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/image/image_io.h"
#include "engine/scene/scene.h"

namespace illum {

inline constexpr int kMaxImageSide = 16384;
inline constexpr long long kMaxImagePixels = 67108864;  // 8192 x 8192
inline constexpr int kMaxSamplesPerPixel = 1024;        // 32 x 32
inline constexpr int kMaxDepthLimit = 100;

// Each enumeration's spellings, in the order messages list them.
template <typename Enum>
struct EnumNames;

template <>
struct EnumNames<ShadingMode> {
    static constexpr std::string_view kWhat = "shading mode";
    static constexpr std::array<std::pair<std::string_view, ShadingMode>, 4> kTable{
        {{"flat", ShadingMode::Flat},
         {"gouraud", ShadingMode::Gouraud},
         {"fast-phong", ShadingMode::FastPhong},
         {"phong", ShadingMode::Phong}}};
};

template <>
struct EnumNames<SpecularForm> {
    static constexpr std::string_view kWhat = "specular form";
    static constexpr std::array<std::pair<std::string_view, SpecularForm>, 2> kTable{
        {{"phong", SpecularForm::Phong}, {"halfway", SpecularForm::Halfway}}};
};

template <>
struct EnumNames<TransparencyModel> {
    static constexpr std::string_view kWhat = "transparency model";
    static constexpr std::array<std::pair<std::string_view, TransparencyModel>, 2> kTable{
        {{"refract", TransparencyModel::Refract}, {"blend", TransparencyModel::Blend}}};
};

template <>
struct EnumNames<FresnelMode> {
    static constexpr std::string_view kWhat = "Fresnel mode";
    static constexpr std::array<std::pair<std::string_view, FresnelMode>, 3> kTable{
        {{"off", FresnelMode::Off},
         {"schlick", FresnelMode::Schlick},
         {"exact", FresnelMode::Exact}}};
};

template <>
struct EnumNames<BvhLayout> {
    static constexpr std::string_view kWhat = "BVH layout";
    static constexpr std::array<std::pair<std::string_view, BvhLayout>, 2> kTable{
        {{"fast", BvhLayout::Fast}, {"compact", BvhLayout::Compact}}};
};

template <>
struct EnumNames<ExrCompression> {
    static constexpr std::string_view kWhat = "EXR compression";
    static constexpr std::array<std::pair<std::string_view, ExrCompression>, 7> kTable{
        {{"none", ExrCompression::None},
         {"rle", ExrCompression::Rle},
         {"zips", ExrCompression::Zips},
         {"zip", ExrCompression::Zip},
         {"piz", ExrCompression::Piz},
         {"dwaa", ExrCompression::Dwaa},
         {"dwab", ExrCompression::Dwab}}};
};

// halftone.h's table: off, dots, bayer, floyd-steinberg, blue-noise.
template <>
struct EnumNames<HalftoneMethod> {
    static constexpr std::string_view kWhat = "halftone method";
    static constexpr auto kTable = kHalftoneMethodNames;
};

template <typename Enum>
constexpr std::string_view name(Enum value) {
    for (const auto& [spelling, entry] : EnumNames<Enum>::kTable) {
        if (entry == value) return spelling;
    }
    return "?";
}

template <typename Enum>
constexpr std::optional<Enum> parseName(std::string_view text) {
    for (const auto& [spelling, entry] : EnumNames<Enum>::kTable) {
        if (spelling == text) return entry;
    }
    return std::nullopt;
}

// The spellings as a list ("flat, gouraud, fast-phong, phong") and one by one.
template <typename Enum>
std::string nameList(std::string_view separator = ", ") {
    std::string list;
    for (const auto& [spelling, entry] : EnumNames<Enum>::kTable) {
        if (!list.empty()) list += separator;
        list += spelling;
    }
    return list;
}

template <typename Enum>
std::vector<std::string> names() {
    std::vector<std::string> all;
    for (const auto& [spelling, entry] : EnumNames<Enum>::kTable)
        all.emplace_back(spelling);
    return all;
}

// The settings that have limits, for a message's caller to spell in its own terms
// (camera.width in a scene file, --width on the command line, width in a sweep).
enum class SettingsField { Width, Height, Pixels, SamplesPerPixel, MaxDepth };

struct SettingsProblem {
    SettingsField field;
    std::string message;  // "expected ..., got ..."
};

// How one caller spells the fields, in SettingsField's order.
using SettingsFieldNames = std::array<const char*, 5>;

inline const char* fieldName(SettingsField field, const SettingsFieldNames& names) {
    return names[static_cast<size_t>(field)];
}

// The first value out of its limits, if any: image sides 1..kMaxImageSide and at most
// kMaxImagePixels in all; spp in 1..kMaxSamplesPerPixel; maxDepth in
// 0..kMaxDepthLimit.
std::optional<SettingsProblem> validate(const CameraSettings& camera,
                                        const RenderSettings& settings);

}  // namespace illum
