// The settings' names and limits (settings.h): one table per enumeration, one validate()
// for the parser, the command line and the sweep.

#include "engine/scene/settings.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "engine/core/error.h"
#include "engine/scene/scene_file.h"
#include "engine/texture/texture_lookup.h"

namespace illum {
namespace {

template <typename Enum>
void expectRoundTrip() {
    for (const auto& [spelling, value] : EnumNames<Enum>::kTable) {
        EXPECT_EQ(name(value), spelling);
        EXPECT_EQ(parseName<Enum>(spelling), value);
    }
    EXPECT_EQ(parseName<Enum>("no such name"), std::nullopt);
    EXPECT_EQ(names<Enum>().size(), EnumNames<Enum>::kTable.size());
}

TEST(SettingsNames, EveryNameParsesBackToItsValue) {
    expectRoundTrip<ShadingMode>();
    expectRoundTrip<SpecularForm>();
    expectRoundTrip<TransparencyModel>();
    expectRoundTrip<BvhLayout>();
    EXPECT_EQ(nameList<ShadingMode>(), "flat, gouraud, fast-phong, phong");
}

std::optional<SettingsField> problemWith(int width, int height, int spp, int maxDepth) {
    CameraSettings camera;
    camera.width = width;
    camera.height = height;
    RenderSettings settings;
    settings.samplesPerPixel = spp;
    settings.maxDepth = maxDepth;
    std::optional<SettingsProblem> problem = validate(camera, settings);
    if (problem) return problem->field;
    return std::nullopt;
}

TEST(SettingsValidate, TheLimitsHoldWhoeverSetsTheValues) {
    EXPECT_EQ(problemWith(640, 480, 1, 8), std::nullopt);
    EXPECT_EQ(problemWith(kMaxImageSide, 4096, kMaxSamplesPerPixel, kMaxDepthLimit),
              std::nullopt);  // 16384 x 4096 = 2^26 pixels, the most
    EXPECT_EQ(problemWith(0, 480, 1, 8), SettingsField::Width);
    EXPECT_EQ(problemWith(kMaxImageSide + 1, 1, 1, 8), SettingsField::Width);
    EXPECT_EQ(problemWith(640, -1, 1, 8), SettingsField::Height);
    // Each side allowed, the two together too many: what --width --height once bypassed.
    EXPECT_EQ(problemWith(kMaxImageSide, kMaxImageSide, 1, 8), SettingsField::Pixels);
    for (int spp : {2, 3, 7, 8, 12, 1023})  // any count, square or not
        EXPECT_EQ(problemWith(640, 480, spp, 8), std::nullopt) << spp;
    EXPECT_EQ(problemWith(640, 480, 0, 8), SettingsField::SamplesPerPixel);
    EXPECT_EQ(problemWith(640, 480, kMaxSamplesPerPixel + 1, 8),
              SettingsField::SamplesPerPixel);
    EXPECT_EQ(problemWith(640, 480, 1, -1), SettingsField::MaxDepth);
    EXPECT_EQ(problemWith(640, 480, 1, kMaxDepthLimit + 1), SettingsField::MaxDepth);
}

// ---------------------------------------------------------------------------------------
// The settings table: one entry per setting, from which the scene file's reader, the
// flags, the sweep's keys and the summary are made.

// A value of each entry that is not its default, as text: the table's own bounds.
std::string otherValue(const SettingDefinition& setting, const Scene& defaults) {
    std::optional<SettingValue> current = setting.current(defaults);
    switch (setting.type) {
        case SettingType::Integer:
            return std::to_string(int(setting.max));
        case SettingType::Number:
            return setting.maxOpen ? "0.5" : settingText(SettingValue(setting.max));
        case SettingType::Choice:
            for (const std::string& c : setting.choices) {
                if (!current || settingText(*current) != c) return c;
            }
            return setting.choices.front();
        case SettingType::Switch:
            return current && std::get<bool>(*current) ? "off" : "on";
        case SettingType::Vector:
            return "1,2,3";
    }
    return "";
}

TEST(SettingsTable, NamesAndKeysAreUnique) {
    std::set<std::string> names, keys;
    for (const SettingDefinition& setting : settingsTable()) {
        EXPECT_TRUE(names.insert(std::string(setting.name)).second) << setting.name;
        EXPECT_TRUE(
            keys.insert(std::string(setting.section) + "." + setting.key()).second)
            << setting.name;
        EXPECT_EQ(findSetting(setting.name), &setting);
        EXPECT_EQ(setting.inSceneFile(), !setting.jsonKey.empty()) << setting.name;
        EXPECT_NE(setting.apply, nullptr);
        EXPECT_NE(setting.current, nullptr);
    }
    EXPECT_EQ(findSetting("no-such-setting"), nullptr);
}

// The text a flag takes and the value the scene file takes set the same thing, and the
// scene reads back what was set.
TEST(SettingsTable, EveryEntryReadsAlikeFromTextAndFromTheSceneFile) {
    const Scene defaults;
    for (const SettingDefinition& setting : settingsTable()) {
        std::string text = otherValue(setting, defaults);
        std::string problem;
        std::optional<SettingValue> value = parseSettingText(setting, text, problem);
        ASSERT_TRUE(value) << setting.name << ": " << problem;
        Scene fromText;
        SettingOverrides overrides;
        overrides.set(setting, *value);
        if (setting.name == "width" || setting.name == "height") {  // both: as given
            overrides.set(*findSetting(setting.name == "width" ? "height" : "width"),
                          SettingValue(16));
        }
        overrides.applyTo(fromText);
        ASSERT_TRUE(setting.current(fromText)) << setting.name;
        EXPECT_EQ(settingText(*setting.current(fromText)), text) << setting.name;
        EXPECT_NE(setting.current(fromText), setting.current(defaults)) << setting.name;
        EXPECT_NE(settingsSummaryOf(fromText).find(setting.key() + "=" + text),
                  std::string::npos)
            << settingsSummaryOf(fromText);
        if (!setting.inSceneFile()) continue;
        nlohmann::json json = nlohmann::json::object();
        std::visit(
            [&](const auto& v) {
                if constexpr (std::is_same_v<std::decay_t<decltype(v)>, glm::dvec3>)
                    json = {v.x, v.y, v.z};
                else
                    json = v;
            },
            *value);
        nlohmann::json file = {{"camera", {{"eye", {0, 0, 5}}, {"lookAt", {0, 0, 0}}}}};
        if (setting.section == "camera") {
            file["camera"][std::string(setting.jsonKey)] = json;
            file["camera"][setting.name == "width" ? "height" : "width"] = 16;
        } else {
            file[std::string(setting.section)][std::string(setting.jsonKey)] = json;
        }
        Scene fromFile = parseSceneText(file.dump(), "table.json");
        EXPECT_EQ(setting.current(fromFile), setting.current(fromText)) << file.dump();
    }
}

TEST(SettingsTable, BadTextNamesWhatWasExpected) {
    std::string problem;
    EXPECT_FALSE(parseSettingText(*findSetting("width"), "abc", problem));
    EXPECT_EQ(problem, "expected an integer in 1..16384, got 'abc'");
    EXPECT_FALSE(parseSettingText(*findSetting("width"), "0", problem));
    EXPECT_FALSE(parseSettingText(*findSetting("width"), "12x", problem));
    EXPECT_FALSE(parseSettingText(*findSetting("shading"), "smooth", problem));
    EXPECT_EQ(problem, "expected one of: flat, gouraud, fast-phong, phong, got 'smooth'");
    EXPECT_FALSE(parseSettingText(*findSetting("adc-bailout"), "1", problem));
    EXPECT_EQ(problem, "expected a number in [0, 1), got '1'");
    EXPECT_FALSE(parseSettingText(*findSetting("adc-bailout"), "nan", problem));
    EXPECT_FALSE(parseSettingText(*findSetting("shadows"), "yes", problem));
    EXPECT_EQ(problem, "expected on or off, got 'yes'");
    EXPECT_TRUE(parseSettingText(*findSetting("light-samples"), "auto", problem));
    EXPECT_FALSE(parseSettingText(*findSetting("light-samples"), "0", problem));
}

Scene sized(int width, int height) {
    Scene scene;
    scene.camera.width = width;
    scene.camera.height = height;
    return scene;
}

SettingOverrides sides(std::optional<int> width, std::optional<int> height) {
    SettingOverrides overrides;
    if (width) overrides.set(*findSetting("width"), *width);
    if (height) overrides.set(*findSetting("height"), *height);
    return overrides;
}

TEST(SettingsTable, OneSideAloneKeepsTheAspectRatio) {
    Scene scene = sized(960, 540);
    sides(480, std::nullopt).applyTo(scene);
    EXPECT_EQ(scene.camera.width, 480);
    EXPECT_EQ(scene.camera.height, 270);
    scene = sized(960, 540);
    sides(std::nullopt, 100).applyTo(scene);
    EXPECT_EQ(scene.camera.width, 178);  // 177.78 rounded
    EXPECT_EQ(scene.camera.height, 100);
    scene = sized(960, 540);
    sides(480, 480).applyTo(scene);  // both: as given
    EXPECT_EQ(scene.camera.height, 480);
    scene = sized(640, 480);
    sides(2, std::nullopt).applyTo(scene);  // 1.5 rounds half up
    EXPECT_EQ(scene.camera.height, 2);
    scene = sized(16384, 1);
    sides(1, std::nullopt).applyTo(scene);  // never below one pixel
    EXPECT_EQ(scene.camera.height, 1);
    for (int side = 1; side < 3000; side += 7) {  // the ratio within half a pixel
        Scene s = sized(1920, 1080);
        sides(side, std::nullopt).applyTo(s);
        EXPECT_LE(std::abs(s.camera.height - side * 1080.0 / 1920.0), 0.5) << side;
    }
}

TEST(SettingsTable, ProblemsNameTheFlagOrTheSweepKey) {
    Scene scene = sized(960, 540);
    SettingOverrides overrides = sides(16384, 16384);
    try {
        overrides.applyTo(scene);
        FAIL() << "the pixel count was not checked";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("--width/--height: width * height"),
                  std::string::npos)
            << e.what();
    }
    SettingOverrides spp;
    spp.set(*findSetting("spp"), 0);  // past the parser: validate() still says so
    try {
        Scene fresh = sized(960, 540);
        spp.applyTo(fresh, SettingOverrides::Spelling::Name);
        FAIL() << "spp was not checked";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind("spp: expected", 0), 0u) << e.what();
    }
}

