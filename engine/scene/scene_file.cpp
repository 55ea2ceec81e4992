#include "engine/scene/scene_file.h"

#include <algorithm>
#include <cstdint>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <initializer_list>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/core/error.h"
#include "engine/scene/obj_file.h"
#include "engine/scene/scene_file_internal.h"
#include "engine/scene/settings.h"

namespace illum {
namespace {

using Json = nlohmann::ordered_json;  // keeps "materials" in file order

constexpr int kMaxSegments = 4096;
// All the triangles of a scene together (meshes, tessellated spheres, quads, boxes,
// checkerboards): without it a few hundred bytes of scene could ask for gigabytes.
constexpr uint64_t kMaxSceneTriangles = uint64_t(1) << 25;  // 33,554,432

// ---------------------------------------------------------------------------------------
// JSON values with their place in the file, and the errors that name it.

class Value {
  public:
    Value(const Json& json, std::string path, const std::string& file)
        : json_(&json), path_(std::move(path)), file_(&file) {}

    const Json& json() const { return *json_; }
    const std::string& path() const { return path_; }
    const std::string& file() const { return *file_; }

    Value member(const std::string& key) const {
        return {json_->at(key), childPath(path_, key), *file_};
    }
    Value element(size_t index) const {
        return {(*json_)[index], path_ + "[" + std::to_string(index) + "]", *file_};
    }

    [[noreturn]] void fail(const std::string& message) const {
        throw SceneError(*file_, path_, message);
    }

  private:
    const Json* json_;
    std::string path_;
    const std::string* file_;
};

std::string describeType(const Json& json) {
    switch (json.type()) {
        case Json::value_t::null:
            return "null";
        case Json::value_t::object:
            return "an object";
        case Json::value_t::array:
            return "an array";
        case Json::value_t::string:
            return "a string";
        case Json::value_t::boolean:
            return "a boolean";
        case Json::value_t::discarded:
            return "nothing";
        default:
            return "a number";
    }
}

// The value as written, shortened for messages.
std::string shortText(const Json& json) {
    std::string text = json.dump();
    return text.size() <= 60 ? text : text.substr(0, 57) + "...";
}

[[noreturn]] void failType(const Value& value, const std::string& expected) {
    value.fail("expected " + expected + ", got " + describeType(value.json()));
}

std::string joinNames(const std::vector<std::string_view>& names) {
    std::string text;
    for (std::string_view name : names)
        text += (text.empty() ? "" : ", ") + std::string(name);
    return text;
}

// A JSON object whose keys are checked against the allowed ones ("comment" always
// allowed).
class ObjectReader {
  public:
    ObjectReader(const Value& value, std::vector<std::string_view> keys)
        : value_(value), keys_(std::move(keys)) {
        if (!value.json().is_object()) failType(value, "an object");
        keys_.push_back("comment");
        for (const auto& item : value.json().items()) checkKey(item.key());
    }

    std::optional<Value> find(const std::string& key) const {
        if (!value_.json().contains(key)) return std::nullopt;
        return value_.member(key);
    }

    Value require(const std::string& key) const {
        if (!value_.json().contains(key)) {
            throw SceneError(value_.file(), childPath(value_.path(), key),
                             "missing required field");
        }
        return value_.member(key);
    }

  private:
    void checkKey(const std::string& key) const {
        Value member = value_.member(key);
        if (key == "comment") {
            if (!member.json().is_string()) failType(member, "a string");
            return;
        }
        if (std::find(keys_.begin(), keys_.end(), key) == keys_.end()) {
            member.fail("unknown key '" + key +
                        "'; expected one of: " + joinNames(keys_));
        }
    }

    Value value_;
    std::vector<std::string_view> keys_;
};

// ---------------------------------------------------------------------------------------
// Readers of single values. Numbers are checked as doubles before any conversion.

struct Interval {
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool minOpen = false;
    bool maxOpen = false;

    bool contains(double x) const {
        return (minOpen ? x > min : x >= min) && (maxOpen ? x < max : x <= max);
    }
    // "in (0, 180)" or ">= 0"
    std::string describe() const {
        if (std::isinf(max)) return (minOpen ? "> " : ">= ") + formatNumber(min);
        return std::string(minOpen ? "in (" : "in [") + formatNumber(min) + ", " +
               formatNumber(max) + (maxOpen ? ")" : "]");
    }

