#include "engine/scene/scene_file.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <string_view>

#include "engine/core/error.h"
#include "engine/scene/detail/json_value.h"
#include "engine/scene/detail/scene_objects.h"
#include "engine/scene/detail/scene_sections.h"
#include "engine/scene/detail/text.h"
#include "engine/scene/mesh_lights.h"

// The scene file as a whole. The JSON reader is in json_value.cpp, the sections in
// scene_sections.cpp and the objects in scene_objects.cpp.

namespace illum {
namespace {

using detail::Json;
using detail::Value;

std::map<std::string, uint32_t> materialIdsByName(
    const std::vector<Material>& materials) {
    std::map<std::string, uint32_t> ids;
    for (size_t i = 0; i < materials.size(); ++i) ids[materials[i].name] = uint32_t(i);
    return ids;
}

// With Fresnel on, a transparent material's mirror ray is weighted by its interface's
// Fresnel reflectance F (0 for a thin sheet), not by k_r: a reflectance given there is
// not used (docs/scene-format.md, Mirror reflection and Fresnel), and the file is told
// so.
void warnUnusedReflectance(Scene& scene) {
    for (const Material& material : scene.materials) {
        FresnelMode fresnel = scene.settings.fresnel.value_or(material.fresnel);
        if (material.transparency > 0.0f && material.reflectance != Color(0.0f) &&
            fresnel != FresnelMode::Off) {
            scene.warnings.push_back(
                "material '" + material.name +
                "': its reflectance is not used: with Fresnel on, a transparent "
                "material's mirror ray is weighted by the Fresnel reflectance of its "
                "interface");
        }
    }
}

Scene readScene(const Value& root, const fs::path& directory, const SceneFiles& files) {
    detail::ObjectReader top(root, {"camera", "ambient", "background", "render", "lights",
                                    "materials", "objects", "fog"});
    Scene scene;
    detail::readCamera(top.require("camera"), scene);
    if (auto v = top.find("ambient")) scene.ambientIntensity = detail::readColor(*v);
    if (auto v = top.find("background")) scene.background = detail::readColor(*v);
    if (auto v = top.find("render")) detail::readRender(*v, scene);
    detail::TextureSink textures{directory, files, scene.textures,
                                 scene.materialTextures};
    if (auto v = top.find("lights"))
        detail::readLights(*v, directory, files, scene.worldOrigin, scene.lights,
                           &textures);
    detail::seeTheSky(scene, top.find("background").has_value(), root.file());
    scene.materials = detail::readMaterials(top.find("materials"), &textures);
    for (const Material& material : scene.materials) {
        detail::warnOfReflectancesAboveOne(
            material, root.file() + ": " + childPath("materials", material.name),
            scene.warnings);
    }
    if (auto v = top.find("fog")) scene.fog = detail::readFog(*v);
    detail::SceneContext context{directory, files, materialIdsByName(scene.materials),
                                 scene.worldOrigin};
    if (auto v = top.find("objects")) detail::readObjects(*v, context, scene);
    syncMeshLights(scene);
    warnUnusedReflectance(scene);
    return scene;
}

// ILLUM_MAX_WIDTH=N (docs/scene-format.md, Limits): a camera wider than N pixels
// becomes N wide, its height scaled to keep the aspect. Unset or empty: no change.
void capImageWidth(CameraSettings& camera) {
    const char* text = std::getenv("ILLUM_MAX_WIDTH");
    if (text == nullptr || *text == '\0') return;
    char* end = nullptr;
    long maxWidth = std::strtol(text, &end, 10);
    if (*end != '\0' || maxWidth < 1 || maxWidth > kMaxImageSide) {
        throw Error("ILLUM_MAX_WIDTH: expected an integer in 1.." +
                    std::to_string(kMaxImageSide) + ", got '" + text + "'");
    }
    if (camera.width <= maxWidth) return;
    camera.height = std::max(1, int(int64_t(camera.height) * maxWidth / camera.width));
    camera.width = int(maxWidth);
}

// The scene's JSON. A file that does not even start as JSON (a .ply, an image given as
// the scene) is told what illum reads instead.
Json parseSceneJson(const std::string& text, const std::string& path) {
    try {
        return detail::parseJson(text, path);
    } catch (const SceneError& error) {
        std::string_view start = text;
        if (start.starts_with("\xEF\xBB\xBF")) start.remove_prefix(3);  // a UTF-8 BOM
        size_t first = start.find_first_not_of(" \t\r\n");
        if (first == std::string_view::npos || start[first] == '{' || start[first] == '[')
            throw;
        throw SceneError(
            path, "",
            "not a scene file (JSON): " + error.message() +
                "; illum reads a scene file (JSON, docs/scene-format.md) or a "
                "model file (.obj, .obj.gz, .gltf, .glb)");
    }
}

}  // namespace

std::string sourceHashOf(std::string_view bytes) {
    uint64_t hash = 14695981039346656037ull;  // FNV-1a, 64 bits
    for (unsigned char byte : bytes) hash = (hash ^ byte) * 1099511628211ull;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", (unsigned long long)hash);
    return std::string("fnv1a64:") + hex;
}

Scene parseSceneText(const std::string& text, const std::string& path,
                     const SceneFiles& files) {
    Json json = parseSceneJson(text, path);
    try {
        Scene scene =
            readScene(Value(json, "", path), fs::path(path).parent_path(), files);
        scene.sourcePath = path;
        scene.sourceHash = sourceHashOf(text);
        capImageWidth(scene.camera);
        return scene;
    } catch (const Json::exception& error) {
        // Only if a check above missed a case: still a SceneError, never a crash.
        throw SceneError(path, "", std::string("unexpected JSON error: ") + error.what());
    }
}

Scene parseSceneFile(const std::string& path, const SceneFiles& files) {
    if (std::string problem = files.problem(path); !problem.empty()) {
        throw SceneError(path, "", "cannot open the scene file: " + problem);
    }
    std::string problem;
    std::optional<FileBytes> bytes = files.read(path, problem);
    if (!bytes) throw SceneError(path, "", "cannot read the scene file: " + problem);
    return parseSceneText(bytes->bytes(), path, files);
}

}  // namespace illum