TEST(SettingsTable, StripOverridesReachEveryStripLight) {
    Scene scene;
    scene.lights = {StripLight{}, PointLight{}, StripLight{}};
    SettingOverrides overrides;
    overrides.set(*findSetting("light-samples"), 0);
    overrides.set(*findSetting("light-error-target"), 0.05);
    overrides.applyTo(scene);
    ASSERT_EQ(stripLightsOf(scene.lights).size(), 2u);
    for (const StripLight* strip : stripLightsOf(scene.lights)) {
        EXPECT_EQ(strip->samples, 0);
        EXPECT_FLOAT_EQ(strip->errorTarget, 0.05f);
    }
    EXPECT_NE(settingsSummaryOf(scene).find("lightSamples=auto"), std::string::npos);
}

// render.exposure, render.toneMap and render.whitePoint (image/tone_map.h), from the
// scene file as from the flags, and their bad values.
Scene withRender(const nlohmann::json& render) {
    nlohmann::json file = {{"camera", {{"eye", {0, 0, 5}}, {"lookAt", {0, 0, 0}}}},
                           {"render", render}};
    return parseSceneText(file.dump(), "tone.json");
}

std::string renderError(const nlohmann::json& render) {
    try {
        withRender(render);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "no error";
}

TEST(SettingsTable, ExposureAndToneMapComeFromTheSceneFile) {
    Scene scene =
        withRender({{"exposure", -1.5}, {"toneMap", "reinhard"}, {"whitePoint", 8}});
    EXPECT_EQ(scene.settings.tone.exposure, -1.5f);
    EXPECT_FALSE(scene.settings.tone.autoExposure);
    EXPECT_EQ(scene.settings.tone.curve, ToneCurve::Reinhard);
    EXPECT_EQ(scene.settings.tone.whitePoint, 8.0f);
    EXPECT_NE(
        settingsSummaryOf(scene).find("exposure=-1.5 toneMap=reinhard whitePoint=8"),
        std::string::npos)
        << settingsSummaryOf(scene);
    Scene automatic = withRender({{"exposure", "auto"}, {"toneMap", "pbr-neutral"}});
    EXPECT_TRUE(automatic.settings.tone.autoExposure);
    EXPECT_NE(settingsSummaryOf(automatic).find("exposure=auto toneMap=pbr-neutral"),
              std::string::npos);
    // The defaults are not summarized: the metadata of an untouched scene is as before.
    EXPECT_EQ(settingsSummaryOf(withRender(nlohmann::json::object())).find("exposure"),
              std::string::npos);
    std::string problem;
    EXPECT_TRUE(parseSettingText(*findSetting("exposure"), "auto", problem));
    EXPECT_FALSE(parseSettingText(*findSetting("exposure"), "20.5", problem));
    EXPECT_EQ(problem, "expected a number in [-20, 20] or auto, got '20.5'");
    EXPECT_FALSE(parseSettingText(*findSetting("tone-map"), "foo", problem));
    EXPECT_EQ(problem, "expected one of: clip, reinhard, aces, pbr-neutral, got 'foo'");
    EXPECT_FALSE(parseSettingText(*findSetting("white-point"), "0", problem));
}

TEST(SettingsTable, BadToneValuesInTheSceneFileNameTheKey) {
    EXPECT_NE(renderError({{"toneMap", 3}}).find("render.toneMap"), std::string::npos)
        << renderError({{"toneMap", 3}});
    EXPECT_NE(renderError({{"toneMap", "foo"}})
                  .find("render.toneMap: unknown tone map 'foo'; expected one of: clip, "
                        "reinhard, aces, pbr-neutral"),
              std::string::npos)
        << renderError({{"toneMap", "foo"}});
    for (const nlohmann::json& bad :
         {nlohmann::json(21), nlohmann::json(-20.5), nlohmann::json("bright")}) {
        std::string message = renderError({{"exposure", bad}});
        EXPECT_NE(message.find("render.exposure"), std::string::npos) << message;
        EXPECT_NE(message.find("[-20, 20]"), std::string::npos) << message;
    }
    EXPECT_NE(renderError({{"whitePoint", 0}}).find("render.whitePoint"),
              std::string::npos);
}

// render.textureFilter and render.textureCacheMB (texture/texture_lookup.h), from the
// scene file and the flags alike, into the options openTextures takes.
TEST(SettingsTable, TextureFilterAndCacheComeFromTheSceneFile) {
    Scene defaults = withRender(nlohmann::json::object());
    EXPECT_EQ(textureOptions(defaults.settings).filter, TextureFilter::Trilinear);
    EXPECT_EQ(textureOptions(defaults.settings).cacheMegabytes, 256);
    EXPECT_EQ(settingsSummaryOf(defaults).find("texture"), std::string::npos);
    Scene scene = withRender({{"textureFilter", "anisotropic"}, {"textureCacheMB", 64}});
    EXPECT_EQ(textureOptions(scene.settings).filter, TextureFilter::Anisotropic);
    EXPECT_EQ(textureOptions(scene.settings).cacheMegabytes, 64);
    EXPECT_NE(
        settingsSummaryOf(scene).find("textureFilter=anisotropic textureCacheMB=64"),
        std::string::npos)
        << settingsSummaryOf(scene);
    SettingOverrides overrides;
    overrides.set(*findSetting("texture-filter"), std::string("closest"));
    overrides.set(*findSetting("texture-cache-mb"), 1024);
    overrides.applyTo(scene);
    EXPECT_EQ(scene.settings.textureFilter, TextureFilter::Closest);
    EXPECT_EQ(scene.settings.textureCacheMegabytes, 1024);
    std::string problem;
    EXPECT_FALSE(parseSettingText(*findSetting("texture-filter"), "cubic", problem));
    EXPECT_EQ(problem,
              "expected one of: closest, bilinear, trilinear, anisotropic, got 'cubic'");
    EXPECT_FALSE(parseSettingText(*findSetting("texture-cache-mb"), "0", problem));
    EXPECT_NE(renderError({{"textureCacheMB", 70000}}).find("render.textureCacheMB"),
              std::string::npos);
    EXPECT_NE(renderError({{"textureFilter", "cubic"}}).find("render.textureFilter"),
              std::string::npos);
}

TEST(SettingsValidate, SamplesPerPixelOutOfRangeSaysWhatIsExpected) {
    RenderSettings settings;
    settings.samplesPerPixel = 0;
    std::optional<SettingsProblem> problem = validate(CameraSettings{}, settings);
    ASSERT_TRUE(problem);
    EXPECT_EQ(problem->message, "expected an integer in 1..1024, got 0");
}

}  // namespace
}  // namespace illum