    static std::string formatNumber(double x) {
        bool integral = x == std::floor(x) && std::abs(x) < 1e15;
        return integral ? std::to_string((long long)x) : Json(x).dump();
    }
};

const Interval kAnyFinite{};
const Interval kNonNegative{0.0};
const Interval kPositive{0.0, std::numeric_limits<double>::infinity(), true};
const Interval kUnit{0.0, 1.0};

// Finite and representable as a float.
bool isFiniteFloat(double x) {
    return std::isfinite(x) && std::abs(x) <= double(std::numeric_limits<float>::max());
}

bool isNumberIn(const Json& json, const Interval& interval) {
    return json.is_number() && isFiniteFloat(json.get<double>()) &&
           interval.contains(json.get<double>());
}

float readNumber(const Value& value, const Interval& interval = kAnyFinite) {
    if (!value.json().is_number()) failType(value, "a number");
    double x = value.json().get<double>();
    if (!isFiniteFloat(x))
        value.fail("expected a finite number, got " + shortText(value.json()));
    if (!interval.contains(x)) {
        value.fail("expected a number " + interval.describe() + ", got " +
                   shortText(value.json()));
    }
    return float(x);
}

int readInteger(const Value& value, int min, int max) {
    if (!value.json().is_number()) failType(value, "an integer");
    double x = value.json().get<double>();
    if (!std::isfinite(x) || x != std::floor(x) || x < min || x > max) {
        value.fail("expected an integer in " + std::to_string(min) + ".." +
                   std::to_string(max) + ", got " + shortText(value.json()));
    }
    return int(x);
}

bool readBool(const Value& value) {
    if (!value.json().is_boolean()) failType(value, "a boolean");
    return value.json().get<bool>();
}

std::string readString(const Value& value) {
    if (!value.json().is_string()) failType(value, "a string");
    return value.json().get<std::string>();
}

bool isNumberArray(const Json& json, size_t size, const Interval& interval) {
    if (!json.is_array() || json.size() != size) return false;
    return std::all_of(json.begin(), json.end(),
                       [&](const Json& x) { return isNumberIn(x, interval); });
}

Vec3 toVec3(const Json& json) {
    return {json[0].get<float>(), json[1].get<float>(), json[2].get<float>()};
}

glm::dvec3 readDVec3(const Value& value) {
    if (!isNumberArray(value.json(), 3, kAnyFinite)) {
        value.fail("expected [x, y, z] of finite numbers, got " +
                   shortText(value.json()));
    }
    const Json& json = value.json();
    return {json[0].get<double>(), json[1].get<double>(), json[2].get<double>()};
}

Vec3 readVec3(const Value& value) { return Vec3(readDVec3(value)); }

// A position in the file (world space), stored relative to `worldOrigin` (scene space):
// subtracted in double, rounded to float once.
Vec3 readPosition(const Value& value, const glm::dvec3& worldOrigin) {
    glm::dvec3 relative = readDVec3(value) - worldOrigin;
    if (!isFiniteFloat(relative.x) || !isFiniteFloat(relative.y) ||
        !isFiniteFloat(relative.z)) {
        value.fail("expected a position within about 3.4e38 of the camera eye, got " +
                   shortText(value.json()));
    }
    return Vec3(relative);
}

Vec3 readDirection(const Value& value) {
    Vec3 direction = readVec3(value);
    float length = glm::length(direction);
    if (!(length > 0.0f) || !std::isfinite(length)) {
        value.fail("expected a non-zero direction [x, y, z], got " +
                   shortText(value.json()));
    }
    return direction / length;
}

// A colour is [r, g, b] or one number (grey), each component in `interval`.
Color readColor(const Value& value, const Interval& interval = kNonNegative) {
    const Json& json = value.json();
    if (isNumberIn(json, interval)) return Color(json.get<float>());
    if (isNumberArray(json, 3, interval)) return toVec3(json);
    value.fail("expected a colour: [r, g, b] or one number, each " + interval.describe() +
               "; got " + shortText(json));
}

template <typename Enum>
Enum readChoice(const Value& value, const char* what,
                std::initializer_list<std::pair<std::string_view, Enum>> choices) {
    std::string text = readString(value);
    std::vector<std::string_view> names;
    for (const auto& [name, choice] : choices) {
        if (name == text) return choice;
        names.push_back(name);
    }
    value.fail("unknown " + std::string(what) + " '" + text +
               "'; expected one of: " + joinNames(names));
}

// A name from settings.h's table for Enum.
template <typename Enum>
Enum readNamed(const Value& value) {
    std::string text = readString(value);
    if (std::optional<Enum> parsed = parseName<Enum>(text)) return *parsed;
    value.fail("unknown " + std::string(EnumNames<Enum>::kWhat) + " '" + text +
               "'; expected one of: " + nameList<Enum>());
}

// settings.h's validate() on what was read, failing at the field it names.
void failIfInvalid(const Value& value, const CameraSettings& camera,
                   const RenderSettings& settings) {
    std::optional<SettingsProblem> problem = validate(camera, settings);
    if (!problem) return;
    // The key in the object at `value`; the camera as a whole for the pixel count.
    constexpr SettingsFieldNames kKeys{"width", "height", "", "spp", "maxDepth"};
    const char* key = fieldName(problem->field, kKeys);
    if (*key && value.json().contains(key)) value.member(key).fail(problem->message);
    value.fail(problem->message);
}

// ---------------------------------------------------------------------------------------
// camera, render, fog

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

// The camera in scene space (eye at the origin); `worldEye` gets the eye as written.
CameraSettings readCamera(const Value& value, glm::dvec3& worldEye) {
    ObjectReader object(value, {"eye", "lookAt", "up", "fovY", "width", "height"});
    CameraSettings camera;
    worldEye = readDVec3(object.require("eye"));
    camera.eye = Vec3(0.0f);
    camera.lookAt = readPosition(object.require("lookAt"), worldEye);
    if (auto up = object.find("up")) camera.up = readVec3(*up);
    if (auto fovY = object.find("fovY")) {
        camera.fovYDegrees = readNumber(*fovY, Interval{0.0, 180.0, true, true});
    }
    if (auto width = object.find("width"))
        camera.width = readInteger(*width, 1, kMaxImageSide);
    if (auto height = object.find("height")) {
        camera.height = readInteger(*height, 1, kMaxImageSide);
    }
    failIfInvalid(value, camera, RenderSettings{});
    checkCameraGeometry(value, camera);
    return camera;
}

RenderSettings readRender(const Value& value) {
    ObjectReader object(value,
                        {"spp", "shading", "specular", "transparency", "maxDepth", "bvh"});
    RenderSettings settings;
    if (auto spp = object.find("spp")) {
        settings.samplesPerPixel = readInteger(*spp, 1, kMaxSamplesPerPixel);
    }
    if (auto shading = object.find("shading")) settings.shading = readNamed<ShadingMode>(*shading);
    if (auto specular = object.find("specular")) {
        settings.overrideSpecular = true;
        settings.specular = readNamed<SpecularForm>(*specular);
    }
    if (auto transparency = object.find("transparency")) {
        settings.transparency = readNamed<TransparencyModel>(*transparency);
    }
    if (auto maxDepth = object.find("maxDepth"))
        settings.maxDepth = readInteger(*maxDepth, 0, kMaxDepthLimit);
    if (auto bvh = object.find("bvh")) settings.bvh = readNamed<BvhLayout>(*bvh);
    failIfInvalid(value, CameraSettings{}, settings);
    return settings;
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

Color readIntensity(const ObjectReader& object) {
    auto intensity = object.find("intensity");
    return intensity ? readColor(*intensity) : Color(1.0f);
}

Attenuation readOptionalAttenuation(const ObjectReader& object) {
    auto attenuation = object.find("attenuation");
    return attenuation ? readAttenuation(*attenuation) : Attenuation{};
}

Light readPointLight(const Value& value, const glm::dvec3& worldOrigin) {
    ObjectReader object(value, {"type", "intensity", "position", "attenuation"});
    PointLight light;
    light.intensity = readIntensity(object);
    light.position = readPosition(object.require("position"), worldOrigin);
    light.attenuation = readOptionalAttenuation(object);
    return light;
}

Light readDirectionalLight(const Value& value, const glm::dvec3& /*worldOrigin*/) {
    ObjectReader object(value, {"type", "intensity", "direction"});
    DirectionalLight light;
    light.intensity = readIntensity(object);
    light.direction = readDirection(object.require("direction"));
    return light;
}

// Lecture 07 §II.E-F: lit where V_obj . V_light >= cos(theta_e), scaled by (...)^a_e.
Light readSpotLight(const Value& value, const glm::dvec3& worldOrigin) {
    ObjectReader object(value, {"type", "intensity", "position", "axis", "cutoff",
                                "exponent", "attenuation"});
    SpotLight light;
    light.intensity = readIntensity(object);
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

Light readLight(const Value& value, const glm::dvec3& worldOrigin) {
    if (!value.json().is_object()) failType(value, "an object");
    Value type = ObjectReader(value, {"type", "intensity", "position", "direction",
                                      "axis", "cutoff", "exponent", "attenuation"})
                     .require("type");
    using Reader = Light (*)(const Value&, const glm::dvec3&);
    Reader reader =
        readChoice(type, "light type",
                   {std::pair{std::string_view("point"), Reader(readPointLight)},
                    {"directional", Reader(readDirectionalLight)},
                    {"spot", Reader(readSpotLight)}});
    return reader(value, worldOrigin);
}

// Positions relative to `worldOrigin`; directions as written.
std::vector<Light> readLights(const Value& value, const glm::dvec3& worldOrigin) {
    if (!value.json().is_array()) failType(value, "an array of lights");
    std::vector<Light> lights;
    for (size_t i = 0; i < value.json().size(); ++i)
        lights.push_back(readLight(value.element(i), worldOrigin));
    return lights;
}

// ---------------------------------------------------------------------------------------
// materials (Lecture 07 §IV-V)

Material readMaterial(const Value& value, const std::string& name) {
    ObjectReader object(
        value, {"ambient", "diffuse", "specular", "shininess", "emission", "specularForm",
                "transparency", "refractiveIndex", "transmissionFilter", "thin"});
    Material material;
    material.name = name;
    if (auto v = object.find("ambient")) material.ambient = readColor(*v);
    if (auto v = object.find("diffuse")) material.diffuse = readColor(*v);
    if (auto v = object.find("specular")) material.specular = readColor(*v);
    if (auto v = object.find("shininess"))
        material.shininess = readNumber(*v, Interval{1.0});
    if (auto v = object.find("emission")) material.emission = readColor(*v);
    if (auto v = object.find("specularForm"))
        material.specularForm = readNamed<SpecularForm>(*v);
    if (auto v = object.find("transparency"))
        material.transparency = readNumber(*v, kUnit);
    if (auto v = object.find("refractiveIndex")) {
        material.refractiveIndex = readNumber(*v, Interval{0.0, 100.0, true, false});
    }
    if (auto v = object.find("transmissionFilter")) {
        material.transmissionFilter = readColor(*v, kUnit);
    }
    if (auto v = object.find("thin")) material.thin = readBool(*v);
    return material;
}

// materials[0] is the built-in "default"; a file's "default" replaces its values.
std::vector<Material> readMaterials(const std::optional<Value>& value) {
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
            materials[0] = readMaterial(member, name);
        } else {
            materials.push_back(readMaterial(member, name));
        }
    }
    return materials;
}

// ---------------------------------------------------------------------------------------
// transforms

// A `transform` as written, in double (math/transform.h's Transform is float): a
// translation far from the origin then cancels against the camera eye almost exactly.
struct ObjectTransform {
    glm::dvec3 translate{0.0};
    glm::dvec3 rotateDegrees{0.0};  // about x, then y, then z
    glm::dvec3 scale{1.0};
};

// worldFromObject = T * Rz * Ry * Rx * S, as math/transform.cpp, in double.
glm::dmat4 worldFromObject(const ObjectTransform& transform) {
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), transform.translate);
    const glm::dvec3 angles = glm::radians(transform.rotateDegrees);
    m = glm::rotate(m, angles.z, glm::dvec3(0, 0, 1));
    m = glm::rotate(m, angles.y, glm::dvec3(0, 1, 0));
    m = glm::rotate(m, angles.x, glm::dvec3(1, 0, 0));
    return glm::scale(m, transform.scale);
}

