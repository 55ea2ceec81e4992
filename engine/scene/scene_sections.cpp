#include "engine/scene/detail/scene_sections.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/scene/detail/scene_objects.h"
#include "engine/scene/detail/text.h"
#include "engine/scene/obj_file.h"

namespace illum::detail {

// ---------------------------------------------------------------------------------------
// camera, render, fog

namespace {

// settings.h's validate() on what was read, failing at the key of the setting it names
// in the object at `value`, or at the object as a whole (the pixel count).
void failIfInvalid(const Value& value, const CameraSettings& camera,
                   const RenderSettings& settings) {
    std::optional<SettingsProblem> problem = validate(camera, settings);
    if (!problem) return;
    for (const SettingDefinition& setting : settingsTable()) {
        if (setting.limits != problem->field) continue;
        std::string key(setting.jsonKey);
        if (value.json().contains(key)) value.member(key).fail(problem->message);
    }
    value.fail(problem->message);
}

// One setting as the scene file writes it, checked as every value of the file is.
SettingValue readSetting(const SettingDefinition& setting, const Value& value) {
    switch (setting.type) {
        case SettingType::Integer:
            if (setting.takesAuto && value.json().is_string()) {
                if (value.json() != "auto")
                    value.fail("expected " + expectedValue(setting) + ", got " +
                               shortText(value.json()));
                return 0;
            }
            return readInteger(value, int(setting.min), int(setting.max));
        case SettingType::Number:
            if (setting.takesAuto && value.json().is_string()) {
                if (value.json() != "auto")
                    value.fail("expected " + expectedValue(setting) + ", got " +
                               shortText(value.json()));
                return std::string("auto");
            }
            return double(readNumber(value, Interval{setting.min, setting.max,
                                                     setting.minOpen, setting.maxOpen}));
        case SettingType::Choice: {
            std::string text = readString(value);
            std::string list;
            for (const std::string& spelling : setting.choices) {
                if (spelling == text) return text;
                list += (list.empty() ? "" : ", ") + spelling;
            }
            value.fail("unknown " + std::string(setting.what) + " '" + text +
                       "'; expected one of: " + list);
        }
        case SettingType::Switch:
            return readBool(value);
        case SettingType::Vector:
            return readDVec3(value);
    }
    value.fail("expected " + expectedValue(setting));
}

// `others`, then the table's other keys of `section`, in the order messages list them.
std::vector<std::string_view> sectionKeys(std::string_view section,
                                          std::vector<std::string_view> others) {
    for (const SettingDefinition& setting : settingsTable()) {
        if (setting.section == section &&
            std::find(others.begin(), others.end(), setting.jsonKey) == others.end())
            others.push_back(setting.jsonKey);
    }
    return others;
}

// Every setting of `section` that the object gives, applied to `scene`.
void readSettings(const ObjectReader& object, std::string_view section, Scene& scene) {
    for (const SettingDefinition& setting : settingsTable()) {
        if (setting.section != section) continue;
        if (auto value = object.find(std::string(setting.jsonKey)))
            setting.apply(scene, readSetting(setting, *value));
    }
}

void checkCameraGeometry(const Value& value, const CameraSettings& camera) {
    Vec3 forward = camera.lookAt - camera.eye;
    if (!(glm::length(forward) > 0.0f)) {
        throw SceneError(
            value.file(), childPath(value.path(), "lookAt"),
            "must differ from eye, got " + shortText(value.json()["lookAt"]));
    }
    float upLength = glm::length(camera.up);
    float sine = glm::length(glm::cross(glm::normalize(forward), camera.up)) / upLength;
    if (!(upLength > 0.0f) || !(sine > 1e-6f)) {
        std::string given = value.json().contains("up") ? shortText(value.json()["up"])
                                                        : "the default [0, 1, 0]";
        throw SceneError(
            value.file(), childPath(value.path(), "up"),
            "expected a non-zero vector not parallel to lookAt - eye, got " + given);
    }
}

}  // namespace

void readCamera(const Value& value, Scene& scene) {
    ObjectReader object(value, sectionKeys("camera", {"eye", "lookAt", "up", "fovY"}));
    CameraSettings& camera = scene.camera;
    // eye, lookAt and fovY are the settings table's; eye and lookAt are required here.
    readPosition(object.require("lookAt"), readDVec3(object.require("eye")));
    if (auto up = object.find("up")) camera.up = readVec3(*up);
    readSettings(object, "camera", scene);
    failIfInvalid(value, camera, RenderSettings{});
    checkCameraGeometry(value, camera);
}

void readRender(const Value& value, Scene& scene) {
    ObjectReader object(value, sectionKeys("render", {}));
    readSettings(object, "render", scene);
    failIfInvalid(value, CameraSettings{}, scene.settings);
}

Fog readFog(const Value& value) {
    ObjectReader object(value, {"density", "color", "background"});
    Fog fog;
    if (auto density = object.find("density"))
        fog.density = readNumber(*density, kNonNegative);
    if (auto color = object.find("color")) fog.color = readColor(*color);
    if (auto background = object.find("background"))
        fog.background = readBool(*background);
    return fog;
}

// ---------------------------------------------------------------------------------------
// lights (Lecture 07 §II)

// Lecture 07 §II.D: f_rad(d) = 1 / (a0 + a1 d + a2 d^2).
Attenuation readAttenuation(const Value& value) {
    const Json& json = value.json();
    bool valid = isNumberArray(json, 3, kNonNegative);
    if (!valid || (json[0] == 0 && json[1] == 0 && json[2] == 0)) {
        std::string zero = valid ? " (a0 = a1 = a2 = 0 would make f_rad = 1/0)" : "";
        value.fail("expected [a0, a1, a2] with a0, a1, a2 >= 0, not all zero" + zero +
                   "; got " + shortText(json));
    }
    Vec3 a = toVec3(json);
    return Attenuation{a.x, a.y, a.z};
}

namespace {

Color readIntensity(const ObjectReader& object) {
    auto intensity = object.find("intensity");
    return intensity ? readColor(*intensity) : Color(1.0f);
}

std::optional<bool> readCastShadows(const ObjectReader& object) {
    auto castShadows = object.find("castShadows");
    return castShadows ? std::optional<bool>(readBool(*castShadows)) : std::nullopt;
}

Attenuation readOptionalAttenuation(const ObjectReader& object) {
    auto attenuation = object.find("attenuation");
    return attenuation ? readAttenuation(*attenuation) : Attenuation{};
}

Light readPointLight(const Value& value, const glm::dvec3& worldOrigin) {
    ObjectReader object(value,
                        {"type", "intensity", "position", "attenuation", "castShadows"});
    PointLight light;
    light.intensity = readIntensity(object);
    light.castShadows = readCastShadows(object);
    light.position = readPosition(object.require("position"), worldOrigin);
    light.attenuation = readOptionalAttenuation(object);
    return light;
}

Light readDirectionalLight(const Value& value, const glm::dvec3& /*worldOrigin*/) {
    ObjectReader object(value, {"type", "intensity", "direction", "castShadows"});
    DirectionalLight light;
    light.intensity = readIntensity(object);
    light.castShadows = readCastShadows(object);
    light.direction = readDirection(object.require("direction"));
    return light;
}

// Lecture 07 §II.E-F: lit where V_obj . V_light >= cos(theta_e), scaled by (...)^a_e.
Light readSpotLight(const Value& value, const glm::dvec3& worldOrigin) {
    ObjectReader object(value, {"type", "intensity", "position", "axis", "cutoff",
                                "exponent", "attenuation", "castShadows"});
    SpotLight light;
    light.intensity = readIntensity(object);
    light.castShadows = readCastShadows(object);
    light.position = readPosition(object.require("position"), worldOrigin);
    light.axis = readDirection(object.require("axis"));
    float cutoffDegrees = readNumber(object.require("cutoff"), Interval{0.0, 180.0});
    light.cosCutoff = std::cos(radians(cutoffDegrees));
    if (auto exponent = object.find("exponent")) {
        light.angularExponent = readNumber(*exponent, kNonNegative);
    }
    light.attenuation = readOptionalAttenuation(object);
    return light;
}

// A strip's points and where their errors point: the scene file and `points`, or, for
// points from an OBJ, the OBJ file and the key that chose its object.
struct StripPoints {
    std::vector<Vec3> points;
    std::string file;
    std::string key;

