#pragma once
// Render settings as people spell them, and their limits, in one place: the scene file
// parser, the command line and the sweep all read names from these tables and call
// validate() after they set values, so a limit cannot be bypassed by one of them.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "engine/image/image_io.h"
#include "engine/scene/scene.h"

namespace illum {

inline constexpr int kMaxImageSide = 16384;
inline constexpr long long kMaxImagePixels = 67108864;  // 8192 x 8192
inline constexpr int kMaxSamplesPerPixel = 1024;        // 32 x 32
inline constexpr int kMaxDepthLimit = 100;
inline constexpr int kMaxTextureCacheMegabytes = 65536;  // render.textureCacheMB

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
struct EnumNames<TextureFilter> {
    static constexpr std::string_view kWhat = "texture filter";
    static constexpr std::array<std::pair<std::string_view, TextureFilter>, 4> kTable{
        {{"closest", TextureFilter::Closest},
         {"bilinear", TextureFilter::Bilinear},
         {"trilinear", TextureFilter::Trilinear},
         {"anisotropic", TextureFilter::Anisotropic}}};
};

template <>
struct EnumNames<BvhLayout> {
    static constexpr std::string_view kWhat = "BVH layout";
    static constexpr std::array<std::pair<std::string_view, BvhLayout>, 2> kTable{
        {{"fast", BvhLayout::Fast}, {"compact", BvhLayout::Compact}}};
};

template <>
struct EnumNames<Renderer> {
    static constexpr std::string_view kWhat = "renderer";
    static constexpr std::array<std::pair<std::string_view, Renderer>, 2> kTable{
        {{"raycast", Renderer::Raycast}, {"raster", Renderer::Raster}}};
};

template <>
struct EnumNames<Interpolation> {
    static constexpr std::string_view kWhat = "interpolation";
    static constexpr std::array<std::pair<std::string_view, Interpolation>, 2> kTable{
        {{"perspective", Interpolation::Perspective}, {"screen", Interpolation::Screen}}};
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

// tone_map.h's table: clip, reinhard, aces, pbr-neutral.
template <>
struct EnumNames<ToneCurve> {
    static constexpr std::string_view kWhat = "tone map";
    static constexpr auto kTable = kToneCurveNames;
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

// The first value out of its limits, if any: image sides 1..kMaxImageSide and at most
// kMaxImagePixels in all; spp in 1..kMaxSamplesPerPixel; maxDepth in
// 0..kMaxDepthLimit.
std::optional<SettingsProblem> validate(const CameraSettings& camera,
                                        const RenderSettings& settings);

// ---------------------------------------------------------------------------------------
// The settings table: every setting a person can set, once. The scene file's reader
// (its "camera" and "render" keys), every rendering command's override flags, the sweep's
// keys and the settings summary in each image's metadata are all made from it, so adding
// a setting is adding one entry to settingsTable() in settings.cpp.

enum class SettingType {
    Integer,  // whole numbers in [min, max]; with takesAuto, "auto" too (stored as 0)
    Number,   // finite numbers in the interval [min, max], either end open; with
              // takesAuto, "auto" too (stored as the text "auto")
    Choice,   // one of `choices`
    Switch,   // on or off (true or false in the scene file)
    Vector,   // three finite numbers: X,Y,Z as text, [x, y, z] in the scene file
};

// A parsed value: int for Integer, double for Number, the spelling for Choice, bool for
// Switch, a world-space point for Vector.
using SettingValue = std::variant<int, double, std::string, bool, glm::dvec3>;

struct SettingDefinition {
    std::string_view name;     // "max-depth": the flag --max-depth and the sweep's key
    std::string_view section;  // "camera" or "render" in the scene file; "": no key there
    std::string_view jsonKey;  // "maxDepth", in `section`
    std::string_view help;     // for --help; the scene file's key is added to it
    SettingType type = SettingType::Integer;
    double min = 0.0, max = 0.0;            // Integer and Number
    bool minOpen = false, maxOpen = false;  // Number
    std::vector<std::string> choices;       // Choice
    std::string_view what;                  // Choice: "shading mode", for messages
    bool takesAuto = false;                 // Integer and Number
    // With takesAuto: a flag that means the value "auto" ("auto-exposure":
    // --auto-exposure is --exposure auto); "": none.
    std::string_view autoFlag;
    std::optional<SettingsField> limits;  // the field validate() reports it as
    void (*apply)(Scene& scene, const SettingValue& value) = nullptr;
    // The value as the scene has it; empty where the scene leaves it to each material
    // or light (specular, fresnel, strip samples).
    std::optional<SettingValue> (*current)(const Scene& scene) = nullptr;
    // In the summary whatever its value; otherwise only when it differs from the default.
    bool alwaysSummarized = false;

    bool inSceneFile() const { return !section.empty(); }
    std::string flag() const { return "--" + std::string(name); }
    // "maxDepth" (the summary's name): the scene file's key, or the name in camelCase.
    std::string key() const;
};

const std::vector<SettingDefinition>& settingsTable();
// The definition of `name` ("max-depth"), if any.
const SettingDefinition* findSetting(std::string_view name);
// The table's names, "width, height, spp, ..." for messages.
std::string settingNames();

// "an integer in 1..1024", "a number in [0, 1)", "one of: flat, gouraud", "on or off",
// "three numbers X,Y,Z".
std::string expectedValue(const SettingDefinition& setting);
// The value typed as text (a flag's or a sweep's); a message "expected ..., got 'x'" when
// the text is not one.
std::optional<SettingValue> parseSettingText(const SettingDefinition& setting,
                                             std::string_view text, std::string& problem);
// The value as text, as parseSettingText reads it back ("8", "0.05", "on", "0,1.5,-2");
// numbers to 6 significant digits.
std::string settingText(const SettingValue& value);

// Values given on a command line or by a sweep, applied over a scene's in table order.
class SettingOverrides {
  public:
    void set(const SettingDefinition& setting, SettingValue value);
    const SettingValue* find(std::string_view name) const;
    bool empty() const { return values_.empty(); }
    // This and `later`'s values, `later`'s winning.
    SettingOverrides merged(const SettingOverrides& later) const;

    // How an Error names a setting: its flag (--max-depth) or its name (max-depth, a
    // sweep's key).
    enum class Spelling { Flag, Name };

    // Sets every value on `scene`. Only one of width and height keeps the scene's aspect
    // ratio (keptAspectSide). Then checks the result with validate(): a problem is thrown
    // as an Error naming the setting.
    void applyTo(Scene& scene, Spelling spelling = Spelling::Flag) const;

  private:
    std::vector<std::pair<const SettingDefinition*, SettingValue>> values_;
};

// An image side computed in real numbers: the nearest integer, halves up, at least 1. A
// side past kMaxImageSide stays past it (to be refused), capped where an int holds it.
int roundedImageSide(double side);

// With only one side given, the other keeps the scene's aspect ratio: givenSide *
// sceneOtherSide / sceneGivenSide, rounded by roundedImageSide.
int keptAspectSide(int givenSide, int sceneGivenSide, int sceneOtherSide);

// "renderer=raycast width=960 ... maxDepth=8": every setting that is always summarized,
// and the others that differ from their defaults, as key=value in table order.
std::string settingsSummaryOf(const Scene& scene);

}  // namespace illum