glm::dvec3 readScale(const Value& value) {
    const Json& json = value.json();
    auto nonZero = [](const Json& x) { return x.is_number() && x.get<double>() != 0.0; };
    if (isNumberIn(json, kAnyFinite) && nonZero(json))
        return glm::dvec3(json.get<double>());
    if (isNumberArray(json, 3, kAnyFinite) &&
        std::all_of(json.begin(), json.end(), nonZero)) {
        return readDVec3(value);
    }
    value.fail(
        "expected a non-zero number or [x, y, z] of non-zero finite numbers, got " +
        shortText(json));
}

ObjectTransform readTransform(const Value& value) {
    ObjectReader object(value, {"translate", "rotate", "scale"});
    ObjectTransform transform;
    if (auto v = object.find("translate")) transform.translate = readDVec3(*v);
    if (auto v = object.find("rotate")) transform.rotateDegrees = readDVec3(*v);
    if (auto v = object.find("scale")) transform.scale = readScale(*v);
    return transform;
}

// ---------------------------------------------------------------------------------------
// objects

struct SceneContext {
    fs::path directory;                           // mesh paths are relative to it
    std::map<std::string, uint32_t> materialIds;  // the scene file's own materials
    glm::dvec3 worldOrigin{0.0};                  // Scene::worldOrigin, the camera eye
};