    [[noreturn]] void fail(const std::string& message) const {
        throw SceneError(file, key, message);
    }
};

// {"file", "object"}: the path along an OBJ's line elements (obj_file.h), the file
// resolved as a mesh's and the points placed as inline ones.
StripPoints readObjStripPoints(const Value& points, const fs::path& directory,
                               const SceneFiles& files, const glm::dvec3& worldOrigin) {
    ObjectReader reference(points, {"file", "object"});
    Value file = reference.require("file");
    ObjSource source{resolveObjPath(file, directory, files), file.path(),
                     fs::path(file.json().get<std::string>()).filename().string(), files};
    std::optional<Value> object = reference.find("object");
    std::optional<std::string> objectName;
    if (object) objectName = readString(*object);
    StripPoints result{{}, source.path, object ? object->path() : points.path()};
    for (const glm::dvec3& p : readObjLinePath(source, objectName, result.key)) {
        std::optional<Vec3> position = scenePosition(p, worldOrigin);
        if (!position) {
            source.fail(
                "a vertex position does not fit in a float (about 3.4e38), "
                "measured from the camera eye");
        }
        result.points.push_back(*position);
    }
    if (result.points.size() < 2) {
        result.fail("expected line elements giving at least 2 points, got " +
                    std::to_string(result.points.size()));
    }
    return result;
}

// The points of a strip: positions [x, y, z], inline or from an OBJ; not all the same.
StripPoints readStripPoints(const Value& points, const fs::path& directory,
                            const SceneFiles& files, const glm::dvec3& worldOrigin) {
    StripPoints result{{}, points.file(), points.path()};
    if (points.json().is_object()) {
        result = readObjStripPoints(points, directory, files, worldOrigin);
    } else {
        if (!points.json().is_array() || points.json().size() < 2) {
            std::string objForm = points.json().is_array()
                                      ? ""
                                      : R"(, or {"file": "x.obj", "object": "name"})";
            points.fail("expected an array of at least 2 points [x, y, z]" + objForm +
                        ", got " + shortText(points.json()));
        }
        for (size_t i = 0; i < points.json().size(); ++i)
            result.points.push_back(readPosition(points.element(i), worldOrigin));
    }
    bool anyLength = false;
    for (const Vec3& p : result.points) anyLength = anyLength || p != result.points[0];
    if (!anyLength) result.fail("the strip has zero length: every point is the same");
    return result;
}

// A light with a shape's `samples` (1..4096 or "auto", 0) and `errorTarget`, if given.
void readShapeSampling(const ObjectReader& object, int& samples, float& errorTarget) {
    if (auto value = object.find("samples")) {
        if (value->json().is_string()) {
            if (value->json() != "auto")
                value->fail("expected a sample count in 1..4096 or \"auto\", got " +
                            shortText(value->json()));
            samples = 0;
        } else {
            samples = readInteger(*value, 1, kMaxStripSamples);
        }
    }
    if (auto target = object.find("errorTarget"))
        errorTarget = readNumber(*target, Interval{0.0, 1.0, true, true});
}

// What every emitting surface (a quad, disc or sphere light) reads alike: `intensity`,
// `twoSided` (not a sphere's), `attenuation` (by default the inverse square), `exponent`,
// the sampling and `castShadows`.
template <typename Emitter>
void readSurfaceEmission(const ObjectReader& object, Emitter& emitter) {
    emitter.intensity = readIntensity(object);
    if constexpr (requires { emitter.twoSided; }) {  // a sphere has no back
        if (auto twoSided = object.find("twoSided"))
            emitter.twoSided = readBool(*twoSided);
    }
    if (auto attenuation = object.find("attenuation"))
        emitter.attenuation = readAttenuation(*attenuation);
    if (auto exponent = object.find("exponent"))
        emitter.exponent = readNumber(*exponent, kNonNegative);
    readShapeSampling(object, emitter.samples, emitter.errorTarget);
    emitter.castShadows = readCastShadows(object);
}

// Beyond the chapter: a quad light (light.h), a parallelogram that emits.
Light readQuadLight(const Value& value, const glm::dvec3& worldOrigin) {
    ObjectReader object(
        value, {"type", "corner", "edge1", "edge2", "intensity", "twoSided",
                "attenuation", "exponent", "samples", "errorTarget", "castShadows"});
    QuadLight quad;
    quad.corner = readPosition(object.require("corner"), worldOrigin);
    quad.edge1 = readVec3(object.require("edge1"));
    Value edge2 = object.require("edge2");
    quad.edge2 = readVec3(edge2);
    float area = glm::length(glm::cross(quad.edge1, quad.edge2));
    if (!(area > 0.0f) || !std::isfinite(area))
        edge2.fail("the quad has no area: edge1 x edge2 is " +
                   std::string(area > 0.0f ? "not finite" : "0") +
                   "; expected two edges that are not parallel");
    readSurfaceEmission(object, quad);
    return quad;
}

// Beyond the chapter: a disc light (light.h).
Light readDiscLight(const Value& value, const glm::dvec3& worldOrigin) {
    ObjectReader object(
        value, {"type", "center", "normal", "radius", "intensity", "twoSided",
                "attenuation", "exponent", "samples", "errorTarget", "castShadows"});
    DiscLight disc;
    disc.center = readPosition(object.require("center"), worldOrigin);
    disc.normal = readDirection(object.require("normal"));
    disc.radius = readNumber(object.require("radius"), kPositive);
    readSurfaceEmission(object, disc);
    return disc;
}

// Beyond the chapter: a sphere light (light.h).
Light readSphereLight(const Value& value, const glm::dvec3& worldOrigin) {
    ObjectReader object(value, {"type", "center", "radius", "intensity", "attenuation",
                                "exponent", "samples", "errorTarget", "castShadows"});
    SphereLight sphere;
    sphere.center = readPosition(object.require("center"), worldOrigin);
    sphere.radius = readNumber(object.require("radius"), kPositive);
    readSurfaceEmission(object, sphere);
    return sphere;
}

// Beyond the chapter: an environment light (light.h), a sky of constant radiance, or an
// equirectangular image: "intensity": {"texture": ..., "factor": ...}, linear for an
// .exr or .hdr and sRGB otherwise unless its colorSpace says, wrapping around and
// clamped up.
Light readEnvironmentLight(const Value& value, TextureSink* sink) {
    ObjectReader object(value, {"type", "intensity", "samples", "errorTarget",
                                "castShadows", "resolution"});
    EnvironmentLight sky;
    std::optional<Value> intensity = object.find("intensity");
    if (intensity && intensity->json().is_object()) {
        if (!sink) intensity->fail("an environment image is read in a scene file only");
        const Json& json = intensity->json();
        std::string file = json.contains("texture") && json["texture"].is_string()
                               ? json["texture"].get<std::string>()
                               : std::string();
        std::string extension = lowerCase(fs::path(file).extension().string());
        TextureColorSpace space = extension == ".exr" || extension == ".hdr"
                                      ? TextureColorSpace::Linear
                                      : TextureColorSpace::Srgb;
        auto factor = [](const Value& v) { return readColor(v); };
        sky.image = readTextureTerm(*intensity, space, factor, *sink);
        if (!intensity->json().contains("wrap")) sky.image->wrapT = TextureWrap::Clamp;
        sky.intensity = sky.image->factor;
        sky.image->factor = Color(1.0f);  // the light's intensity carries it
    } else {
        sky.intensity = readIntensity(object);
    }
    if (auto resolution = object.find("resolution")) {
        if (!sky.image) resolution->fail("a resolution is for an environment image only");
        sky.resolution = readInteger(*resolution, 16, kMaxEnvironmentResolution);
    }
    readShapeSampling(object, sky.samples, sky.errorTarget);
    sky.castShadows = readCastShadows(object);
    return sky;
}

// Beyond the chapter: a strip light (light.h). Its points are positions, inline or an
// OBJ's line elements; its intensity one colour or one per point.
StripLight readStripLight(const Value& value, const fs::path& directory,
                          const SceneFiles& files, const glm::dvec3& worldOrigin) {
    ObjectReader object(value, {"type", "points", "curve", "radius", "intensity",
                                "attenuation", "samples", "errorTarget", "castShadows"});
    StripLight strip;
    strip.points =
        readStripPoints(object.require("points"), directory, files, worldOrigin).points;
    if (auto curve = object.find("curve")) {
        strip.curve =
            readChoice(*curve, "curve",
                       {std::pair{std::string_view("polyline"), StripCurve::Polyline},
                        {"smooth", StripCurve::Smooth}});
    }
    if (auto radius = object.find("radius"))
        strip.radius = readNumber(*radius, kPositive);
    if (auto intensity = object.find("intensity")) {
        const Json& json = intensity->json();
        bool perPoint = json.is_array() && !json.empty() && json[0].is_array();
        if (perPoint) {
            if (json.size() != strip.points.size()) {
                intensity->fail("expected one colour, or one per point (" +
                                std::to_string(strip.points.size()) + "), got " +
                                std::to_string(json.size()) + " colours");
            }
            strip.intensity.clear();
            for (size_t i = 0; i < json.size(); ++i)
                strip.intensity.push_back(readColor(intensity->element(i)));
        } else {
            strip.intensity = {readColor(*intensity)};
        }
    }
    strip.attenuation = readOptionalAttenuation(object);
    readShapeSampling(object, strip.samples, strip.errorTarget);
    strip.castShadows = readCastShadows(object);
    strip.path = makeStripPath(strip);
    return strip;
}

Light readLight(const Value& value, const fs::path& directory, const SceneFiles& files,
                const glm::dvec3& worldOrigin, TextureSink* sink) {
    if (!value.json().is_object()) failType(value, "an object");
    Value type =
        ObjectReader(
            value,
            {"type",     "intensity",   "position",    "direction", "axis",  "cutoff",
             "exponent", "attenuation", "castShadows", "points",    "curve", "radius",
             "samples",  "errorTarget", "corner",      "edge1",     "edge2", "twoSided",
             "center",   "normal",      "resolution"})
            .require("type");
    using Reader = Light (*)(const Value&, const glm::dvec3&);
    Reader reader =
        readChoice(type, "light type",
                   {std::pair{std::string_view("point"), Reader(readPointLight)},
                    {"directional", Reader(readDirectionalLight)},
                    {"spot", Reader(readSpotLight)},
                    {"strip", Reader(nullptr)},
                    {"quad", Reader(readQuadLight)},
                    {"disc", Reader(readDiscLight)},
                    {"sphere", Reader(readSphereLight)},
                    {"environment", Reader(nullptr)}});
    if (reader == nullptr)
        return type.json() == "strip"
                   ? Light(readStripLight(value, directory, files, worldOrigin))
                   : readEnvironmentLight(value, sink);
    return reader(value, worldOrigin);
}

}  // namespace

// Rays that miss everything see the environment lights' sky (their radiance summed) in
// place of the background; a file that gives both is warned.
void seeTheSky(Scene& scene, bool backgroundGiven, const std::string& file) {
    std::optional<Color> sky;
    for (const Light& light : scene.lights) {
        if (const auto* environment = std::get_if<EnvironmentLight>(&light))
            sky = sky.value_or(Color(0.0f)) +
                  (environment->image ? Color(0.0f) : environment->intensity);
    }
    if (!sky) return;
    if (backgroundGiven)
        scene.warnings.push_back(file +
                                 ": background: not used: rays that miss everything see "
                                 "the environment light's sky");
    scene.background = *sky;
}

void readLights(const Value& value, const fs::path& directory, const SceneFiles& files,
                const glm::dvec3& worldOrigin, std::vector<Light>& lights,
                TextureSink* sink) {
    if (!value.json().is_array()) failType(value, "an array of lights");
    for (size_t i = 0; i < value.json().size(); ++i)
        lights.push_back(
            readLight(value.element(i), directory, files, worldOrigin, sink));
}

// ---------------------------------------------------------------------------------------
// materials (Lecture 07 §IV-V)

// A uniaxial crystal's three keys, which come together: ordinaryIndex (instead of
// refractiveIndex), extraordinaryIndex and opticAxis.
void readBirefringence(const Value& value, const ObjectReader& object,
                       Material& material) {
    const char* keys[] = {"ordinaryIndex", "extraordinaryIndex", "opticAxis"};
    std::optional<Value> values[3];
    for (int i = 0; i < 3; ++i) values[i] = object.find(keys[i]);
    if (!values[0] && !values[1] && !values[2]) return;
    for (int i = 0; i < 3; ++i) {
        if (values[i]) continue;
        throw SceneError(value.file(), childPath(value.path(), keys[i]),
                         "missing: a birefringent material needs ordinaryIndex, "
                         "extraordinaryIndex and opticAxis together");
    }
    if (auto index = object.find("refractiveIndex")) {
        index->fail(
            "a birefringent material's index is its ordinaryIndex; give one, not both");
    }
    const Interval kIndex{0.0, 100.0, true, false};
    material.refractiveIndex = readNumber(*values[0], kIndex);
    material.extraordinaryIndex = readNumber(*values[1], kIndex);
    material.opticAxis = readDirection(*values[2]);
}

namespace {

// A colour term of a material, or {"texture": ...} (its factor the material's constant).
Color readColorTerm(const Value& value, TextureSink* sink,
                    std::optional<TextureBinding>& binding) {
    if (!value.json().is_object()) return readColor(value);
    if (!sink) value.fail("textures are read in a scene file's materials only");
    auto factor = [](const Value& v) { return readColor(v); };
    binding = readTextureTerm(value, TextureColorSpace::Srgb, factor, *sink);
    return binding->factor;
}

// The same for a number: its texture's channel 0, linear unless told.
float readNumberTerm(const Value& value, const Interval& interval, TextureSink* sink,
                     std::optional<TextureBinding>& binding) {
    if (!value.json().is_object()) return readNumber(value, interval);
    if (!sink) value.fail("textures are read in a scene file's materials only");
    auto factor = [&](const Value& v) { return readNumber(v, interval); };
    binding = readTextureTerm(value, TextureColorSpace::Linear, factor, *sink);
    return binding->factor.r;
}

}  // namespace

Material readMaterial(const Value& value, const std::string& name, TextureSink* sink) {
    ObjectReader object(
        value, withSurfaceMapKeys({"ambient", "diffuse", "specular", "shininess",
                                   "emission", "specularForm", "transparency",
                                   "refractiveIndex", "transmissionFilter", "thin",
                                   "reflectance", "fresnel", "ordinaryIndex",
                                   "extraordinaryIndex", "opticAxis", "emitsLight"}));
    Material material;
    material.name = name;
    MaterialTextures textures;
    if (auto v = object.find("ambient"))
        material.ambient = readColorTerm(*v, sink, textures.ambient);
    if (auto v = object.find("diffuse"))
        material.diffuse = readColorTerm(*v, sink, textures.diffuse);
    if (auto v = object.find("specular"))
        material.specular = readColorTerm(*v, sink, textures.specular);
    if (auto v = object.find("shininess"))
        material.shininess = readNumberTerm(*v, Interval{1.0}, sink, textures.shininess);
    if (auto v = object.find("emission"))
        material.emission = readColorTerm(*v, sink, textures.emission);
    if (auto v = object.find("specularForm"))
        material.specularForm = readNamed<SpecularForm>(*v);
    if (auto v = object.find("transparency"))
        material.transparency = readNumberTerm(*v, kUnit, sink, textures.transparency);
    readSurfaceMaps(object, sink, textures);
    if (sink) attachTextures(material, std::move(textures), sink->materialTextures);
    if (auto v = object.find("refractiveIndex")) {
        material.refractiveIndex = readNumber(*v, Interval{0.0, 100.0, true, false});
    }
    readBirefringence(value, object, material);
    if (auto v = object.find("transmissionFilter")) {
        material.transmissionFilter = readColor(*v, kUnit);
    }
    if (auto v = object.find("thin")) material.thin = readBool(*v);
    if (auto v = object.find("reflectance")) material.reflectance = readColor(*v, kUnit);
    if (auto v = object.find("fresnel")) material.fresnel = readNamed<FresnelMode>(*v);
    if (auto v = object.find("emitsLight")) {
        material.emitsLight = readBool(*v);
        if (*material.emitsLight && !(std::max({material.emission.r, material.emission.g,
                                                material.emission.b}) > 0.0f))
            v->fail(
                "a mesh light with no emitting triangles: emitsLight needs an "
                "emission above 0");
    }
    return material;
}

std::vector<Material> readMaterials(const std::optional<Value>& value,
                                    TextureSink* sink) {
    std::vector<Material> materials{Material{"default"}};
    if (!value) return materials;
    if (!value->json().is_object())
        failType(*value, "an object mapping names to materials");
    for (const auto& item : value->json().items()) {
        const std::string& name = item.key();
        Value member = value->member(name);
        if (name == "comment") {
            if (!member.json().is_string()) failType(member, "a string");
        } else if (name.empty()) {
            value->fail("a material name must not be empty, got \"\"");
        } else if (name == "default") {
            materials[0] = readMaterial(member, name, sink);
        } else {
            materials.push_back(readMaterial(member, name, sink));
        }
    }
    return materials;
}

std::string reflectanceAboveOne(const Color& color, float transparency) {
    float largest = std::max({color.r, color.g, color.b});
    float weight = 1.0f - std::clamp(transparency, 0.0f, 1.0f);
    if (!(largest * weight > 1.0f)) return "";
    char text[96];
    if (weight < 1.0f) {
        std::snprintf(text, sizeof text, "once weighted by 1 - K_t (%g x %g = %g)",
                      double(largest), double(weight), double(largest * weight));
    } else {
        std::snprintf(text, sizeof text, "(%g)", double(largest));
    }
    return std::string("a component above 1 ") + text +
           "; reflectances are 0..1, not 0..255";
}

void warnOfReflectancesAboveOne(const Material& material, const std::string& where,
                                std::vector<std::string>& warnings) {
    for (auto [key, color] :
         {std::pair{"ambient", material.ambient}, std::pair{"diffuse", material.diffuse},
          std::pair{"specular", material.specular}}) {
        std::string problem = reflectanceAboveOne(color, material.transparency);
        if (!problem.empty()) warnings.push_back(where + "." + key + ": " + problem);
    }
}

}  // namespace illum::detail
