#include "engine/scene/settings.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "engine/core/error.h"
#include "engine/scene/mesh_lights.h"
#include "engine/scene/quick_look.h"

namespace illum {

namespace {

std::optional<SettingsProblem> outOfRange(SettingsField field, long long value,
                                          long long low, long long high) {
    if (value >= low && value <= high) return std::nullopt;
    return SettingsProblem{field, "expected an integer in " + std::to_string(low) + ".." +
                                      std::to_string(high) + ", got " +
                                      std::to_string(value)};
}

}  // namespace

std::optional<SettingsProblem> validate(const CameraSettings& camera,
                                        const RenderSettings& settings) {
    if (auto p = outOfRange(SettingsField::Width, camera.width, 1, kMaxImageSide))
        return p;
    if (auto p = outOfRange(SettingsField::Height, camera.height, 1, kMaxImageSide))
        return p;
    if ((long long)camera.width * camera.height > kMaxImagePixels) {
        return SettingsProblem{SettingsField::Pixels,
                               "width * height must be at most " +
                                   std::to_string(kMaxImagePixels) + " pixels, got " +
                                   std::to_string(camera.width) + " x " +
                                   std::to_string(camera.height)};
    }
    if (auto p = outOfRange(SettingsField::SamplesPerPixel, settings.samplesPerPixel, 1,
                            kMaxSamplesPerPixel))
        return p;
    return outOfRange(SettingsField::MaxDepth, settings.maxDepth, 0, kMaxDepthLimit);
}

// ---------------------------------------------------------------------------------------
// The table

namespace {

// The pieces an entry is made of, by the kind of its value.
SettingDefinition integer(double min, double max) {
    SettingDefinition d;
    d.type = SettingType::Integer;
    d.min = min;
    d.max = max;
    return d;
}

SettingDefinition number(double min, double max, bool minOpen, bool maxOpen) {
    SettingDefinition d;
    d.type = SettingType::Number;
    d.min = min;
    d.max = max;
    d.minOpen = minOpen;
    d.maxOpen = maxOpen;
    return d;
}

template <typename Enum>
SettingDefinition choice() {
    SettingDefinition d;
    d.type = SettingType::Choice;
    d.choices = names<Enum>();
    d.what = EnumNames<Enum>::kWhat;
    return d;
}

SettingDefinition onOff() {
    SettingDefinition d;
    d.type = SettingType::Switch;
    return d;
}

SettingDefinition vector() {
    SettingDefinition d;
    d.type = SettingType::Vector;
    return d;
}

// A world-space point as the scene stores it, relative to its worldOrigin.
Vec3 scenePoint(const Scene& s, const glm::dvec3& world) {
    Vec3 stored(world - s.worldOrigin);
    if (!std::isfinite(stored.x) || !std::isfinite(stored.y) || !std::isfinite(stored.z))
        throw Error("expected a position within about 3.4e38 of the camera eye");
    return stored;
}

// What readCamera's checks ask of the camera: lookAt away from the eye, up not along
// the view. An Error names the flags.
void checkView(const CameraSettings& camera, const std::string& eye,
               const std::string& lookAt) {
    const Vec3 forward = camera.lookAt - camera.eye;
    if (!(glm::length(forward) > 0.0f))
        throw Error(lookAt + ": must differ from the eye (" + eye + ")");
    const float upLength = glm::length(camera.up);
    if (!(upLength > 0.0f) ||
        !(glm::length(glm::cross(glm::normalize(forward), camera.up)) / upLength > 1e-6f))
        throw Error(eye + "/" + lookAt +
                    ": the view direction must not be parallel to the camera's up");
}

SettingDefinition named(SettingDefinition d, std::string_view name,
                        std::string_view section, std::string_view jsonKey,
                        std::string_view help) {
    d.name = name;
    d.section = section;
    d.jsonKey = jsonKey;
    d.help = help;
    return d;
}

template <typename Enum>
Enum chosen(const SettingValue& value) {
    return *parseName<Enum>(std::get<std::string>(value));
}

template <typename Enum>
SettingValue spelled(Enum value) {
    return std::string(name(value));
}

std::vector<SettingDefinition> makeTable() {
    std::vector<SettingDefinition> table;
    auto add = [&table](SettingDefinition d) -> SettingDefinition& {
        table.push_back(std::move(d));
        return table.back();
    };
    SettingDefinition* d = nullptr;

    d = &add(named(choice<Renderer>(), "renderer", "", "",
                   "raycast (Embree rays: refraction, fog per segment) or raster (the "
                   "scanline rasterizer of Lecture 07 section IX, same shading core; "
                   "transparency as the basic blend)"));
    d->apply = [](Scene& s, const SettingValue& v) {
        s.settings.renderer = chosen<Renderer>(v);
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        return spelled(s.settings.renderer);
    };
    d->alwaysSummarized = true;

    d = &add(named(choice<Interpolation>(), "interpolation", "", "",
                   "Raster path only: perspective (perspective-correct) or screen (the "
                   "chapter's linear interpolation in screen space)"));
    d->apply = [](Scene& s, const SettingValue& v) {
        s.settings.interpolation = chosen<Interpolation>(v);
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        return spelled(s.settings.interpolation);
    };

    d = &add(named(integer(1, kMaxImageSide), "width", "camera", "width",
                   "Image width in pixels; given alone, the height keeps the scene's "
                   "aspect ratio"));
    d->limits = SettingsField::Width;
    d->apply = [](Scene& s, const SettingValue& v) { s.camera.width = std::get<int>(v); };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        return s.camera.width;
    };
    d->alwaysSummarized = true;