uint32_t readMaterialId(const Value& value, const SceneContext& context) {
    std::string name = readString(value);
    auto found = context.materialIds.find(name);
    if (found != context.materialIds.end()) return found->second;
    std::vector<std::string> known;
    for (const auto& [knownName, id] : context.materialIds) known.push_back(knownName);
    value.fail("unknown material '" + name +
               "'; known materials: " + listWithLimit(known, 20));
}

// Whether an object type takes "material" (one name) or not (the checkerboard's two).
enum class MaterialKey { One, None };

std::vector<std::string_view> objectKeys(MaterialKey material,
                                         std::initializer_list<std::string_view> extra) {
    std::vector<std::string_view> keys = {"type"};
    if (material == MaterialKey::One) keys.push_back("material");
    keys.insert(keys.end(), {"name", "transform", "thin"});
    keys.insert(keys.end(), extra);
    return keys;
}

// Reads the keys every object has; `extra` are the type's own.
struct ObjectCommon {
    ObjectCommon(const Value& value, const SceneContext& context,
                 std::initializer_list<std::string_view> extra,
                 MaterialKey material = MaterialKey::One)
        : value(value), object(value, objectKeys(material, extra)) {
        if (auto v = object.find("material")) materialId = readMaterialId(*v, context);
        if (auto v = object.find("name")) name = readString(*v);
        if (auto v = object.find("transform")) transform = readTransform(*v);
        if (auto v = object.find("thin")) thin = readBool(*v);
        sceneFromObject = glm::translate(glm::dmat4(1.0), -context.worldOrigin) *
                          worldFromObject(transform);
    }

