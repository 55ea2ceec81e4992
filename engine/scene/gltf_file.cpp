#include "engine/scene/gltf_file.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <utility>
#include <vector>

#include "engine/core/error.h"
#include "engine/scene/detail/gltf_object.h"
#include "engine/scene/detail/gltf_reader.h"
#include "engine/scene/detail/json_value.h"
#include "engine/scene/detail/scene_sections.h"
#include "engine/scene/detail/text.h"
#include "engine/scene/detail/tinygltf.h"
#include "engine/scene/gltf_mapping.h"
#include "engine/scene/mesh_lights.h"
#include "engine/scene/obj_file.h"
#include "engine/scene/scene_file.h"
#include "engine/scene/settings.h"

// glTF 2.0 through tinygltf, which parses the JSON, the .glb container and the buffers
// (read through SceneFiles by the callbacks below). Everything tinygltf leaves unchecked
// (indices into the arrays, the ranges of accessors and buffer views, the node graph)
// is checked here before it is used.

namespace illum {
namespace {

using namespace detail;

// ---------------------------------------------------------------------------------------
// reading the files through SceneFiles

bool fileExists(const std::string& path, void* user) {
    auto* access = static_cast<FileAccess*>(user);
    std::string problem = access->files.problem(path);
    if (!problem.empty()) access->note(path, problem);
    return problem.empty();
}

std::string expandFilePath(const std::string& path, void*) { return path; }

bool readWholeFile(std::vector<unsigned char>* out, std::string* error,
                   const std::string& path, void* user) {
    const SceneFiles& files = static_cast<FileAccess*>(user)->files;
    std::string problem;
    std::optional<uintmax_t> size = files.size(path, problem);
    if (size && *size > kMaxGltfBytes) problem = "larger than the 2 GiB limit";
    std::optional<FileBytes> bytes;
    if (problem.empty()) bytes = files.read(path, problem);
    if (!bytes) {
        static_cast<FileAccess*>(user)->note(path, problem);
        if (error) *error += "cannot read '" + path + "': " + problem + "\n";
        return false;
    }
    const std::string& data = bytes->bytes();
    out->assign(data.begin(), data.end());
    return true;
}

bool writeWholeFile(std::string* error, const std::string&,
                    const std::vector<unsigned char>&, void*) {
    if (error) *error += "illum writes no glTF files through tinygltf\n";
    return false;
}

// tinygltf's message, its "buffer[0]"-style names in the glTF file's own terms.
std::string tinygltfMessage(std::string text) {
    static const std::regex kNamed(
        R"(\b(buffer|bufferView|accessor|image|mesh|node|material|camera|texture|scene|light)\[)");
    text = std::regex_replace(text, kNamed, "$1s[");
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    for (char& c : text) {
        if (c == '\n') c = ';';
    }
    return text;
}

// The `illum` member of an object's extras (illum's own values, as `illum export` writes

}  // namespace

namespace detail {

// A buffer's file that could not be read, named at the buffer whose uri it is.
void GltfReader::failMissingFile(const std::string& bytes, bool binary,
                                 const FileAccess& access) const {
    std::string key = "buffers";
    if (!binary) {
        detail::Json json = detail::Json::parse(bytes, nullptr, false);
        const std::string directory = fs::path(path_).parent_path().string();
        if (json.is_object() && json.contains("buffers") && json["buffers"].is_array()) {
            for (size_t i = 0; i < json["buffers"].size(); ++i) {
                const detail::Json& buffer = json["buffers"][i];
                if (!buffer.is_object() || !buffer.contains("uri") ||
                    !buffer["uri"].is_string())
                    continue;
                std::string uri = buffer["uri"].get<std::string>();
                if (access.missing == uri ||
                    access.missing == (fs::path(directory) / uri).string()) {
                    key = index("buffers", i) + ".uri";
                    break;
                }
            }
        }
    }
    fail(key, "cannot read '" + access.missing + "': " + access.problem);
}

void GltfReader::load() {
    if (std::string problem = files_.problem(path_); !problem.empty())
        fail("", "cannot open the glTF file: " + problem);
    std::string problem;
    std::optional<uintmax_t> size = files_.size(path_, problem);
    if (!size) fail("", "cannot read the glTF file: " + problem);
    if (*size > kMaxGltfBytes) {
        fail("", "the file is " + std::to_string(*size) + " bytes; the limit is 2 GiB");
    }
    std::optional<FileBytes> file = files_.read(path_, problem);
    if (!file) fail("", "cannot read the glTF file: " + problem);
    const std::string& bytes = file->bytes();
    hash_ = sourceHashOf(bytes);

    FileAccess access{files_};
    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks(
        {&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, &access});
    loader.SetImageLoader(&GltfReader::keepImage, this);  // images stay undecoded
    loader.SetStoreOriginalJSONForExtrasAndExtensions(true);
    std::string error, warning;
    const std::string directory = fs::path(path_).parent_path().string();
    bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    if (bytes.size() > std::numeric_limits<unsigned int>::max())
        fail("", "the file is larger than tinygltf reads (4 GiB)");
    bool loaded = binary ? loader.LoadBinaryFromMemory(
                               &model_, &error, &warning,
                               reinterpret_cast<const unsigned char*>(bytes.data()),
                               static_cast<unsigned int>(bytes.size()), directory)
                         : loader.LoadASCIIFromString(
                               &model_, &error, &warning, bytes.data(),
                               static_cast<unsigned int>(bytes.size()), directory);
    if (!loaded && !access.missing.empty()) failMissingFile(bytes, binary, access);
    if (!loaded) {
        fail("", std::string(binary ? "not a valid .glb: " : "not a valid glTF file: ") +
                     tinygltfMessage(error.empty() ? warning : error));
    }
    if (!warning.empty()) warn(tinygltfMessage(warning));
    checkExtensions();
    for (const std::string& name : model_.extensionsUsed)
        quantized_ = quantized_ || name == "KHR_mesh_quantization";
    checkBufferViews();
    checkNodes();
}

const std::set<std::string>& supportedExtensions() {
    static const std::set<std::string> kSupported = {
        "KHR_lights_punctual",        "KHR_materials_ior",
        "KHR_materials_transmission", "KHR_materials_volume",
        "KHR_materials_specular",     "KHR_materials_emissive_strength",
        "KHR_texture_transform",      "KHR_mesh_quantization"};
    return kSupported;
}

void GltfReader::checkExtensions() const {
    for (size_t i = 0; i < model_.extensionsRequired.size(); ++i) {
        const std::string& name = model_.extensionsRequired[i];
        if (!supportedExtensions().count(name)) {
            fail(index("extensionsRequired", i),
                 "the file requires " + name +
                     ", which illum does not read (it reads KHR_lights_punctual, "
                     "KHR_materials_ior, _transmission, _volume, _specular and "
                     "_emissive_strength, and KHR_mesh_quantization)");
        }
    }
}

void GltfReader::checkBufferViews() const {
    for (size_t i = 0; i < model_.bufferViews.size(); ++i) {
        const tinygltf::BufferView& view = model_.bufferViews[i];
        const std::string key = index("bufferViews", i);
        if (view.buffer < 0 || size_t(view.buffer) >= model_.buffers.size()) {
            fail(key + ".buffer", "expected an index into buffers (" +
                                      std::to_string(model_.buffers.size()) +
                                      " of them), got " + std::to_string(view.buffer));
        }
        size_t bufferSize = model_.buffers[size_t(view.buffer)].data.size();
        if (view.byteOffset > bufferSize ||
            view.byteLength > bufferSize - view.byteOffset) {
            fail(key, "bytes " + std::to_string(view.byteOffset) + " to " +
                          std::to_string(view.byteOffset + view.byteLength) +
                          " are past the end of buffers[" + std::to_string(view.buffer) +
                          "] (" + std::to_string(bufferSize) + " bytes)");
        }
        if (view.byteStride != 0 &&
            (view.byteStride < 4 || view.byteStride > 252 || view.byteStride % 4 != 0)) {
            fail(key + ".byteStride", "expected a multiple of 4 in 4..252, got " +
                                          std::to_string(view.byteStride));
        }
    }
}

void GltfReader::checkNodes() {
    const size_t count = model_.nodes.size();
    parent_.assign(count, -1);
    for (size_t i = 0; i < count; ++i) {
        const tinygltf::Node& node = model_.nodes[i];
        const std::string key = index("nodes", i);
        for (size_t c = 0; c < node.children.size(); ++c) {
            int child = node.children[c];
            std::string childKey = key + ".children[" + std::to_string(c) + "]";
            if (child < 0 || size_t(child) >= count) {
                fail(childKey, "expected an index into nodes (" + std::to_string(count) +
                                   " of them), got " + std::to_string(child));
            }
            if (size_t(child) == i) fail(childKey, "a node cannot be its own child");
            if (parent_[size_t(child)] >= 0) {
                fail(childKey, "nodes[" + std::to_string(child) +
                                   "] is already a child of nodes[" +
                                   std::to_string(parent_[size_t(child)]) +
                                   "]; a glTF node has at most one parent");
            }
            parent_[size_t(child)] = int(i);
        }
        if (node.mesh >= 0 && size_t(node.mesh) >= model_.meshes.size()) {
            fail(key + ".mesh", "expected an index into meshes (" +
                                    std::to_string(model_.meshes.size()) +
                                    " of them), got " + std::to_string(node.mesh));
        }
        if (node.camera >= 0 && size_t(node.camera) >= model_.cameras.size()) {
            fail(key + ".camera", "expected an index into cameras (" +
                                      std::to_string(model_.cameras.size()) +
                                      " of them), got " + std::to_string(node.camera));
        }
        auto checkNumbers = [&](const std::vector<double>& values, size_t size,
                                const char* name) {
            if (!values.empty() && values.size() != size) {
                fail(key + "." + name, "expected " + std::to_string(size) +
                                           " numbers, got " +
                                           std::to_string(values.size()));
            }
            for (double v : values) {
                if (!std::isfinite(v)) fail(key + "." + name, "expected finite numbers");
            }
        };
        checkNumbers(node.translation, 3, "translation");
        checkNumbers(node.rotation, 4, "rotation");
        checkNumbers(node.scale, 3, "scale");
        checkNumbers(node.matrix, 16, "matrix");
        auto light = node.extensions.find("KHR_lights_punctual");
        if (light != node.extensions.end()) {
            const tinygltf::Value& value = light->second.Get("light");
            std::string lightKey = key + ".extensions.KHR_lights_punctual.light";
            if (!value.IsInt() || value.Get<int>() < 0 ||
                size_t(value.Get<int>()) >= model_.lights.size()) {
                fail(lightKey, "expected an index into the file's lights (" +
                                   std::to_string(model_.lights.size()) + " of them)");
            }
        }
        if (node.skin >= 0) warn(key + ": skins are not applied; the mesh is at rest");
    }
    // With one parent each, a cycle is a chain of parents that never ends.
    std::vector<uint8_t> state(count, 0);  // 0 unseen, 1 on the current chain, 2 done
    for (size_t start = 0; start < count; ++start) {
        std::vector<size_t> chain;
        int node = int(start);
        while (node >= 0 && state[size_t(node)] == 0) {
            state[size_t(node)] = 1;
            chain.push_back(size_t(node));
            node = parent_[size_t(node)];
        }
        if (node >= 0 && state[size_t(node)] == 1) {
            fail(index("nodes", size_t(node)) + ".children",
                 "the node hierarchy has a cycle through nodes[" + std::to_string(node) +
                     "]");
        }
        for (size_t n : chain) state[n] = 2;
    }
}

glm::dmat4 GltfReader::localTransform(size_t n) const {
    const tinygltf::Node& node = model_.nodes[n];
    if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());  // columns
    glm::dmat4 m(1.0);
    if (node.translation.size() == 3) {
        m = glm::translate(
            m, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
    }
    if (node.rotation.size() == 4) {
        glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1],
                     node.rotation[2]);  // glTF writes x, y, z, w
        double length = glm::length(q);
        if (!(length > 0.0)) {
            fail(index("nodes", n) + ".rotation", "expected a non-zero quaternion");
        }
        m *= glm::mat4_cast(q / length);
    }
    if (node.scale.size() == 3)
        m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
    return m;
}