    d = &add(named(integer(1, kMaxImageSide), "height", "camera", "height",
                   "Image height in pixels; given alone, the width keeps the scene's "
                   "aspect ratio"));
    d->limits = SettingsField::Height;
    d->apply = [](Scene& s, const SettingValue& v) {
        s.camera.height = std::get<int>(v);
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        return s.camera.height;
    };
    d->alwaysSummarized = true;

    d = &add(
        named(integer(1, kMaxSamplesPerPixel), "spp", "render", "spp",
              "Samples per pixel, 1..1024, one in each cell of the stratified n x m grid "
              "closest to square (8 = 4 x 2)"));
    d->limits = SettingsField::SamplesPerPixel;
    d->apply = [](Scene& s, const SettingValue& v) {
        s.settings.samplesPerPixel = std::get<int>(v);
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        return s.settings.samplesPerPixel;
    };
    d->alwaysSummarized = true;

    d = &add(named(choice<ShadingMode>(), "shading", "render", "shading",
                   "Surface rendering method for meshes: flat (face normal), gouraud "
                   "(vertex intensities interpolated), fast-phong (N, V and each light's "
                   "L interpolated from the vertices), phong (normals and positions "
                   "interpolated, the model per pixel)"));
    d->apply = [](Scene& s, const SettingValue& v) {
        s.settings.shading = chosen<ShadingMode>(v);
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        return spelled(s.settings.shading);
    };
    d->alwaysSummarized = true;

    d = &add(named(choice<SpecularForm>(), "specular", "render", "specular",
                   "Specular form for every material: phong (V.R)^n_s or halfway "
                   "(N.H)^n_s (default: each material's own)"));
    d->apply = [](Scene& s, const SettingValue& v) {
        s.settings.overrideSpecular = true;
        s.settings.specular = chosen<SpecularForm>(v);
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        if (!s.settings.overrideSpecular) return std::nullopt;
        return spelled(s.settings.specular);
    };
    d->alwaysSummarized = true;

    d = &add(named(choice<TransparencyModel>(), "transparency", "render", "transparency",
                   "Transparency model: refract (Snell's law through T, total internal "
                   "reflection) or blend (the basic K_t blend, rays straight on)"));
    d->apply = [](Scene& s, const SettingValue& v) {
        s.settings.transparency = chosen<TransparencyModel>(v);
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        return spelled(s.settings.transparency);
    };
    d->alwaysSummarized = true;