    Value value;
    ObjectReader object;
    std::optional<uint32_t> materialId;
    std::optional<std::string> name;
    ObjectTransform transform;
    std::optional<bool> thin;  // TriangleMesh::thin, AnalyticSphere::thin
    // Object space to scene space (world space minus Scene::worldOrigin), in double.
    glm::dmat4 sceneFromObject{1.0};
};

// Refuses, before they are made, `adding` more triangles than the scene has room for.
void checkTriangleBudget(const Value& value, const Scene& scene, uint64_t adding) {
    const uint64_t total = uint64_t(scene.triangleCount()) + adding;
    if (total > kMaxSceneTriangles) {
        value.fail("the scene would have " + std::to_string(total) +
                   " triangles; the limit is " + std::to_string(kMaxSceneTriangles));
    }
}

// `mesh` is in object space; `objectFromMesh` places it there (a primitive's centre).
void addMesh(TriangleMesh mesh, const ObjectCommon& common,
             const std::string& defaultName, Scene& scene,
             const glm::dmat4& objectFromMesh = glm::dmat4(1.0)) {
    mesh.name = common.name.value_or(defaultName);
    mesh.thin = common.thin;
    checkTriangleBudget(common.value, scene, mesh.triangleCount());
    if (!transformMesh(mesh, common.sceneFromObject * objectFromMesh)) {
        common.value.fail(
            "a transformed vertex position does not fit in a float (about 3.4e38), "
            "measured from the camera eye");
    }
    scene.meshes.push_back(std::move(mesh));
}