std::vector<NodeInstance> GltfReader::instances() const {
    std::vector<int> roots;
    if (!model_.scenes.empty()) {
        int chosen = model_.defaultScene;
        if (chosen >= 0 && size_t(chosen) >= model_.scenes.size()) {
            fail("scene", "expected an index into scenes (" +
                              std::to_string(model_.scenes.size()) + " of them), got " +
                              std::to_string(chosen));
        }
        size_t s = chosen >= 0 ? size_t(chosen) : 0;
        const std::vector<int>& nodes = model_.scenes[s].nodes;
        for (size_t i = 0; i < nodes.size(); ++i) {
            std::string key = index("scenes", s) + ".nodes[" + std::to_string(i) + "]";
            if (nodes[i] < 0 || size_t(nodes[i]) >= model_.nodes.size()) {
                fail(key, "expected an index into nodes (" +
                              std::to_string(model_.nodes.size()) + " of them), got " +
                              std::to_string(nodes[i]));
            }
            if (parent_[size_t(nodes[i])] >= 0)
                fail(key, "a scene's node must be a root, not another node's child");
            roots.push_back(nodes[i]);
        }
    } else {
        for (size_t i = 0; i < model_.nodes.size(); ++i) {
            if (parent_[i] < 0) roots.push_back(int(i));
        }
    }
    std::vector<NodeInstance> result;
    std::set<int> seen;
    // Depth first, children in order, without recursion (a deep chain is no risk).
    std::vector<NodeInstance> stack;
    for (auto r = roots.rbegin(); r != roots.rend(); ++r) {
        if (!seen.insert(*r).second) continue;  // a root listed twice is placed once
        stack.push_back({size_t(*r), localTransform(size_t(*r))});
    }
    while (!stack.empty()) {
        NodeInstance instance = stack.back();
        stack.pop_back();
        result.push_back(instance);
        const std::vector<int>& children = model_.nodes[instance.node].children;
        for (auto c = children.rbegin(); c != children.rend(); ++c) {
            stack.push_back(
                {size_t(*c), instance.worldFromNode * localTransform(size_t(*c))});
        }
    }
    return result;
}

}  // namespace detail