    d = &add(
        named(integer(0, kMaxDepthLimit), "max-depth", "render", "maxDepth",
              "Most transmission rays along one path; at the limit a transparent "
              "surface blends with what a ray leaving the scene sees, the background "
              "or the fog"));
    d->limits = SettingsField::MaxDepth;
    d->apply = [](Scene& s, const SettingValue& v) {
        s.settings.maxDepth = std::get<int>(v);
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        return s.settings.maxDepth;
    };
    d->alwaysSummarized = true;

    d = &add(named(choice<BvhLayout>(), "bvh", "render", "bvh",
                   "Ray-cast path: fast (Embree's BVH with vertices in its leaves) or "
                   "compact (indices only: about 35 bytes less per triangle, a slower "
                   "trace)"));
    d->apply = [](Scene& s, const SettingValue& v) {
        s.settings.bvh = chosen<BvhLayout>(v);
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        return spelled(s.settings.bvh);
    };

    d = &add(named(onOff(), "shadows", "render", "shadows",
                   "Ray-cast path: trace shadow rays to every light (on) or to none "
                   "(off); each light's castShadows still decides for that light"));
    d->apply = [](Scene& s, const SettingValue& v) {
        s.settings.shadows = std::get<bool>(v);
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        return s.settings.shadows;
    };

    d = &add(named(choice<FresnelMode>(), "fresnel", "render", "fresnel",
                   "Ray-cast path, for every material: off (the chapter's constant K_t "
                   "and k_r), schlick or exact (Fresnel's reflectance splits K_t between "
                   "the mirror and the transmitted ray; k_r follows Schlick's curve); "
                   "default: each material's own"));
    d->apply = [](Scene& s, const SettingValue& v) {
        s.settings.fresnel = chosen<FresnelMode>(v);
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        if (!s.settings.fresnel) return std::nullopt;
        return spelled(*s.settings.fresnel);
    };

    d = &add(
        named(number(0.0, 1.0, false, true), "adc-bailout", "render", "adcBailout",
              "Ray-cast path: leave out secondary rays whose weight in the pixel (the "
              "product of K_t, Tf, F and k_r along the path) is below this (POV-Ray's "
              "adc_bailout; 0 traces all up to the depth limit)"));
    d->apply = [](Scene& s, const SettingValue& v) {
        s.settings.adcBailout = float(std::get<double>(v));
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        return double(s.settings.adcBailout);
    };

    d = &add(named(integer(0, 4096), "sphere-segments", "render", "sphereSegments",
                   "Draw each analytic sphere as a mesh of this many segments (0: the "
                   "ray-cast path keeps them analytic, the raster path takes 256)"));
    d->apply = [](Scene& s, const SettingValue& v) {
        s.settings.sphereSegments = std::get<int>(v);
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        return s.settings.sphereSegments;
    };

    d = &add(named(integer(1, kMaxStripSamples), "light-samples", "", "",
                   "Every light with a shape's (strip light's) samples per shaded point, "
                   "or auto (each within its errorTarget); default: each light's own"));
    d->takesAuto = true;
    d->apply = [](Scene& s, const SettingValue& v) {
        s.settings.lightSamples = std::get<int>(v);
        for (Light& light : s.lights) setShapeSampling(light, std::get<int>(v), {});
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        if (!s.settings.lightSamples) return std::nullopt;
        return *s.settings.lightSamples;
    };

    d = &add(named(number(0.0, 1.0, true, true), "light-error-target", "", "",
                   "Every light with a shape's relative error target for auto samples; "
                   "default: each light's own"));
    d->apply = [](Scene& s, const SettingValue& v) {
        s.settings.lightErrorTarget = float(std::get<double>(v));
        for (Light& light : s.lights)
            setShapeSampling(light, {}, float(std::get<double>(v)));
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        if (!s.settings.lightErrorTarget) return std::nullopt;
        return double(*s.settings.lightErrorTarget);
    };