std::string resolveMeshPath(const Value& file, const SceneContext& context) {
    std::string name = readString(file);
    std::string lower = lowerCase(name);
    if (!endsWith(lower, ".obj") && !endsWith(lower, ".obj.gz")) {
        file.fail("expected a .obj or .obj.gz file, got '" + name + "'");
    }
    fs::path path =
        fs::path(name).is_absolute() ? fs::path(name) : context.directory / name;
    if (std::string problem = fileProblem(path.string()); !problem.empty()) {
        file.fail("cannot open mesh file '" + path.string() + "': " + problem);
    }
    return path.string();
}

void readMeshObject(const Value& value, const SceneContext& context, Scene& scene) {
    ObjectCommon common(value, context, {"file"});
    Value file = common.object.require("file");
    ObjSource source{resolveMeshPath(file, context), file.path(),
                     fs::path(file.json().get<std::string>()).filename().string()};
    loadObjMesh(source, common.sceneFromObject, common.materialId, common.name, scene);
    scene.meshes.back().thin = common.thin;  // loadObjMesh adds one mesh
    checkTriangleBudget(common.value, scene, 0);  // the OBJ itself is bounded by its size
}

struct SphereShape {
    glm::dvec3 center{0.0};  // object space
    float radius = 1.0f;
};

SphereShape readSphereShape(const ObjectCommon& common) {
    SphereShape sphere;
    if (auto v = common.object.find("center")) sphere.center = readDVec3(*v);
    if (auto v = common.object.find("radius")) sphere.radius = readNumber(*v, kPositive);
    return sphere;
}

void readSphereObject(const Value& value, const SceneContext& context, Scene& scene) {
    ObjectCommon common(value, context, {"center", "radius"});
    SphereShape shape = readSphereShape(common);
    glm::dvec3 scale = glm::abs(common.transform.scale);
    double largest = std::max({scale.x, scale.y, scale.z});
    if (largest - std::min({scale.x, scale.y, scale.z}) > 1e-6 * largest) {
        Value scaleValue = common.object.require("transform").member("scale");
        scaleValue.fail(
            "a sphere needs a uniform scale (one number or three equal ones), got " +
            shortText(scaleValue.json()));
    }
    AnalyticSphere sphere;
    sphere.name = common.name.value_or("sphere " + value.path());
    glm::dvec3 center(common.sceneFromObject * glm::dvec4(shape.center, 1.0));
    if (!isFiniteFloat(center.x) || !isFiniteFloat(center.y) ||
        !isFiniteFloat(center.z) || !isFiniteFloat(shape.radius * scale.x)) {
        value.fail(
            "the transformed sphere does not fit in a float (about 3.4e38), measured "
            "from the camera eye");
    }
    sphere.center = Vec3(center);
    sphere.radius = float(shape.radius * scale.x);
    sphere.materialId = common.materialId.value_or(0);
    sphere.thin = common.thin;
    scene.spheres.push_back(sphere);
}

void readTessellatedSphereObject(const Value& value, const SceneContext& context,
                                 Scene& scene) {
    ObjectCommon common(value, context, {"center", "radius", "segments"});
    SphereShape shape = readSphereShape(common);
    int segments = 32;
    if (auto v = common.object.find("segments"))
        segments = readInteger(*v, 3, kMaxSegments);
    const uint64_t rings = uint64_t(std::max(segments / 2, 2));  // as tessellateSphere
    checkTriangleBudget(value, scene, 2 * uint64_t(segments) * (rings - 1));
    // Tessellated around the object's origin; the centre goes into the double transform.
    addMesh(tessellateSphere(Vec3(0.0f), shape.radius, segments,
                             common.materialId.value_or(0)),
            common, "tessellatedSphere " + value.path(), scene,
            glm::translate(glm::dmat4(1.0), shape.center));
}

