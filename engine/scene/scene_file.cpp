#include "engine/scene/scene_file.h"

#include <tiny_obj_loader.h>
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_inverse.hpp>
#include <initializer_list>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "engine/core/error.h"
#include "engine/math/transform.h"

namespace illum {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;  // keeps "materials" in file order

constexpr uintmax_t kMaxObjBytes = uintmax_t(2) << 30;  // 2 GiB, compressed or not
constexpr int kMaxImageSide = 16384;
constexpr long long kMaxImagePixels = 67108864;  // 8192 x 8192
constexpr int kMaxSegments = 4096;

// ---------------------------------------------------------------------------------------
// JSON values with their place in the file, and the errors that name it.

std::string childPath(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : path + "." + std::string(key);
}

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

Vec3 readVec3(const Value& value) {
    if (!isNumberArray(value.json(), 3, kAnyFinite)) {
        value.fail("expected [x, y, z] of finite numbers, got " +
                   shortText(value.json()));
    }
    return toVec3(value.json());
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

CameraSettings readCamera(const Value& value) {
    ObjectReader object(value, {"eye", "lookAt", "up", "fovY", "width", "height"});
    CameraSettings camera;
    camera.eye = readVec3(object.require("eye"));
    camera.lookAt = readVec3(object.require("lookAt"));
    if (auto up = object.find("up")) camera.up = readVec3(*up);
    if (auto fovY = object.find("fovY")) {
        camera.fovYDegrees = readNumber(*fovY, Interval{0.0, 180.0, true, true});
    }
    if (auto width = object.find("width"))
        camera.width = readInteger(*width, 1, kMaxImageSide);
    if (auto height = object.find("height")) {
        camera.height = readInteger(*height, 1, kMaxImageSide);
    }
    if ((long long)camera.width * camera.height > kMaxImagePixels) {
        value.fail("width * height must be at most " + std::to_string(kMaxImagePixels) +
                   " pixels, got " + std::to_string(camera.width) + " x " +
                   std::to_string(camera.height));
    }
    checkCameraGeometry(value, camera);
    return camera;
}

int readSamplesPerPixel(const Value& value) {
    int spp = readInteger(value, 1, 1024);
    int root = int(std::lround(std::sqrt(double(spp))));
    if (root * root != spp) {
        value.fail("expected a perfect square n*n in 1..1024 (1, 4, 9, 16, ...), got " +
                   std::to_string(spp));
    }
    return spp;
}

SpecularForm readSpecularForm(const Value& value) {
    return readChoice(value, "specular form",
                      {std::pair{std::string_view("phong"), SpecularForm::Phong},
                       {"halfway", SpecularForm::Halfway}});
}

RenderSettings readRender(const Value& value) {
    ObjectReader object(value,
                        {"spp", "shading", "specular", "transparency", "maxDepth"});
    RenderSettings settings;
    if (auto spp = object.find("spp"))
        settings.samplesPerPixel = readSamplesPerPixel(*spp);
    if (auto shading = object.find("shading")) {
        settings.shading =
            readChoice(*shading, "shading mode",
                       {std::pair{std::string_view("flat"), ShadingMode::Flat},
                        {"gouraud", ShadingMode::Gouraud},
                        {"phong", ShadingMode::Phong}});
    }
    if (auto specular = object.find("specular")) {
        settings.overrideSpecular = true;
        settings.specular = readSpecularForm(*specular);
    }
    if (auto transparency = object.find("transparency")) {
        settings.transparency = readChoice(
            *transparency, "transparency model",
            {std::pair{std::string_view("refract"), TransparencyModel::Refract},
             {"blend", TransparencyModel::Blend}});
    }
    if (auto maxDepth = object.find("maxDepth"))
        settings.maxDepth = readInteger(*maxDepth, 0, 100);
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

Light readPointLight(const Value& value) {
    ObjectReader object(value, {"type", "intensity", "position", "attenuation"});
    PointLight light;
    light.intensity = readIntensity(object);
    light.position = readVec3(object.require("position"));
    light.attenuation = readOptionalAttenuation(object);
    return light;
}

Light readDirectionalLight(const Value& value) {
    ObjectReader object(value, {"type", "intensity", "direction"});
    DirectionalLight light;
    light.intensity = readIntensity(object);
    light.direction = readDirection(object.require("direction"));
    return light;
}

// Lecture 07 §II.E-F: lit where V_obj . V_light >= cos(theta_e), scaled by (...)^a_e.
Light readSpotLight(const Value& value) {
    ObjectReader object(value, {"type", "intensity", "position", "axis", "cutoff",
                                "exponent", "attenuation"});
    SpotLight light;
    light.intensity = readIntensity(object);
    light.position = readVec3(object.require("position"));
    light.axis = readDirection(object.require("axis"));
    float cutoffDegrees = readNumber(object.require("cutoff"), Interval{0.0, 180.0});
    light.cosCutoff = std::cos(radians(cutoffDegrees));
    if (auto exponent = object.find("exponent")) {
        light.angularExponent = readNumber(*exponent, kNonNegative);
    }
    light.attenuation = readOptionalAttenuation(object);
    return light;
}

Light readLight(const Value& value) {
    if (!value.json().is_object()) failType(value, "an object");
    Value type = ObjectReader(value, {"type", "intensity", "position", "direction",
                                      "axis", "cutoff", "exponent", "attenuation"})
                     .require("type");
    using Reader = Light (*)(const Value&);
    Reader reader =
        readChoice(type, "light type",
                   {std::pair{std::string_view("point"), Reader(readPointLight)},
                    {"directional", Reader(readDirectionalLight)},
                    {"spot", Reader(readSpotLight)}});
    return reader(value);
}

std::vector<Light> readLights(const Value& value) {
    if (!value.json().is_array()) failType(value, "an array of lights");
    std::vector<Light> lights;
    for (size_t i = 0; i < value.json().size(); ++i)
        lights.push_back(readLight(value.element(i)));
    return lights;
}

// ---------------------------------------------------------------------------------------
// materials (Lecture 07 §IV-V)

Material readMaterial(const Value& value, const std::string& name) {
    ObjectReader object(
        value, {"ambient", "diffuse", "specular", "shininess", "emission", "specularForm",
                "transparency", "refractiveIndex", "transmissionFilter"});
    Material material;
    material.name = name;
    if (auto v = object.find("ambient")) material.ambient = readColor(*v);
    if (auto v = object.find("diffuse")) material.diffuse = readColor(*v);
    if (auto v = object.find("specular")) material.specular = readColor(*v);
    if (auto v = object.find("shininess"))
        material.shininess = readNumber(*v, Interval{1.0});
    if (auto v = object.find("emission")) material.emission = readColor(*v);
    if (auto v = object.find("specularForm"))
        material.specularForm = readSpecularForm(*v);
    if (auto v = object.find("transparency"))
        material.transparency = readNumber(*v, kUnit);
    if (auto v = object.find("refractiveIndex")) {
        material.refractiveIndex = readNumber(*v, Interval{0.0, 100.0, true, false});
    }
    if (auto v = object.find("transmissionFilter")) {
        material.transmissionFilter = readColor(*v, kUnit);
    }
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
// transforms and meshes

Vec3 readScale(const Value& value) {
    const Json& json = value.json();
    auto nonZero = [](const Json& x) { return x.is_number() && x.get<double>() != 0.0; };
    if (isNumberIn(json, kAnyFinite) && nonZero(json)) return Vec3(json.get<float>());
    if (isNumberArray(json, 3, kAnyFinite) &&
        std::all_of(json.begin(), json.end(), nonZero)) {
        return toVec3(json);
    }
    value.fail(
        "expected a non-zero number or [x, y, z] of non-zero finite numbers, got " +
        shortText(json));
}

Transform readTransform(const Value& value) {
    ObjectReader object(value, {"translate", "rotate", "scale"});
    Transform transform;
    if (auto v = object.find("translate")) transform.translate = readVec3(*v);
    if (auto v = object.find("rotate")) transform.rotateDegrees = readVec3(*v);
    if (auto v = object.find("scale")) transform.scale = readScale(*v);
    return transform;
}

// Positions by worldFromObject, normals by its inverse transpose (renormalized). A mirror
// transform reverses the winding, so the triangles are flipped to stay counter-clockwise.
void transformMesh(TriangleMesh& mesh, const Mat4& worldFromObject) {
    const Mat3 normalFromObject = glm::inverseTranspose(Mat3(worldFromObject));
    for (Vec3& position : mesh.positions)
        position = transformPoint(worldFromObject, position);
    for (Vec3& normal : mesh.normals) {
        normal = glm::normalize(transformNormal(normalFromObject, normal));
    }
    if (glm::determinant(Mat3(worldFromObject)) < 0.0f) {
        for (glm::uvec3& triangle : mesh.triangles) std::swap(triangle.y, triangle.z);
    }
}

// ---------------------------------------------------------------------------------------
// OBJ / MTL

// Where an OBJ's errors point: the OBJ file and the JSON key that named it.
struct ObjSource {
    std::string path;
    std::string key;
    std::string fileName;

    [[noreturn]] void fail(const std::string& message) const {
        throw SceneError(path, key, message);
    }
};

bool endsWith(std::string_view text, std::string_view suffix) {
    return text.size() >= suffix.size() &&
           text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string lowerCase(std::string text) {
    for (char& c : text) c = char(std::tolower((unsigned char)c));
    return text;
}

bool isGzip(const std::string& path) { return endsWith(lowerCase(path), ".gz"); }

// Why `path` cannot be read as a file, or "" if it can.
std::string fileProblem(const std::string& path) {
    std::error_code error;
    fs::file_status status = fs::status(path, error);
    if (status.type() == fs::file_type::not_found) return "no such file";
    if (error) return error.message();
    return fs::is_regular_file(status) ? "" : "not a regular file";
}

uintmax_t checkedFileSize(const ObjSource& source) {
    if (std::string problem = fileProblem(source.path); !problem.empty()) {
        source.fail("cannot open mesh file '" + source.path + "': " + problem);
    }
    std::error_code error;
    uintmax_t size = fs::file_size(source.path, error);
    if (error)
        source.fail("cannot read mesh file '" + source.path + "': " + error.message());
    if (size > kMaxObjBytes) {
        source.fail("mesh file is " + std::to_string(size) +
                    " bytes; the limit is 2 GiB");
    }
    return size;
}

std::string readGzipText(const ObjSource& source) {
    gzFile file = gzopen(source.path.c_str(), "rb");
    if (!file) source.fail("cannot open mesh file '" + source.path + "'");
    std::string text;
    std::vector<char> chunk(1 << 20);
    int count = 0;
    while ((count = gzread(file, chunk.data(), unsigned(chunk.size()))) > 0) {
        if (text.size() + size_t(count) > kMaxObjBytes) {
            gzclose(file);
            source.fail("mesh file decompresses to more than 2 GiB");
        }
        text.append(chunk.data(), size_t(count));
    }
    int status = Z_OK;
    std::string message = gzerror(file, &status);
    gzclose(file);
    if (count < 0 || (status != Z_OK && status != Z_STREAM_END)) {
        source.fail("cannot decompress mesh file: " + message);
    }
    return text;
}

std::string readObjText(const ObjSource& source) {
    uintmax_t size = checkedFileSize(source);
    if (isGzip(source.path)) return readGzipText(source);
    std::ifstream in(source.path, std::ios::binary);
    std::string text(size_t(size), '\0');
    if (!in.read(text.data(), std::streamsize(size))) {
        source.fail("cannot read mesh file '" + source.path + "'");
    }
    return text;
}

// tinyobj's MTL reader, plus what tinyobj does not report: the MTL files it could not
// open and which materials state an illum model (tinyobj's default, 0, would mean
// "unlit").
class MtlReader : public tinyobj::MaterialFileReader {
  public:
    explicit MtlReader(std::string directory)
        : MaterialFileReader(directory + "/"), directory_(std::move(directory)) {}

    bool operator()(const std::string& mtlName,
                    std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* nameToIndex, std::string* warning,
                    std::string* error) override {
        bool found = MaterialFileReader::operator()(mtlName, materials, nameToIndex,
                                                    warning, error);
        if (found) {
            scanIllum(directory_ + "/" + mtlName);
        } else {
            missingFiles.push_back(mtlName);
        }
        return found;
    }

    std::vector<std::string> missingFiles;
    std::set<std::string> namesWithIllum;

  private:
    // Reads the lines as tinyobj's LoadMtl does: trailing blanks, then '\r', are dropped.
    void scanIllum(const std::string& path) {
        std::ifstream in(path);
        std::string line, name;
        while (std::getline(in, line)) {
            line.erase(line.find_last_not_of(" \t") + 1);
            if (!line.empty() && line.back() == '\r') line.pop_back();
            size_t start = std::min(line.find_first_not_of(" \t"), line.size());
            std::string_view token = std::string_view(line).substr(start);
            auto startsWithKey = [&](std::string_view key) {
                return token.size() > key.size() && token.substr(0, key.size()) == key &&
                       (token[key.size()] == ' ' || token[key.size()] == '\t');
            };
            if (startsWithKey("newmtl")) name = std::string(token.substr(7));
            if (startsWithKey("illum")) namesWithIllum.insert(name);
        }
    }

    std::string directory_;
};

struct ObjData {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warnings;
    std::vector<std::string> missingMtlFiles;
    std::set<std::string> namesWithIllum;
};

std::string trimmed(std::string text) {
    while (!text.empty() && std::isspace((unsigned char)text.back())) text.pop_back();
    return text;
}

ObjData readObj(const ObjSource& source) {
    std::istringstream stream(readObjText(source));
    fs::path directory = fs::path(source.path).parent_path();
    MtlReader mtlReader(directory.empty() ? "." : directory.string());
    ObjData obj;
    std::string error;
    bool ok = tinyobj::LoadObj(&obj.attrib, &obj.shapes, &obj.materials, &obj.warnings,
                               &error, &stream, &mtlReader, /*triangulate=*/true,
                               /*default_vcols_fallback=*/false);
    if (!ok || !error.empty()) {
        source.fail("cannot parse the OBJ: " +
                    trimmed(error.empty() ? obj.warnings : error));
    }
    obj.missingMtlFiles = std::move(mtlReader.missingFiles);
    obj.namesWithIllum = std::move(mtlReader.namesWithIllum);
    return obj;
}

// --- MTL -> Material ---

float finiteOr(float x, float fallback) { return std::isfinite(x) ? x : fallback; }

Color mtlColor(const tinyobj::real_t rgb[3],
               float max = std::numeric_limits<float>::max()) {
    Color color;
    for (int i = 0; i < 3; ++i)
        color[i] = std::clamp(finiteOr(float(rgb[i]), 0.0f), 0.0f, max);
    return color;
}

float meanOf(Color c) { return (c.r + c.g + c.b) / 3.0f; }
float maxOf(Color c) { return std::max({c.r, c.g, c.b}); }

bool isTransparentIllum(int illum) {
    return illum == 4 || illum == 6 || illum == 7 || illum == 9;
}

// illum 4, 6, 7, 9. K_t = 1 - d when d < 1 (tinyobj reads Tr as d = 1 - Tr), with Tf as
// the tint. When d is 1 or missing but Tf is below 1, the file means Tf as transparency:
// K_t = 1 - mean(Tf), and the tint keeps Tf's hue at full strength (Tf / max(Tf)) so
// the light is not dimmed twice. Tf 0 0 0 is tinyobj's value for "no Tf" and is ignored.
void applyMtlTransparency(Material& material, const tinyobj::material_t& mtl, int illum) {
    Color filter = mtlColor(mtl.transmittance, 1.0f);
    float dissolve = std::clamp(finiteOr(float(mtl.dissolve), 1.0f), 0.0f, 1.0f);
    bool hasFilter = maxOf(filter) > 0.0f;
    if (dissolve < 1.0f) {
        material.transparency = 1.0f - dissolve;
        material.transmissionFilter = hasFilter ? filter : Color(1.0f);
    } else if (hasFilter && meanOf(filter) < 1.0f) {
        material.transparency = 1.0f - meanOf(filter);
        material.transmissionFilter = filter / maxOf(filter);
    }
    float ior = finiteOr(float(mtl.ior), 1.0f);
    bool refracts = illum == 4 || illum == 6 || illum == 7;
    material.refractiveIndex = refracts && ior > 0.0f ? std::min(ior, 100.0f) : 1.0f;
}

// The MTL illum models, mapped to what Lecture 07 has (no mirror reflection, no Fresnel).
void applyIllumModel(Material& material, const tinyobj::material_t& mtl, int illum) {
    switch (illum) {
        case 0:  // constant colour Kd, no lighting
            material.emission += material.diffuse;
            material.ambient = material.diffuse = material.specular = Color(0.0f);
            break;
        case 1:  // ambient + diffuse
            material.specular = Color(0.0f);
            break;
        default:  // 2 and 10 Phong; 3, 5, 8 Phong with the reflection dropped
            if (isTransparentIllum(illum)) applyMtlTransparency(material, mtl, illum);
            break;
    }
}

Material materialFromMtl(const tinyobj::material_t& mtl, int illum,
                         const std::string& name) {
    Material material;
    material.name = name;
    material.ambient = mtlColor(mtl.ambient);
    material.diffuse = mtlColor(mtl.diffuse);
    material.specular = mtlColor(mtl.specular);
    material.emission = mtlColor(mtl.emission);
    // n_s >= 1; MTL files often write Ns 0.
    material.shininess = std::max(finiteOr(float(mtl.shininess), 1.0f), 1.0f);
    applyIllumModel(material, mtl, illum);
    return material;
}

std::vector<std::string> textureNames(const tinyobj::material_t& mtl) {
    std::vector<std::string> names;
    for (const std::string* name :
         {&mtl.ambient_texname, &mtl.diffuse_texname, &mtl.specular_texname,
          &mtl.specular_highlight_texname, &mtl.bump_texname, &mtl.displacement_texname,
          &mtl.alpha_texname, &mtl.reflection_texname, &mtl.roughness_texname,
          &mtl.metallic_texname, &mtl.sheen_texname, &mtl.emissive_texname,
          &mtl.normal_texname}) {
        if (!name->empty()) names.push_back(*name);
    }
    return names;
}

std::string listWithLimit(const std::vector<std::string>& items, size_t limit) {
    std::string text;
    for (size_t i = 0; i < std::min(items.size(), limit); ++i) {
        text += (i ? ", " : "") + items[i];
    }
    if (items.size() > limit)
        text += " and " + std::to_string(items.size() - limit) + " more";
    return text;
}

// What loading one OBJ adds to the scene; appended only once everything is read.
struct ObjResult {
    TriangleMesh mesh;
    std::vector<Material> materials;
    std::vector<std::string> warnings;
};

// The material's illum model: 2 (Phong) when the MTL gives none or one outside 0..10.
int illumOf(const ObjData& obj, const tinyobj::material_t& mtl, const ObjSource& source,
            ObjResult& result) {
    const std::string where = source.fileName + ": material '" + mtl.name + "'";
    int illum = obj.namesWithIllum.count(mtl.name) ? mtl.illum : 2;
    if (illum < 0 || illum > 10) {
        result.warnings.push_back(where + " has illum " + std::to_string(illum) +
                                  "; read as illum 2 (Phong)");
        illum = 2;
    }
    if (!isTransparentIllum(illum) && mtl.dissolve < 1.0f) {
        result.warnings.push_back(where + " has d " + Json(mtl.dissolve).dump() +
                                  " but illum " + std::to_string(illum) +
                                  ", which is opaque; d is ignored");
    }
    return illum;
}

// Scene material ids for tinyobj's material indices; unnamed entries stay "default" (0).
std::vector<uint32_t> convertMaterials(const ObjData& obj, const ObjSource& source,
                                       uint32_t firstId, ObjResult& result) {
    std::vector<uint32_t> sceneIds(obj.materials.size(), 0);
    std::vector<std::string> textures;
    for (size_t i = 0; i < obj.materials.size(); ++i) {
        const tinyobj::material_t& mtl = obj.materials[i];
        if (mtl.name.empty()) continue;
        int illum = illumOf(obj, mtl, source, result);
        result.materials.push_back(
            materialFromMtl(mtl, illum, source.fileName + ":" + mtl.name));
        sceneIds[i] = firstId + uint32_t(result.materials.size() - 1);
        for (std::string& name : textureNames(mtl)) {
            if (std::find(textures.begin(), textures.end(), name) == textures.end()) {
                textures.push_back(std::move(name));
            }
        }
    }
    if (!textures.empty()) {
        result.warnings.push_back(source.fileName + ": texture maps are ignored: " +
                                  listWithLimit(textures, 8));
    }
    return sceneIds;
}

// Missing MTL files are reported from MtlReader; texture coordinates are not used; `d`
// winning over `Tr` is documented.
bool isHandledElsewhere(const std::string& line) {
    for (const char* known : {"Material file [", "Failed to load material file",
                              "texcoord indices out of bounds", "Both `d` and `Tr`"}) {
        if (line.find(known) != std::string::npos) return true;
    }
    return false;
}

// tinyobj reports problems as warning lines; the ones about indices are errors here, the
// ones about materials become our own warnings, the rest are passed on.
void handleTinyobjWarnings(const ObjData& obj, const ObjSource& source,
                           bool materialOverridden, ObjResult& result) {
    std::istringstream lines(obj.warnings);
    std::set<std::string> seen;
    for (std::string line; std::getline(lines, line);) {
        line = trimmed(line);
        // Skips repeats and the "." tinyobj writes on a line of its own.
        if (line.size() < 2 || !seen.insert(line).second) continue;
        if (line.find("Vertex indices out of bounds") != std::string::npos ||
            line.find("invalid vertex index") != std::string::npos) {
            source.fail("a face refers to a vertex the file does not have; it has " +
                        std::to_string(obj.attrib.vertices.size() / 3) +
                        " vertices (tinyobj: " + line + ")");
        }
        const std::string undefinedPrefix = "material [ '";
        if (line.rfind(undefinedPrefix, 0) == 0) {
            if (materialOverridden) continue;
            std::string name = line.substr(undefinedPrefix.size());
            name = name.substr(0, name.rfind("' ]"));
            result.warnings.push_back(
                source.fileName + ": usemtl '" + name +
                "' is not defined in the MTL; its faces use 'default'");
        } else if (!isHandledElsewhere(line)) {
            result.warnings.push_back(source.fileName + ": " + line);
        }
    }
    if (materialOverridden) return;
    for (const std::string& mtlFile : obj.missingMtlFiles) {
        result.warnings.push_back(source.fileName + ": cannot open MTL file '" + mtlFile +
                                  "'; its materials use 'default'");
    }
}

// --- OBJ -> TriangleMesh ---

void checkCorner(const tinyobj::index_t& corner, size_t face, size_t positionCount,
                 size_t normalCount, const ObjSource& source) {
    auto fail = [&](const char* what, const char* plural, int index, size_t count) {
        std::string target = index < 0
                                 ? std::string("a ") + what + " before the first one"
                                 : std::string(what) + " " + std::to_string(index + 1);
        source.fail("face " + std::to_string(face) + " refers to " + target +
                    " but the file has " + std::to_string(count) + " " + plural);
    };
    if (corner.vertex_index < 0 || size_t(corner.vertex_index) >= positionCount) {
        fail("vertex", "vertices", corner.vertex_index, positionCount);
    }
    if (corner.normal_index < -1 ||
        (corner.normal_index >= 0 && size_t(corner.normal_index) >= normalCount)) {
        fail("normal", "normals", corner.normal_index, normalCount);
    }
}

// Checks every index; returns whether every corner names a normal.
bool checkIndices(const ObjData& obj, const ObjSource& source) {
    const size_t positionCount = obj.attrib.vertices.size() / 3;
    const size_t normalCount = obj.attrib.normals.size() / 3;
    bool allHaveNormals = normalCount > 0;
    size_t face = 0;
    for (const tinyobj::shape_t& shape : obj.shapes) {
        for (size_t i = 0; i < shape.mesh.indices.size(); ++i) {
            if (i % 3 == 0) ++face;
            const tinyobj::index_t& corner = shape.mesh.indices[i];
            checkCorner(corner, face, positionCount, normalCount, source);
            allHaveNormals = allHaveNormals && corner.normal_index >= 0;
        }
    }
    if (face == 0) source.fail("the OBJ has no triangles");
    return allHaveNormals;
}

bool hasSomeNormals(const ObjData& obj) {
    for (const tinyobj::shape_t& shape : obj.shapes) {
        for (const tinyobj::index_t& corner : shape.mesh.indices) {
            if (corner.normal_index >= 0) return true;
        }
    }
    return false;
}

Vec3 attribute(const std::vector<tinyobj::real_t>& values, int index) {
    size_t i = 3 * size_t(index);
    return {float(values[i]), float(values[i + 1]), float(values[i + 2])};
}

// Merges corners with equal (position, normal) indices into one vertex each.
class VertexMerger {
  public:
    VertexMerger(const tinyobj::attrib_t& attrib, bool withNormals, TriangleMesh& mesh)
        : attrib_(attrib), withNormals_(withNormals), mesh_(mesh) {
        if (withNormals) {
            byPair_.reserve(attrib.vertices.size() / 3);
        } else {
            byPosition_.assign(attrib.vertices.size() / 3, kNone);
        }
    }

    uint32_t vertex(const tinyobj::index_t& corner) {
        uint32_t& slot = withNormals_
                             ? byPair_.try_emplace(key(corner), kNone).first->second
                             : byPosition_[size_t(corner.vertex_index)];
        if (slot == kNone) {
            slot = uint32_t(mesh_.positions.size());
            mesh_.positions.push_back(attribute(attrib_.vertices, corner.vertex_index));
            if (withNormals_)
                mesh_.normals.push_back(attribute(attrib_.normals, corner.normal_index));
        }
        return slot;
    }

  private:
    static constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
    static uint64_t key(const tinyobj::index_t& corner) {
        return uint64_t(uint32_t(corner.vertex_index)) << 32 |
               uint32_t(corner.normal_index);
    }

    const tinyobj::attrib_t& attrib_;
    bool withNormals_;
    TriangleMesh& mesh_;
    std::vector<uint32_t> byPosition_;
    std::unordered_map<uint64_t, uint32_t> byPair_;
};

uint32_t faceMaterial(int mtlIndex, const std::vector<uint32_t>& sceneIds,
                      std::optional<uint32_t> overrideMaterial) {
    if (overrideMaterial) return *overrideMaterial;
    return mtlIndex >= 0 && size_t(mtlIndex) < sceneIds.size()
               ? sceneIds[size_t(mtlIndex)]
               : 0;
}

TriangleMesh buildMesh(const ObjData& obj, bool withNormals,
                       const std::vector<uint32_t>& sceneIds,
                       std::optional<uint32_t> overrideMaterial) {
    TriangleMesh mesh;
    VertexMerger merger(obj.attrib, withNormals, mesh);
    for (const tinyobj::shape_t& shape : obj.shapes) {
        const std::vector<tinyobj::index_t>& corners = shape.mesh.indices;
        for (size_t face = 0; face < corners.size() / 3; ++face) {
            // Corners in order, so that vertices are numbered by first use.
            glm::uvec3 triangle;
            for (int corner = 0; corner < 3; ++corner) {
                triangle[corner] = merger.vertex(corners[3 * face + size_t(corner)]);
            }
            mesh.triangles.push_back(triangle);
            int mtlIndex = face < shape.mesh.material_ids.size()
                               ? shape.mesh.material_ids[face]
                               : -1;
            mesh.materialIds.push_back(
                faceMaterial(mtlIndex, sceneIds, overrideMaterial));
        }
    }
    return mesh;
}

void checkPositions(const TriangleMesh& mesh, const ObjSource& source) {
    for (const Vec3& p : mesh.positions) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            source.fail("a vertex position is not a finite number");
        }
    }
}

bool normalsUsable(const TriangleMesh& mesh) {
    return std::all_of(mesh.normals.begin(), mesh.normals.end(), [](const Vec3& n) {
        float length = glm::length(n);
        return std::isfinite(length) && length > 1e-20f;
    });
}

ObjResult loadObj(const ObjSource& source, const Mat4& worldFromObject,
                  uint32_t firstMaterialId, std::optional<uint32_t> overrideMaterial) {
    ObjData obj = readObj(source);
    bool withNormals = checkIndices(obj, source);
    ObjResult result;
    if (!withNormals && hasSomeNormals(obj)) {
        result.warnings.push_back(
            source.fileName +
            ": some faces have no normals; vertex normals were computed "
            "from the triangles for the whole mesh");
    }
    std::vector<uint32_t> sceneIds;
    if (!overrideMaterial)
        sceneIds = convertMaterials(obj, source, firstMaterialId, result);
    handleTinyobjWarnings(obj, source, overrideMaterial.has_value(), result);
    result.mesh = buildMesh(obj, withNormals, sceneIds, overrideMaterial);
    result.mesh.name = source.fileName;
    checkPositions(result.mesh, source);
    if (withNormals && !normalsUsable(result.mesh)) {
        result.warnings.push_back(source.fileName +
                                  ": some normals are zero or not finite; vertex normals "
                                  "were computed from the triangles instead");
        withNormals = false;
        result.mesh.normals.clear();
    }
    transformMesh(result.mesh, worldFromObject);
    if (!withNormals) computeVertexNormals(result.mesh);
    return result;
}

void appendObj(ObjResult&& result, Scene& scene) {
    scene.meshes.push_back(std::move(result.mesh));
    for (Material& material : result.materials)
        scene.materials.push_back(std::move(material));
    for (std::string& warning : result.warnings)
        scene.warnings.push_back(std::move(warning));
}

// ---------------------------------------------------------------------------------------
// objects

struct SceneContext {
    fs::path directory;                           // mesh paths are relative to it
    std::map<std::string, uint32_t> materialIds;  // the scene file's own materials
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

const std::vector<std::string_view> kCommonObjectKeys = {"type", "material", "name",
                                                         "transform"};

std::vector<std::string_view> objectKeys(std::initializer_list<std::string_view> extra) {
    std::vector<std::string_view> keys = kCommonObjectKeys;
    keys.insert(keys.end(), extra);
    return keys;
}

// Reads the keys every object has; `extra` are the type's own.
struct ObjectCommon {
    ObjectCommon(const Value& value, const SceneContext& context,
                 std::initializer_list<std::string_view> extra)
        : object(value, objectKeys(extra)) {
        if (auto v = object.find("material")) materialId = readMaterialId(*v, context);
        if (auto v = object.find("name")) name = readString(*v);
        if (auto v = object.find("transform")) transform = readTransform(*v);
    }

    ObjectReader object;
    std::optional<uint32_t> materialId;
    std::optional<std::string> name;
    Transform transform;
};

void addMesh(TriangleMesh mesh, const ObjectCommon& common,
             const std::string& defaultName, Scene& scene) {
    mesh.name = common.name.value_or(defaultName);
    transformMesh(mesh, worldFromObject(common.transform));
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
    ObjResult result = loadObj(source, worldFromObject(common.transform),
                               uint32_t(scene.materials.size()), common.materialId);
    if (common.name) result.mesh.name = *common.name;
    appendObj(std::move(result), scene);
}

struct SphereShape {
    Vec3 center{0.0f};
    float radius = 1.0f;
};

SphereShape readSphereShape(const ObjectCommon& common) {
    SphereShape sphere;
    if (auto v = common.object.find("center")) sphere.center = readVec3(*v);
    if (auto v = common.object.find("radius")) sphere.radius = readNumber(*v, kPositive);
    return sphere;
}

void readSphereObject(const Value& value, const SceneContext& context, Scene& scene) {
    ObjectCommon common(value, context, {"center", "radius"});
    SphereShape shape = readSphereShape(common);
    Vec3 scale = glm::abs(common.transform.scale);
    float largest = std::max({scale.x, scale.y, scale.z});
    if (largest - std::min({scale.x, scale.y, scale.z}) > 1e-6f * largest) {
        Value scaleValue = common.object.require("transform").member("scale");
        scaleValue.fail(
            "a sphere needs a uniform scale (one number or three equal ones), got " +
            shortText(scaleValue.json()));
    }
    AnalyticSphere sphere;
    sphere.name = common.name.value_or("sphere " + value.path());
    sphere.center = transformPoint(worldFromObject(common.transform), shape.center);
    sphere.radius = shape.radius * scale.x;
    sphere.materialId = common.materialId.value_or(0);
    scene.spheres.push_back(sphere);
}

void readTessellatedSphereObject(const Value& value, const SceneContext& context,
                                 Scene& scene) {
    ObjectCommon common(value, context, {"center", "radius", "segments"});
    SphereShape shape = readSphereShape(common);
    int segments = 32;
    if (auto v = common.object.find("segments"))
        segments = readInteger(*v, 3, kMaxSegments);
    addMesh(tessellateSphere(shape.center, shape.radius, segments,
                             common.materialId.value_or(0)),
            common, "tessellatedSphere " + value.path(), scene);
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
                    {"box", Reader(readBoxObject)}});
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
    scene.camera = readCamera(top.require("camera"));
    if (auto v = top.find("ambient")) scene.ambientIntensity = readColor(*v);
    if (auto v = top.find("background")) scene.background = readColor(*v);
    if (auto v = top.find("render")) scene.settings = readRender(*v);
    if (auto v = top.find("lights")) scene.lights = readLights(*v);
    scene.materials = readMaterials(top.find("materials"));
    if (auto v = top.find("fog")) scene.fog = readFog(*v);
    SceneContext context{directory, materialIdsByName(scene.materials)};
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

void loadObjMesh(const std::string& objPath, const Mat4& worldFromObject,
                 const std::string& key, Scene& scene) {
    ObjSource source{objPath, childPath(key, "file"),
                     fs::path(objPath).filename().string()};
    appendObj(
        loadObj(source, worldFromObject, uint32_t(scene.materials.size()), std::nullopt),
        scene);
}

}  // namespace illum