    d = &add(named(onOff(), "emissive-lights", "render", "emissiveLights",
                   "Ray-cast path: emitting materials (MTL Ke, glTF emissive, emission) "
                   "also light the scene, as mesh lights of their radiance (on), or "
                   "only glow (off); a material's emitsLight still decides for it"));
    d->apply = [](Scene& s, const SettingValue& v) {
        s.settings.emissiveLights = std::get<bool>(v);
        syncMeshLights(s);
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        return s.settings.emissiveLights;
    };

    d = &add(named(number(-kMaxExposureStops, kMaxExposureStops, false, false),
                   "exposure", "render", "exposure",
                   "Exposure in stops: every output's values times 2^exposure, EXR's "
                   "too; auto: the stops that take the image's log-average luminance to "
                   "0.18 (Reinhard et al. 2002), printed so that they can be fixed"));
    d->takesAuto = true;
    d->autoFlag = "auto-exposure";
    d->apply = [](Scene& s, const SettingValue& v) {
        s.settings.tone.autoExposure = std::holds_alternative<std::string>(v);
        s.settings.tone.exposure =
            s.settings.tone.autoExposure ? 0.0f : float(std::get<double>(v));
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        if (s.settings.tone.autoExposure) return std::string("auto");
        return double(s.settings.tone.exposure);
    };

    d = &add(
        named(choice<ToneCurve>(), "tone-map", "render", "toneMap",
              "Tone curve for PNG, TIFF and JPEG (an EXR stays linear): clip (values "
              "over 1 clipped), reinhard (extended, with render.whitePoint), aces "
              "(Narkowicz's fit) or pbr-neutral (Khronos PBR Neutral)"));
    d->apply = [](Scene& s, const SettingValue& v) {
        s.settings.tone.curve = chosen<ToneCurve>(v);
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        return spelled(s.settings.tone.curve);
    };

    d = &add(named(number(0.0, kMaxWhitePoint, true, false), "white-point", "render",
                   "whitePoint",
                   "Tone map reinhard: the smallest luminance, after exposure, that "
                   "becomes white (default 4)"));
    d->apply = [](Scene& s, const SettingValue& v) {
        s.settings.tone.whitePoint = float(std::get<double>(v));
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        return double(s.settings.tone.whitePoint);
    };

    d = &add(named(choice<TextureFilter>(), "texture-filter", "render", "textureFilter",
                   "Textured scenes: closest (the nearest texel), bilinear (2 x 2 texels "
                   "of the finest level), trilinear (bilinear between two MIP levels by "
                   "the footprint) or anisotropic (the footprint's ellipse across "
                   "levels), OpenImageIO's modes"));
    d->apply = [](Scene& s, const SettingValue& v) {
        s.settings.textureFilter = chosen<TextureFilter>(v);
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        return spelled(s.settings.textureFilter);
    };

    d = &add(named(integer(1, kMaxTextureCacheMegabytes), "texture-cache-mb", "render",
                   "textureCacheMB",
                   "Textured scenes: the most memory decoded texels take (images held "
                   "whole and OpenImageIO's tile cache, at least 10 MB), in megabytes "
                   "(1..65536)"));
    d->apply = [](Scene& s, const SettingValue& v) {
        s.settings.textureCacheMegabytes = std::get<int>(v);
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        return s.settings.textureCacheMegabytes;
    };

    // The camera: eye before look-at, which is stored relative to it.
    d = &add(named(vector(), "eye", "camera", "eye",
                   "Camera position X,Y,Z (world space); with it alone the camera still "
                   "looks at the same point"));
    d->apply = [](Scene& s, const SettingValue& v) {
        WorldCamera camera{std::get<glm::dvec3>(v),
                           s.worldOrigin + glm::dvec3(s.camera.lookAt),
                           glm::dvec3(s.camera.up)};
        placeCamera(s, camera);  // everything stored relative to the new eye
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        return s.worldOrigin + glm::dvec3(s.camera.eye);
    };

    d = &add(named(vector(), "look-at", "camera", "lookAt",
                   "The point X,Y,Z (world space) the camera looks at"));
    d->apply = [](Scene& s, const SettingValue& v) {
        s.camera.lookAt = scenePoint(s, std::get<glm::dvec3>(v));
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        return s.worldOrigin + glm::dvec3(s.camera.lookAt);
    };