bool isGltfPath(const std::string& path) {
    std::string lower = lowerCase(path);
    return endsWith(lower, ".gltf") || endsWith(lower, ".glb");
}

Scene parseGltfScene(const std::string& path, const SceneFiles& files,
                     const GltfSceneOptions& options, GltfContents* contents) {
    GltfReader reader(path, fs::path(path).filename().string(), files);
    reader.readVolumes(options.volume, "--gltf-volume closed");
    reader.load();
    std::vector<NodeInstance> instances = reader.instances();
    Scene scene;
    scene.sourcePath = path;
    scene.sourceHash = reader.hash();
    scene.materials = {Material{"default"}};  // as a scene file's materials[0]
    scene.settings.shadows = true;            // as glTF's lights cast them elsewhere
    reader.applySceneExtras(scene);
    GltfContents found;
    if (auto camera = reader.camera(instances, options.camera)) {
        scene.camera =
            reader.cameraSettings(camera->first, camera->second, scene.worldOrigin);
        found.camera = true;
    }
    glm::dmat4 sceneFromFile = glm::translate(glm::dmat4(1.0), -scene.worldOrigin);
    reader.addLights(instances, sceneFromFile, scene);
    reader.addExtrasLights(scene);
    found.lights = scene.lights.size();
    reader.addMeshes(instances, sceneFromFile, std::nullopt, std::nullopt, std::nullopt,
                     scene);
    syncMeshLights(scene);
    reader.addWarnings(scene);
    if (contents) *contents = found;
    return scene;
}

namespace detail {

void loadGltfObject(const GltfObjectSource& source, const glm::dmat4& sceneFromObject,
                    std::optional<uint32_t> overrideMaterial,
                    const std::optional<std::string>& meshName, std::optional<bool> thin,
                    bool lights, Scene& scene) {
    GltfReader reader(source.path, source.fileName, source.files);
    reader.readVolumes(source.volume, source.closedOption);
    reader.load();
    std::vector<NodeInstance> instances = reader.instances();
    reader.addMeshes(instances, sceneFromObject, overrideMaterial, meshName, thin, scene);
    if (lights) reader.addLights(instances, sceneFromObject, scene);
    reader.addWarnings(scene);
}

}  // namespace detail

}  // namespace illum