Vec2 readSize2(const Value& value) {
    if (!isNumberArray(value.json(), 2, kPositive)) {
        value.fail("expected [width, depth] of numbers > 0, got " +
                   shortText(value.json()));
    }
    return {value.json()[0].get<float>(), value.json()[1].get<float>()};
}

void readQuadObject(const Value& value, const SceneContext& context, Scene& scene) {
    ObjectCommon common(value, context, {"size"});
    Vec2 size(1.0f);
    if (auto v = common.object.find("size")) size = readSize2(*v);
    addMesh(makeQuad(size, common.materialId.value_or(0)), common, "quad " + value.path(),
            scene);
}

void readBoxObject(const Value& value, const SceneContext& context, Scene& scene) {
    ObjectCommon common(value, context, {"size"});
    Vec3 size(1.0f);
    if (auto v = common.object.find("size")) {
        if (!isNumberArray(v->json(), 3, kPositive)) {
            v->fail("expected [x, y, z] of numbers > 0, got " + shortText(v->json()));
        }
        size = toVec3(v->json());
    }
    addMesh(makeBox(size, common.materialId.value_or(0)), common, "box " + value.path(),
            scene);
}

glm::ivec2 readDivisions(const Value& value) {
    const Json& json = value.json();
    auto isDivision = [](const Json& x) {
        return isNumberIn(x, Interval{1.0, 1024.0}) &&
               x.get<double>() == std::floor(x.get<double>());
    };
    if (!json.is_array() || json.size() != 2 || !isDivision(json[0]) ||
        !isDivision(json[1])) {
        value.fail("expected [nx, nz] of integers in 1..1024, got " + shortText(json));
    }
    return {int(json[0].get<double>()), int(json[1].get<double>())};
}

// Two names from `materials`: cells with i + k even, then odd.
std::pair<uint32_t, uint32_t> readMaterialPair(const Value& value,
                                               const SceneContext& context) {
    if (!value.json().is_array() || value.json().size() != 2) {
        value.fail("expected [nameA, nameB]: two material names, got " +
                   shortText(value.json()));
    }
    return {readMaterialId(value.element(0), context),
            readMaterialId(value.element(1), context)};
}

void readCheckerboardObject(const Value& value, const SceneContext& context,
                            Scene& scene) {
    if (value.json().contains("material")) {
        value.member("material")
            .fail("a checkerboard has two materials: use \"materials\": [nameA, nameB]");
    }
    ObjectCommon common(value, context, {"size", "divisions", "materials"},
                        MaterialKey::None);
    Vec2 size(1.0f);
    if (auto v = common.object.find("size")) size = readSize2(*v);
    glm::ivec2 divisions(8);
    if (auto v = common.object.find("divisions")) divisions = readDivisions(*v);
    checkTriangleBudget(value, scene, 2 * uint64_t(divisions.x) * uint64_t(divisions.y));
    auto [materialA, materialB] =
        readMaterialPair(common.object.require("materials"), context);
    addMesh(makeCheckerboard(size, divisions, materialA, materialB), common,
            "checkerboard " + value.path(), scene);
}

void readObject(const Value& value, const SceneContext& context, Scene& scene) {
    if (!value.json().is_object()) failType(value, "an object");
    if (!value.json().contains("type")) {
        throw SceneError(value.file(), childPath(value.path(), "type"),
                         "missing required field");
    }
    using Reader = void (*)(const Value&, const SceneContext&, Scene&);
    Reader reader =
        readChoice(value.member("type"), "object type",
                   {std::pair{std::string_view("mesh"), Reader(readMeshObject)},
                    {"sphere", Reader(readSphereObject)},
                    {"tessellatedSphere", Reader(readTessellatedSphereObject)},
                    {"quad", Reader(readQuadObject)},
                    {"plane", Reader(readQuadObject)},
                    {"box", Reader(readBoxObject)},
                    {"checkerboard", Reader(readCheckerboardObject)}});
    reader(value, context, scene);
}

void readObjects(const Value& value, const SceneContext& context, Scene& scene) {
    if (!value.json().is_array()) failType(value, "an array of objects");
    for (size_t i = 0; i < value.json().size(); ++i)
        readObject(value.element(i), context, scene);
}

// ---------------------------------------------------------------------------------------
// the whole file