    d = &add(named(number(0.0, 180.0, true, true), "fov", "camera", "fovY",
                   "Vertical field of view in degrees, in (0, 180)"));
    d->apply = [](Scene& s, const SettingValue& v) {
        s.camera.fovYDegrees = float(std::get<double>(v));
    };
    d->current = [](const Scene& s) -> std::optional<SettingValue> {
        return double(s.camera.fovYDegrees);
    };

    return table;
}

std::string formatNumber(double x) {
    std::ostringstream text;
    text << x;
    return text.str();
}

}  // namespace

const std::vector<SettingDefinition>& settingsTable() {
    static const std::vector<SettingDefinition> table = makeTable();
    return table;
}

const SettingDefinition* findSetting(std::string_view name) {
    for (const SettingDefinition& setting : settingsTable()) {
        if (setting.name == name) return &setting;
    }
    return nullptr;
}

std::string settingNames() {
    std::string list;
    for (const SettingDefinition& setting : settingsTable())
        list += (list.empty() ? "" : ", ") + std::string(setting.name);
    return list;
}

std::string SettingDefinition::key() const {
    if (!jsonKey.empty()) return std::string(jsonKey);
    std::string camel;
    bool upper = false;
    for (char c : name) {
        if (c == '-') {
            upper = true;
            continue;
        }
        camel += upper ? char(std::toupper(static_cast<unsigned char>(c))) : c;
        upper = false;
    }
    return camel;
}

std::string expectedValue(const SettingDefinition& setting) {
    switch (setting.type) {
        case SettingType::Integer:
            return "an integer in " + formatNumber(setting.min) + ".." +
                   formatNumber(setting.max) + (setting.takesAuto ? " or auto" : "");
        case SettingType::Number:
            return std::string("a number in ") + (setting.minOpen ? "(" : "[") +
                   formatNumber(setting.min) + ", " + formatNumber(setting.max) +
                   (setting.maxOpen ? ")" : "]") + (setting.takesAuto ? " or auto" : "");
        case SettingType::Choice: {
            std::string list;
            for (const std::string& c : setting.choices)
                list += (list.empty() ? "" : ", ") + c;
            return "one of: " + list;
        }
        case SettingType::Switch:
            return "on or off";
        case SettingType::Vector:
            return "three numbers X,Y,Z";
    }
    return "";
}

std::optional<SettingValue> parseSettingText(const SettingDefinition& setting,
                                             std::string_view text,
                                             std::string& problem) {
    std::string given(text);
    problem = "expected " + expectedValue(setting) + ", got '" + given + "'";
    switch (setting.type) {
        case SettingType::Integer: {
            if (setting.takesAuto && given == "auto") return SettingValue(0);
            char* end = nullptr;
            errno = 0;
            long long value = std::strtoll(given.c_str(), &end, 10);
            if (given.empty() || *end != '\0' || errno != 0 || value < setting.min ||
                value > setting.max)
                return std::nullopt;
            return SettingValue(int(value));
        }
        case SettingType::Number: {
            if (setting.takesAuto && given == "auto") return SettingValue(given);
            char* end = nullptr;
            double value = std::strtod(given.c_str(), &end);
            bool inside =
                (setting.minOpen ? value > setting.min : value >= setting.min) &&
                (setting.maxOpen ? value < setting.max : value <= setting.max);
            if (given.empty() || *end != '\0' || !std::isfinite(value) || !inside)
                return std::nullopt;
            return SettingValue(value);
        }
        case SettingType::Choice:
            if (std::find(setting.choices.begin(), setting.choices.end(), given) ==
                setting.choices.end())
                return std::nullopt;
            return SettingValue(given);
        case SettingType::Switch:
            if (given == "on") return SettingValue(true);
            if (given == "off") return SettingValue(false);
            return std::nullopt;
        case SettingType::Vector: {
            glm::dvec3 point;
            const char* at = given.c_str();
            for (int i = 0; i < 3; ++i) {
                char* end = nullptr;
                point[i] = std::strtod(at, &end);
                if (end == at || !std::isfinite(point[i]) || std::isspace(*at))
                    return std::nullopt;
                if (*end != (i < 2 ? ',' : '\0')) return std::nullopt;
                at = end + 1;
            }
            return SettingValue(point);
        }
    }
    return std::nullopt;
}

