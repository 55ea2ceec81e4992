#include "engine/scene/detail/scene_objects.h"

#include <algorithm>
#include <cstdint>
#include <glm/gtc/matrix_transform.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "engine/scene/detail/gltf_object.h"
#include "engine/scene/gltf_file.h"
#include "engine/scene/obj_file.h"

namespace illum::detail {
namespace {

constexpr int kMaxSegments = 4096;
// All the triangles of a scene together (meshes, tessellated spheres, quads, boxes,
// checkerboards): without it a few hundred bytes of scene could ask for gigabytes.
constexpr uint64_t kMaxSceneTriangles = uint64_t(1) << 25;  // 33,554,432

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

    // TriangleMesh::orientation: what turns the object's optic axes.
    Mat3 orientation() const { return Mat3(glm::dmat3(sceneFromObject)); }
};

// Whether a primitive of material `id` gets its canonical texture coordinates.
bool textured(const Scene& scene, uint32_t id) {
    return id < scene.materials.size() && scene.materials[id].textured();
}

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
    mesh.orientation = common.orientation();
    checkTriangleBudget(common.value, scene, mesh.triangleCount());
    if (!transformMesh(mesh, common.sceneFromObject * objectFromMesh)) {
        common.value.fail(
            "a transformed vertex position does not fit in a float (about 3.4e38), "
            "measured from the camera eye");
    }
    scene.meshes.push_back(std::move(mesh));
}

void readMeshObject(const Value& value, const SceneContext& context, Scene& scene) {
    ObjectCommon common(value, context, {"file"});
    Value file = common.object.require("file");
    if (file.json().is_string()) {
        std::string name = file.json().get<std::string>();
        std::string lower = lowerCase(name);
        if (endsWith(lower, ".gltf") || endsWith(lower, ".glb")) {
            file.fail(
                "a \"mesh\" reads a .obj or .obj.gz file; '" + name +
                "' is glTF, an object of its own: {\"type\": \"gltf\", \"file\": \"" +
                name + "\"}");
        }
    }
    ObjSource source{resolveObjPath(file, context.directory, context.files), file.path(),
                     fs::path(file.json().get<std::string>()).filename().string(),
                     context.files};
    loadObjMesh(source, common.sceneFromObject, common.materialId, common.name, scene);
    scene.meshes.back().thin = common.thin;  // loadObjMesh adds one mesh
    scene.meshes.back().orientation = common.orientation();
    checkTriangleBudget(common.value, scene, 0);  // the OBJ itself is bounded by its size
}

// A glTF file's default scene: its meshes (one per node), materials and, with
// "lights": true, its lights; its cameras are not used, and the scene's render.shadows
// stands. "volume" reads transmission without a volume (GltfVolume, gltf_file.h).
void readGltfObject(const Value& value, const SceneContext& context, Scene& scene) {
    ObjectCommon common(value, context, {"file", "lights", "volume"});
    Value file = common.object.require("file");
    std::string name = readString(file);
    if (!isGltfPath(name)) file.fail("expected a .gltf or .glb file, got '" + name + "'");
    fs::path path =
        fs::path(name).is_absolute() ? fs::path(name) : context.directory / name;
    if (std::string problem = context.files.problem(path.string()); !problem.empty())
        file.fail("cannot open glTF file '" + path.string() + "': " + problem);
    bool lights = false;
    if (auto v = common.object.find("lights")) lights = readBool(*v);
    GltfVolume volume = GltfVolume::Spec;
    if (auto v = common.object.find("volume")) volume = readNamed<GltfVolume>(*v);
    size_t meshesBefore = scene.meshes.size();
    loadGltfObject({path.string(), fs::path(name).filename().string(), context.files,
                    volume, "\"volume\": \"closed\" on " + value.path()},
                   common.sceneFromObject, common.materialId, common.name, common.thin,
                   lights, scene);
    for (size_t i = meshesBefore; i < scene.meshes.size(); ++i)
        scene.meshes[i].orientation = common.orientation();  // the nodes' own turns aside
    if (scene.meshes.size() == meshesBefore)
        scene.warnings.push_back(value.path() + ": the glTF file '" + name +
                                 "' has no triangles");
    checkTriangleBudget(common.value, scene, 0);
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
    const Material& material = scene.materials[sphere.materialId];
    if (material.textured() && scene.materialTextures[material.textures].coverage) {
        scene.warnings.push_back(value.path() + ": material '" + material.name +
                                 "' has a coverageMap, which cuts triangle meshes only; "
                                 "this analytic sphere is drawn whole (a "
                                 "tessellatedSphere, or render.sphereSegments, cuts it)");
    }
    sphere.thin = common.thin;
    sphere.orientation = common.orientation();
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
    const uint32_t material = common.materialId.value_or(0);
    addMesh(tessellateSphere(Vec3(0.0f), shape.radius, segments, material,
                             textured(scene, material)),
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
    const uint32_t material = common.materialId.value_or(0);
    addMesh(makeQuad(size, material, textured(scene, material)), common,
            "quad " + value.path(), scene);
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
    const uint32_t material = common.materialId.value_or(0);
    addMesh(makeBox(size, material, textured(scene, material)), common,
            "box " + value.path(), scene);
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
    const bool withUvs = textured(scene, materialA) || textured(scene, materialB);
    addMesh(makeCheckerboard(size, divisions, materialA, materialB, withUvs), common,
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
                    {"gltf", Reader(readGltfObject)},
                    {"sphere", Reader(readSphereObject)},
                    {"tessellatedSphere", Reader(readTessellatedSphereObject)},
                    {"quad", Reader(readQuadObject)},
                    {"plane", Reader(readQuadObject)},
                    {"box", Reader(readBoxObject)},
                    {"checkerboard", Reader(readCheckerboardObject)}});
    reader(value, context, scene);
}

}  // namespace

std::string resolveObjPath(const Value& file, const fs::path& directory,
                           const SceneFiles& files) {
    std::string name = readString(file);
    std::string lower = lowerCase(name);
    if (!endsWith(lower, ".obj") && !endsWith(lower, ".obj.gz")) {
        file.fail("expected a .obj or .obj.gz file, got '" + name + "'");
    }
    fs::path path = fs::path(name).is_absolute() ? fs::path(name) : directory / name;
    if (std::string problem = files.problem(path.string()); !problem.empty()) {
        file.fail("cannot open mesh file '" + path.string() + "': " + problem);
    }
    return path.string();
}

void readObjects(const Value& value, const SceneContext& context, Scene& scene) {
    if (!value.json().is_array()) failType(value, "an array of objects");
    for (size_t i = 0; i < value.json().size(); ++i)
        readObject(value.element(i), context, scene);
}

}  // namespace illum::detail