std::string fnv1a64(std::string_view bytes) {
    uint64_t hash = 14695981039346656037ull;
    for (unsigned char byte : bytes) hash = (hash ^ byte) * 1099511628211ull;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", (unsigned long long)hash);
    return std::string("fnv1a64:") + hex;
}

// nlohmann keeps one of two equal keys silently; this parser callback refuses them.
class DuplicateKeyCheck {
  public:
    explicit DuplicateKeyCheck(const std::string& file) : file_(&file) {}

    bool operator()(int /*depth*/, Json::parse_event_t event, Json& parsed) {
        using Event = Json::parse_event_t;
        if (event == Event::object_start || event == Event::array_start) {
            countArrayElement();
            frames_.push_back(Frame{event == Event::object_start, {}, {}, -1});
        } else if (event == Event::object_end || event == Event::array_end) {
            frames_.pop_back();
        } else if (event == Event::key) {
            std::string key = parsed.get<std::string>();
            if (!frames_.back().keys.insert(key).second) {
                throw SceneError(*file_, childPath(path(), key),
                                 "duplicate key '" + key + "'");
            }
            frames_.back().key = key;
        } else if (event == Event::value) {
            countArrayElement();
        }
        return true;
    }

  private:
    struct Frame {
        bool isObject;
        std::set<std::string> keys;
        std::string key;  // the member being read, in an object
        long index;       // the element being read, in an array
    };

    void countArrayElement() {
        if (!frames_.empty() && !frames_.back().isObject) ++frames_.back().index;
    }

    // The path of the innermost object.
    std::string path() const {
        std::string text;
        for (size_t i = 0; i + 1 < frames_.size(); ++i) {
            const Frame& frame = frames_[i];
            text = frame.isObject ? childPath(text, frame.key)
                                  : text + "[" + std::to_string(frame.index) + "]";
        }
        return text;
    }

    const std::string* file_;
    std::vector<Frame> frames_;
};

Json parseJson(const std::string& text, const std::string& file) {
    try {
        return Json::parse(text, DuplicateKeyCheck(file));
    } catch (const Json::exception& error) {  // syntax errors, and number overflow (406)
        throw SceneError(file, "", error.what());
    }
}

std::map<std::string, uint32_t> materialIdsByName(
    const std::vector<Material>& materials) {
    std::map<std::string, uint32_t> ids;
    for (size_t i = 0; i < materials.size(); ++i) ids[materials[i].name] = uint32_t(i);
    return ids;
}

Scene readScene(const Value& root, const fs::path& directory) {
    ObjectReader top(root, {"camera", "ambient", "background", "render", "lights",
                            "materials", "objects", "fog"});
    Scene scene;
    scene.camera = readCamera(top.require("camera"), scene.worldOrigin);
    if (auto v = top.find("ambient")) scene.ambientIntensity = readColor(*v);
    if (auto v = top.find("background")) scene.background = readColor(*v);
    if (auto v = top.find("render")) scene.settings = readRender(*v);
    if (auto v = top.find("lights")) scene.lights = readLights(*v, scene.worldOrigin);
    scene.materials = readMaterials(top.find("materials"));
    if (auto v = top.find("fog")) scene.fog = readFog(*v);
    SceneContext context{directory, materialIdsByName(scene.materials),
                         scene.worldOrigin};
    if (auto v = top.find("objects")) readObjects(*v, context, scene);
    return scene;
}

}  // namespace

Scene parseSceneText(const std::string& text, const std::string& path) {
    Json json = parseJson(text, path);
    try {
        Scene scene = readScene(Value(json, "", path), fs::path(path).parent_path());
        scene.sourcePath = path;
        scene.sourceHash = fnv1a64(text);
        return scene;
    } catch (const Json::exception& error) {
        // Only if a check above missed a case: still a SceneError, never a crash.
        throw SceneError(path, "", std::string("unexpected JSON error: ") + error.what());
    }
}

Scene parseSceneFile(const std::string& path) {
    if (std::string problem = fileProblem(path); !problem.empty()) {
        throw SceneError(path, "", "cannot open the scene file: " + problem);
    }
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    if (!in && !in.eof()) {
        throw SceneError(
            path, "", std::string("cannot read the scene file: ") + std::strerror(errno));
    }
    return parseSceneText(bytes.str(), path);
}

}  // namespace illum