std::string settingText(const SettingValue& value) {
    return std::visit(
        [](const auto& v) -> std::string {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, bool>) return v ? "on" : "off";
            if constexpr (std::is_same_v<T, std::string>) return v;
            if constexpr (std::is_same_v<T, double>) return formatNumber(v);
            if constexpr (std::is_same_v<T, int>) return std::to_string(v);
            if constexpr (std::is_same_v<T, glm::dvec3>) {
                return formatNumber(v.x) + "," + formatNumber(v.y) + "," +
                       formatNumber(v.z);
            }
        },
        value);
}

void SettingOverrides::set(const SettingDefinition& setting, SettingValue value) {
    for (auto& [definition, given] : values_) {
        if (definition == &setting) {
            given = std::move(value);
            return;
        }
    }
    values_.emplace_back(&setting, std::move(value));
}

const SettingValue* SettingOverrides::find(std::string_view name) const {
    for (const auto& [definition, value] : values_) {
        if (definition->name == name) return &value;
    }
    return nullptr;
}

SettingOverrides SettingOverrides::merged(const SettingOverrides& later) const {
    SettingOverrides all = *this;
    for (const auto& [definition, value] : later.values_) all.set(*definition, value);
    return all;
}

int roundedImageSide(double side) {
    constexpr double kLargest = 1e9;
    if (!(side < kLargest)) return int(kLargest);
    return std::max(1, int(std::floor(side + 0.5)));
}

int keptAspectSide(int givenSide, int sceneGivenSide, int sceneOtherSide) {
    return roundedImageSide(double(givenSide) * double(sceneOtherSide) /
                            double(sceneGivenSide));
}

void SettingOverrides::applyTo(Scene& scene, Spelling spelling) const {
    auto spell = [spelling](const SettingDefinition& setting) {
        return spelling == Spelling::Flag ? setting.flag() : std::string(setting.name);
    };
    CameraSettings before = scene.camera;
    for (const SettingDefinition& setting : settingsTable()) {  // in table order
        const SettingValue* value = find(setting.name);
        if (!value) continue;
        try {
            setting.apply(scene, *value);
        } catch (const Error& e) {
            throw Error(spell(setting) + ": " + e.what());
        }
    }
    if (find("eye") || find("look-at"))
        checkView(scene.camera, spell(*findSetting("eye")),
                  spell(*findSetting("look-at")));
    bool width = find("width") != nullptr, height = find("height") != nullptr;
    if (width && !height)
        scene.camera.height =
            keptAspectSide(scene.camera.width, before.width, before.height);
    if (height && !width)
        scene.camera.width =
            keptAspectSide(scene.camera.height, before.height, before.width);
    std::optional<SettingsProblem> problem = validate(scene.camera, scene.settings);
    if (!problem) return;
    if (problem->field == SettingsField::Pixels)
        throw Error(spell(*findSetting("width")) + "/" + spell(*findSetting("height")) +
                    ": " + problem->message);
    for (const SettingDefinition& setting : settingsTable()) {
        if (setting.limits == problem->field)
            throw Error(spell(setting) + ": " + problem->message);
    }
    throw Error(problem->message);
}

std::string settingsSummaryOf(const Scene& scene) {
    static const Scene defaults;
    std::ostringstream text;
    const char* separator = "";
    for (const SettingDefinition& setting : settingsTable()) {
        std::optional<SettingValue> value = setting.current(scene);
        if (!setting.alwaysSummarized && value == setting.current(defaults)) continue;
        text << separator << setting.key() << "=";
        if (!value)
            text << "per-material";
        else if (setting.takesAuto && *value == SettingValue(0))
            text << "auto";
        else
            text << settingText(*value);
        separator = " ";
    }
    return text.str();
}

}  // namespace illum
