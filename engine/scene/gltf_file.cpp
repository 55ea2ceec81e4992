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
#include "engine/scene/detail/json_value.h"
#include "engine/scene/detail/scene_sections.h"
#include "engine/scene/detail/text.h"
#include "engine/scene/detail/tinygltf.h"
#include "engine/scene/gltf_mapping.h"
#include "engine/scene/obj_file.h"
#include "engine/scene/scene_file.h"
#include "engine/scene/settings.h"

// glTF 2.0 through tinygltf, which parses the JSON, the .glb container and the buffers
// (read through SceneFiles by the callbacks below). Everything tinygltf leaves unchecked
// (indices into the arrays, the ranges of accessors and buffer views, the node graph)
// is checked here before it is used.

namespace illum {
namespace {

constexpr uintmax_t kMaxGltfBytes = uintmax_t(2) << 30;  // 2 GiB, each file
// All the triangles of one glTF file, instances counted: as the scene file's limit.
constexpr uint64_t kMaxGltfTriangles = uint64_t(1) << 25;
constexpr int kDefaultWidth = 640;
// An accessor without a bufferView holds zeros: its count is bounded by no buffer.
constexpr size_t kMaxZeroElements = size_t(1) << 25;

std::string index(const char* array, size_t i) {
    return std::string(array) + "[" + std::to_string(i) + "]";
}

// ---------------------------------------------------------------------------------------
// reading the files through SceneFiles

// The files tinygltf asks for, and the first it could not have with the reason.
struct FileAccess {
    const SceneFiles& files;
    std::string missing, problem;

    void note(const std::string& path, const std::string& why) {
        if (missing.empty()) missing = path, problem = why;
    }
};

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

// Textures are not read (the file's images are left undecoded).
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
    return true;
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
// them), read by the scene file's readers at `key` + ".extras.illum".
class IllumExtras {
  public:
    IllumExtras(const std::string& extrasJson, std::string key, const std::string& file)
        : key_(key.empty() ? "extras.illum" : key + ".extras.illum"), file_(file) {
        if (extrasJson.empty()) return;
        detail::Json extras = detail::Json::parse(extrasJson, nullptr, false);
        if (extras.is_object() && extras.contains("illum")) json_ = extras["illum"];
    }

    bool present() const { return !json_.is_null(); }
    detail::Value value() const { return {json_, key_, file_}; }
    std::optional<detail::Value> find(const char* member) const {
        if (!json_.is_object() || !json_.contains(member)) return std::nullopt;
        return value().member(member);
    }

  private:
    detail::Json json_;
    std::string key_;
    const std::string& file_;
};

// ---------------------------------------------------------------------------------------
// the model

// One primitive of a mesh, in the mesh's space, triangles already made.
struct MeshPart {
    std::vector<Vec3> positions;
    std::vector<Vec3> normals;  // empty: computed flat, as glTF asks
    std::vector<glm::uvec3> triangles;
    int material = -1;  // into the file's materials; -1 for the default
    // Primitives of one mesh often share their POSITION and NORMAL accessors (one per
    // material): a later one indexes the vertices of the first, part `sharedWith`, and
    // holds none of its own.
    int sharedWith = -1;
};

struct NodeInstance {
    size_t node = 0;
    glm::dmat4 worldFromNode{1.0};
};

class GltfReader {
  public:
    GltfReader(std::string path, std::string fileName, const SceneFiles& files)
        : path_(std::move(path)), fileName_(std::move(fileName)), files_(files) {}

    void load();
    // The default scene's nodes, each with its world transform (file space; the caller
    // places the file), in depth-first order.
    std::vector<NodeInstance> instances() const;

    // Appends the meshes of `instances`, placed by sceneFromFile, to `scene`; each
    // primitive's material is `overrideMaterial` or its own, mapped once.
    void addMeshes(const std::vector<NodeInstance>& instances,
                   const glm::dmat4& sceneFromFile,
                   std::optional<uint32_t> overrideMaterial,
                   const std::optional<std::string>& meshName, std::optional<bool> thin,
                   Scene& scene);
    void addLights(const std::vector<NodeInstance>& instances,
                   const glm::dmat4& sceneFromFile, Scene& scene) const;
    // The perspective camera chosen by `selector` ("" the first), with its node's world
    // transform; nullopt when the file has none.
    std::optional<std::pair<size_t, glm::dmat4>> camera(
        const std::vector<NodeInstance>& instances, const std::string& selector) const;
    CameraSettings cameraSettings(size_t camera, const glm::dmat4& worldFromNode,
                                  glm::dvec3& eye) const;

    // The file's extras.illum: ambient, background, render settings and fog.
    void applySceneExtras(Scene& scene) const {
        IllumExtras extras(model_.extras_json_string, "", path_);
        if (!extras.present()) return;
        detail::ObjectReader object(extras.value(),
                                    {"ambient", "background", "render", "fog"});
        if (auto v = object.find("ambient"))
            scene.ambientIntensity = detail::readColor(*v);
        if (auto v = object.find("background")) scene.background = detail::readColor(*v);
        if (auto v = object.find("render")) detail::readRender(*v, scene);
        if (auto v = object.find("fog")) scene.fog = detail::readFog(*v);
    }

    const std::string& hash() const { return hash_; }

    void addWarnings(Scene& scene) const {
        for (const std::string& warning : warnings_) scene.warnings.push_back(warning);
    }

  private:
    [[noreturn]] void fail(const std::string& key, const std::string& message) const {
        throw SceneError(path_, key, message);
    }
    void warn(const std::string& message) const {
        warnings_.push_back(fileName_ + ": " + message);
    }

    void failMissingFile(const std::string& bytes, bool binary,
                         const FileAccess& access) const;
    void checkExtensions() const;
    void checkBufferViews() const;
    void checkNodes();
    glm::dmat4 localTransform(size_t node) const;

    // The bytes of accessor `a`'s elements, checked against what `use` needs.
    struct AccessorView {
        const unsigned char* data = nullptr;  // nullptr: no bufferView, all zeros
        size_t count = 0, stride = 0;
        int componentType = 0;
    };
    AccessorView accessor(int a, const std::string& use, std::initializer_list<int> types,
                          std::initializer_list<int> componentTypes) const;
    std::vector<Vec3> readVec3(int a, const std::string& use) const;
    std::vector<uint32_t> readIndices(int a, const std::string& use) const;
    const std::vector<MeshPart>& meshParts(size_t mesh);
    uint32_t materialId(int material, Scene& scene);
    Material mapMaterial(size_t m) const;

    std::string path_, fileName_;
    const SceneFiles& files_;
    tinygltf::Model model_;
    std::vector<int> parent_;  // per node, -1 for none
    std::map<size_t, std::vector<MeshPart>> parts_;
    std::map<int, uint32_t> materialIds_;  // glTF material (-1: default) -> scene's
    mutable std::vector<std::string> warnings_;
    bool warnedTextures_ = false;
    bool quantized_ = false;  // KHR_mesh_quantization: integer positions and normals
    std::string hash_;        // of the file's bytes (Scene::sourceHash)
};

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
    loader.SetImageLoader(&skipImage, nullptr);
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

// ---------------------------------------------------------------------------------------
// accessors

size_t componentSize(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return 4;
        default:
            return 0;
    }
}

size_t componentCount(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return 1;
        case TINYGLTF_TYPE_VEC2:
            return 2;
        case TINYGLTF_TYPE_VEC3:
            return 3;
        case TINYGLTF_TYPE_VEC4:
            return 4;
        default:
            return 0;
    }
}

GltfReader::AccessorView GltfReader::accessor(
    int a, const std::string& use, std::initializer_list<int> types,
    std::initializer_list<int> componentTypes) const {
    if (a < 0 || size_t(a) >= model_.accessors.size()) {
        fail(use, "expected an index into accessors (" +
                      std::to_string(model_.accessors.size()) + " of them), got " +
                      std::to_string(a));
    }
    const tinygltf::Accessor& accessor = model_.accessors[size_t(a)];
    const std::string key = index("accessors", size_t(a));
    if (std::find(types.begin(), types.end(), accessor.type) == types.end())
        fail(key + ".type", "not the element type " + use + " needs");
    if (std::find(componentTypes.begin(), componentTypes.end(), accessor.componentType) ==
        componentTypes.end()) {
        fail(key + ".componentType", "not a component type " + use +
                                         " can have here (got " +
                                         std::to_string(accessor.componentType) + ")");
    }
    if (accessor.sparse.isSparse) fail(key + ".sparse", "sparse accessors are not read");
    AccessorView view;
    view.count = accessor.count;
    view.componentType = accessor.componentType;
    const size_t element =
        componentSize(accessor.componentType) * componentCount(accessor.type);
    view.stride = element;
    if (accessor.bufferView < 0) {  // all zeros, as glTF says, but not without end
        if (view.count > kMaxZeroElements) {
            fail(key + ".count", std::to_string(view.count) +
                                     " elements without a bufferView; at most " +
                                     std::to_string(kMaxZeroElements) + " are read");
        }
        return view;
    }
    if (size_t(accessor.bufferView) >= model_.bufferViews.size()) {
        fail(key + ".bufferView", "expected an index into bufferViews (" +
                                      std::to_string(model_.bufferViews.size()) +
                                      " of them), got " +
                                      std::to_string(accessor.bufferView));
    }
    const tinygltf::BufferView& bufferView =
        model_.bufferViews[size_t(accessor.bufferView)];
    if (bufferView.byteStride != 0) {
        if (bufferView.byteStride < element) {
            fail(index("bufferViews", size_t(accessor.bufferView)) + ".byteStride",
                 "smaller than the elements of " + key);
        }
        view.stride = bufferView.byteStride;
    }
    // The last element must end inside the view: offset + stride (count - 1) + element.
    if (view.count > 0) {
        const size_t length = bufferView.byteLength;
        bool fits =
            accessor.byteOffset <= length && element <= length - accessor.byteOffset;
        if (fits) {
            size_t room = length - accessor.byteOffset - element;
            fits = view.count - 1 <= room / view.stride;
        }
        if (!fits) {
            fail(key, std::to_string(view.count) + " elements from byte " +
                          std::to_string(accessor.byteOffset) +
                          " do not fit in bufferViews[" +
                          std::to_string(accessor.bufferView) + "] (" +
                          std::to_string(length) + " bytes)");
        }
    }
    if (accessor.byteOffset % componentSize(accessor.componentType) != 0 ||
        bufferView.byteOffset % componentSize(accessor.componentType) != 0) {
        fail(key + ".byteOffset", "not aligned to its components");
    }
    const tinygltf::Buffer& buffer = model_.buffers[size_t(bufferView.buffer)];
    view.data = buffer.data.data() + bufferView.byteOffset + accessor.byteOffset;
    return view;
}

// One component: a float, or with KHR_mesh_quantization an integer, normalized (to
// [-1, 1] or [0, 1], as glTF says) when the accessor says so.
float readComponent(const unsigned char* p, int componentType, bool normalized) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            int8_t v;
            std::memcpy(&v, p, 1);
            return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return normalized ? float(*p) / 255.0f : float(*p);
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            int16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            uint16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? float(v) / 65535.0f : float(v);
        }
        default: {
            float v;
            std::memcpy(&v, p, 4);
            return v;
        }
    }
}

std::vector<Vec3> GltfReader::readVec3(int a, const std::string& use) const {
    const bool quantized = quantized_;
    AccessorView view =
        quantized
            ? accessor(
                  a, use, {TINYGLTF_TYPE_VEC3},
                  {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE,
                   TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT,
                   TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT})
            : accessor(a, use, {TINYGLTF_TYPE_VEC3}, {TINYGLTF_COMPONENT_TYPE_FLOAT});
    std::vector<Vec3> values(view.count, Vec3(0.0f));
    if (!view.data) return values;
    const bool normalized = model_.accessors[size_t(a)].normalized;
    const size_t size = componentSize(view.componentType);
    for (size_t i = 0; i < view.count; ++i) {
        const unsigned char* element = view.data + i * view.stride;
        Vec3 v(readComponent(element, view.componentType, normalized),
               readComponent(element + size, view.componentType, normalized),
               readComponent(element + 2 * size, view.componentType, normalized));
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
            fail(index("accessors", size_t(a)),
                 "element " + std::to_string(i) + " is not finite (" + use + ")");
        }
        values[i] = v;
    }
    return values;
}

std::vector<uint32_t> GltfReader::readIndices(int a, const std::string& use) const {
    AccessorView view = accessor(
        a, use, {TINYGLTF_TYPE_SCALAR},
        {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
         TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT});
    std::vector<uint32_t> values(view.count, 0);
    if (!view.data) return values;
    for (size_t i = 0; i < view.count; ++i) {
        const unsigned char* p = view.data + i * view.stride;
        if (view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
            values[i] = *p;
        } else if (view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
            uint16_t v;
            std::memcpy(&v, p, 2);
            values[i] = v;
        } else {
            std::memcpy(&values[i], p, 4);
        }
    }
    return values;
}

// ---------------------------------------------------------------------------------------
// meshes

const char* modeName(int mode) {
    switch (mode) {
        case TINYGLTF_MODE_POINTS:
            return "points";
        case TINYGLTF_MODE_LINE:
            return "lines";
        case TINYGLTF_MODE_LINE_LOOP:
            return "line loops";
        case TINYGLTF_MODE_LINE_STRIP:
            return "line strips";
        default:
            return "an unknown mode";
    }
}

const std::vector<MeshPart>& GltfReader::meshParts(size_t m) {
    auto found = parts_.find(m);
    if (found != parts_.end()) return found->second;
    std::vector<MeshPart> parts;
    std::map<std::pair<int, int>, size_t> firstParts;  // (POSITION, NORMAL) -> its part
    const tinygltf::Mesh& mesh = model_.meshes[m];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
        const tinygltf::Primitive& primitive = mesh.primitives[p];
        const std::string key =
            index("meshes", m) + ".primitives[" + std::to_string(p) + "]";
        int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            warn(key + ": " + modeName(mode) + " are not drawn");
            continue;
        }
        auto position = primitive.attributes.find("POSITION");
        if (position == primitive.attributes.end())
            fail(key + ".attributes", "a triangle primitive needs POSITION");
        MeshPart part;
        auto normal = primitive.attributes.find("NORMAL");
        const std::pair<int, int> accessors{
            position->second, normal != primitive.attributes.end() ? normal->second : -1};
        auto first = firstParts.find(accessors);
        if (first != firstParts.end()) part.sharedWith = int(first->second);
        if (part.sharedWith < 0)
            part.positions = readVec3(position->second, key + ".attributes.POSITION");
        const size_t vertices = part.sharedWith >= 0
                                    ? parts[size_t(part.sharedWith)].positions.size()
                                    : part.positions.size();
        if (part.sharedWith < 0 && normal != primitive.attributes.end()) {
            part.normals = readVec3(normal->second, key + ".attributes.NORMAL");
            if (part.normals.size() != vertices) {
                fail(index("accessors", size_t(normal->second)) + ".count",
                     "NORMAL has " + std::to_string(part.normals.size()) +
                         " elements, POSITION " + std::to_string(vertices));
            }
            bool usable = std::all_of(part.normals.begin(), part.normals.end(),
                                      [](Vec3 n) { return glm::length(n) > 1e-12f; });
            if (!usable) {
                warn(key + ".attributes.NORMAL: zero normals; computed instead");
                part.normals.clear();
            }
            for (Vec3& n : part.normals) n = glm::normalize(n);
        }
        std::vector<uint32_t> corners;
        if (primitive.indices >= 0) {
            corners = readIndices(primitive.indices, key + ".indices");
            for (size_t i = 0; i < corners.size(); ++i) {
                if (corners[i] >= vertices) {
                    fail(index("accessors", size_t(primitive.indices)),
                         "index " + std::to_string(i) + " is " +
                             std::to_string(corners[i]) + ", past the " +
                             std::to_string(vertices) + " vertices of " + key);
                }
            }
        } else {
            if (vertices > std::numeric_limits<uint32_t>::max())
                fail(key, "too many vertices");
            corners.resize(vertices);
            for (size_t i = 0; i < vertices; ++i) corners[i] = uint32_t(i);
        }
        auto add = [&](uint32_t a, uint32_t b, uint32_t c) {
            if (a != b && b != c && a != c) part.triangles.push_back({a, b, c});
        };
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            for (size_t i = 0; i + 2 < corners.size(); i += 3)
                add(corners[i], corners[i + 1], corners[i + 2]);
        } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            for (size_t i = 0; i + 2 < corners.size(); ++i) {
                if (i % 2 == 0) {
                    add(corners[i], corners[i + 1], corners[i + 2]);
                } else {
                    add(corners[i + 1], corners[i], corners[i + 2]);
                }
            }
        } else {
            for (size_t i = 1; i + 1 < corners.size(); ++i)
                add(corners[0], corners[i], corners[i + 1]);
        }
        if (part.triangles.size() > kMaxGltfTriangles) {
            fail(key, std::to_string(part.triangles.size()) +
                          " triangles; a scene holds at most " +
                          std::to_string(kMaxGltfTriangles));
        }
        if (primitive.material >= 0 &&
            size_t(primitive.material) >= model_.materials.size()) {
            fail(key + ".material", "expected an index into materials (" +
                                        std::to_string(model_.materials.size()) +
                                        " of them), got " +
                                        std::to_string(primitive.material));
        }
        part.material = primitive.material;
        if (part.sharedWith < 0 && !part.normals.empty())
            firstParts.emplace(accessors, parts.size());
        if (part.sharedWith < 0 && part.normals.empty()) {
            // glTF: without normals, flat ones. Each triangle gets its own corners.
            MeshPart flat;
            flat.material = part.material;
            for (const glm::uvec3& t : part.triangles) {
                uint32_t base = uint32_t(flat.positions.size());
                for (int corner = 0; corner < 3; ++corner)
                    flat.positions.push_back(part.positions[t[corner]]);
                flat.triangles.push_back({base, base + 1, base + 2});
            }
            part = std::move(flat);
        }
        parts.push_back(std::move(part));
    }
    return parts_.emplace(m, std::move(parts)).first->second;
}

Color colorOf(const std::vector<double>& values, Color fallback) {
    if (values.size() < 3) return fallback;
    return Color(float(values[0]), float(values[1]), float(values[2]));
}

// A number in an extension's object, or `fallback`.
double extensionNumber(const tinygltf::ExtensionMap& extensions, const char* extension,
                       const char* key, double fallback) {
    auto found = extensions.find(extension);
    if (found == extensions.end() || !found->second.Has(key)) return fallback;
    const tinygltf::Value& value = found->second.Get(key);
    return value.IsNumber() ? value.GetNumberAsDouble() : fallback;
}

Color extensionColor(const tinygltf::ExtensionMap& extensions, const char* extension,
                     const char* key, Color fallback) {
    auto found = extensions.find(extension);
    if (found == extensions.end() || !found->second.Has(key)) return fallback;
    const tinygltf::Value& value = found->second.Get(key);
    if (!value.IsArray() || value.ArrayLen() < 3) return fallback;
    Color color;
    for (int i = 0; i < 3; ++i) {
        if (!value.Get(i).IsNumber()) return fallback;
        color[i] = float(value.Get(i).GetNumberAsDouble());
    }
    return color;
}

bool hasTexture(const tinygltf::Material& m) {
    return m.pbrMetallicRoughness.baseColorTexture.index >= 0 ||
           m.pbrMetallicRoughness.metallicRoughnessTexture.index >= 0 ||
           m.normalTexture.index >= 0 || m.occlusionTexture.index >= 0 ||
           m.emissiveTexture.index >= 0;
}

// The mapping of docs/scene-format.md's glTF table; values outside their ranges are
// clamped into them, as a viewer would.
Material GltfReader::mapMaterial(size_t m) const {
    const tinygltf::Material& source = model_.materials[m];
    IllumExtras extras(source.extras_json_string, index("materials", m), path_);
    if (extras.present()) {
        return detail::readMaterial(
            extras.value(),
            fileName_ + ":" +
                (source.name.empty() ? index("materials", m) : source.name));
    }
    const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
    auto unit = [](double x) {
        return std::isfinite(x) ? float(std::clamp(x, 0.0, 1.0)) : 0.0f;
    };
    auto unitColor = [&](Color c) { return Color(unit(c.r), unit(c.g), unit(c.b)); };
    Material material;
    material.name =
        fileName_ + ":" + (source.name.empty() ? index("materials", m) : source.name);
    Color base = unitColor(colorOf(pbr.baseColorFactor, Color(1.0f)));
    float alpha = pbr.baseColorFactor.size() == 4 ? unit(pbr.baseColorFactor[3]) : 1.0f;
    double ior = extensionNumber(source.extensions, "KHR_materials_ior", "ior", 1.5);
    if (!(ior >= 1.0 && ior <= 10.0)) ior = 1.5;
    float specular = unit(extensionNumber(source.extensions, "KHR_materials_specular",
                                          "specularFactor", 1.0));
    Color specularColor = extensionColor(source.extensions, "KHR_materials_specular",
                                         "specularColorFactor", Color(1.0f));
    specularColor = glm::clamp(specularColor, Color(0.0f), Color(1e6f));
    GltfSurface surface = surfaceFromMetallicRoughness(
        base, unit(pbr.metallicFactor), float(ior), specular, specularColor);
    material.diffuse = surface.diffuse;
    material.ambient = surface.diffuse;  // ambient light reflects as diffuse light does
    material.specular = surface.specular;
    material.specularForm = SpecularForm::Halfway;
    material.shininess = shininessFromRoughness(unit(pbr.roughnessFactor));
    double strength = extensionNumber(
        source.extensions, "KHR_materials_emissive_strength", "emissiveStrength", 1.0);
    if (!(strength >= 0.0 && strength < 1e30)) strength = 1.0;
    material.emission =
        unitColor(colorOf(source.emissiveFactor, Color(0.0f))) * float(strength);
    material.refractiveIndex = float(ior);
    float transmission = unit(extensionNumber(
        source.extensions, "KHR_materials_transmission", "transmissionFactor", 0.0));
    float blend = source.alphaMode == "BLEND" ? 1.0f - alpha : 0.0f;
    material.transparency = std::max(transmission, blend);
    if (material.transparency > 0.0f) {
        double thickness = extensionNumber(source.extensions, "KHR_materials_volume",
                                           "thicknessFactor", 0.0);
        bool volume = transmission > 0.0f && std::isfinite(thickness) && thickness > 0.0;
        // glTF: transmission without a volume is a thin wall; so is an alpha blend.
        material.thin = !volume;
        Color filter = base;
        if (volume) {
            Color attenuation =
                unitColor(extensionColor(source.extensions, "KHR_materials_volume",
                                         "attenuationColor", Color(1.0f)));
            double distance = extensionNumber(source.extensions, "KHR_materials_volume",
                                              "attenuationDistance",
                                              std::numeric_limits<double>::infinity());
            if (std::isfinite(distance) && distance > 0.0) {
                // attenuationColor is what white light becomes over attenuationDistance;
                // the thickness is crossed at two surfaces, each filtering half of it.
                double exponent = thickness / (2.0 * distance);
                for (int c = 0; c < 3; ++c)
                    filter[c] *= float(std::pow(double(attenuation[c]), exponent));
            }
        }
        material.transmissionFilter = unitColor(filter);
    }
    return material;
}

uint32_t GltfReader::materialId(int material, Scene& scene) {
    auto found = materialIds_.find(material);
    if (found != materialIds_.end()) return found->second;
    Material mapped;
    if (material < 0) {
        if (!scene.materials.empty()) return materialIds_[material] = 0;  // the scene's
        mapped.name = "default";  // illum's grey, not glTF's rough metal
    } else {
        mapped = mapMaterial(size_t(material));
        if (!warnedTextures_ && hasTexture(model_.materials[size_t(material)])) {
            warnedTextures_ = true;
            warn("textures are ignored; each material uses its factors alone (first: " +
                 index("materials", size_t(material)) + ")");
        }
    }
    uint32_t id = uint32_t(scene.materials.size());
    scene.materials.push_back(std::move(mapped));
    materialIds_[material] = id;
    return id;
}

void GltfReader::addMeshes(const std::vector<NodeInstance>& instances,
                           const glm::dmat4& sceneFromFile,
                           std::optional<uint32_t> overrideMaterial,
                           const std::optional<std::string>& meshName,
                           std::optional<bool> thin, Scene& scene) {
    uint64_t triangles = 0;
    for (const NodeInstance& instance : instances) {
        const tinygltf::Node& node = model_.nodes[instance.node];
        if (node.mesh < 0) continue;
        const std::vector<MeshPart>& parts = meshParts(size_t(node.mesh));
        TriangleMesh mesh;
        const std::string& glTFName = model_.meshes[size_t(node.mesh)].name;
        mesh.name =
            meshName.value_or(fileName_ + ":" +
                              (!node.name.empty()  ? node.name
                               : !glTFName.empty() ? glTFName
                                                   : index("nodes", instance.node)));
        mesh.thin = thin;
        IllumExtras extras(node.extras_json_string, index("nodes", instance.node), path_);
        if (auto v = extras.find("thin"); v && !thin) mesh.thin = detail::readBool(*v);
        bool computeNormals = false;
        std::vector<uint32_t> bases(parts.size(), 0);  // each part's first vertex
        for (size_t p = 0; p < parts.size(); ++p) {
            const MeshPart& part = parts[p];
            triangles += part.triangles.size();
            if (triangles + scene.triangleCount() > kMaxGltfTriangles) {
                fail(index("nodes", instance.node) + ".mesh",
                     "the scene would have more than " +
                         std::to_string(kMaxGltfTriangles) + " triangles");
            }
            uint32_t id =
                overrideMaterial ? *overrideMaterial : materialId(part.material, scene);
            if (part.sharedWith >= 0) {
                bases[p] = bases[size_t(part.sharedWith)];
            } else {
                bases[p] = uint32_t(mesh.positions.size());
                mesh.positions.insert(mesh.positions.end(), part.positions.begin(),
                                      part.positions.end());
                if (part.normals.empty()) {
                    computeNormals = true;
                    mesh.normals.resize(mesh.positions.size(), Vec3(0, 0, 1));
                } else {
                    mesh.normals.insert(mesh.normals.end(), part.normals.begin(),
                                        part.normals.end());
                }
            }
            const uint32_t base = bases[p];
            for (const glm::uvec3& t : part.triangles) {
                mesh.triangles.push_back(t + glm::uvec3(base));
                mesh.materialIds.push_back(id);
            }
        }
        if (mesh.triangles.empty()) continue;
        if (!transformMesh(mesh, sceneFromFile * instance.worldFromNode)) {
            fail(index("nodes", instance.node),
                 "a transformed vertex position does not fit in a float (about 3.4e38), "
                 "measured from the camera eye");
        }
        if (computeNormals) {
            // Flat parts have their own corners: their computed normals are the faces'.
            std::vector<Vec3> given = mesh.normals;
            computeVertexNormals(mesh);
            size_t v = 0;
            for (const MeshPart& part : parts) {
                if (!part.normals.empty()) {
                    std::copy(given.begin() + long(v),
                              given.begin() + long(v + part.positions.size()),
                              mesh.normals.begin() + long(v));
                }
                v += part.positions.size();
            }
        }
        scene.meshes.push_back(std::move(mesh));
    }
}

void GltfReader::addLights(const std::vector<NodeInstance>& instances,
                           const glm::dmat4& sceneFromFile, Scene& scene) const {
    for (const NodeInstance& instance : instances) {
        const tinygltf::Node& node = model_.nodes[instance.node];
        auto extension = node.extensions.find("KHR_lights_punctual");
        if (extension == node.extensions.end()) continue;
        size_t l = size_t(extension->second.Get("light").Get<int>());  // checked
        const tinygltf::Light& light = model_.lights[l];
        const std::string key =
            "extensions.KHR_lights_punctual.lights[" + std::to_string(l) + "]";
        if (!(std::isfinite(light.intensity) && light.intensity >= 0.0))
            fail(key + ".intensity", "expected a finite number >= 0");
        Color color = colorOf(light.color, Color(1.0f));
        if (!(glm::all(glm::greaterThanEqual(color, Color(0.0f))) &&
              glm::all(glm::lessThan(color, Color(1e30f))))) {
            fail(key + ".color", "expected three finite numbers >= 0");
        }
        Color intensity = color * float(light.intensity);
        IllumExtras extras(light.extras_json_string, key, path_);
        std::optional<bool> castShadows;
        if (auto v = extras.find("castShadows")) castShadows = detail::readBool(*v);
        auto attenuation = [&](std::optional<double> range) {
            if (auto v = extras.find("attenuation")) return detail::readAttenuation(*v);
            return attenuationForRange(range);
        };
        glm::dmat4 sceneFromNode = sceneFromFile * instance.worldFromNode;
        glm::dvec3 position(sceneFromNode * glm::dvec4(0.0, 0.0, 0.0, 1.0));
        glm::dvec3 axis = glm::dmat3(sceneFromNode) * glm::dvec3(0.0, 0.0, -1.0);
        double axisLength = glm::length(axis);
        if (!(axisLength > 0.0) || !std::isfinite(axisLength))
            fail(index("nodes", instance.node), "the light's node transform is singular");
        Vec3 direction(axis / axisLength);
        std::optional<double> range;
        if (light.range > 0.0 && std::isfinite(light.range))
            range = light.range;  // not scaled by the node, as KHR_lights_punctual says
        if (light.type == "directional") {
            scene.lights.push_back(DirectionalLight{intensity, direction, castShadows});
        } else if (light.type == "point") {
            scene.lights.push_back(
                PointLight{intensity, Vec3(position), attenuation(range), castShadows});
        } else if (light.type == "spot") {
            double inner = light.spot.innerConeAngle, outer = light.spot.outerConeAngle;
            constexpr double kHalfPi = 1.57079632679489661923;
            if (!(outer > 0.0 && outer <= kHalfPi))
                fail(key + ".spot.outerConeAngle", "expected an angle in (0, pi/2]");
            if (!(inner >= 0.0 && inner < outer))
                fail(key + ".spot.innerConeAngle",
                     "expected an angle in [0, outerConeAngle)");
            SpotConeFit fit = fitSpotCone(inner, outer);
            SpotLight spot;
            spot.intensity = intensity;
            spot.position = Vec3(position);
            spot.axis = direction;
            spot.cosCutoff = fit.cosCutoff;
            spot.angularExponent = fit.angularExponent;
            spot.attenuation = attenuation(range);
            spot.castShadows = castShadows;
            if (auto v = extras.find("cutoff")) {
                constexpr double kDegrees = 3.14159265358979323846 / 180.0;
                spot.cosCutoff = float(std::cos(
                    detail::readNumber(*v, detail::Interval{0.0, 180.0}) * kDegrees));
            }
            if (auto v = extras.find("exponent"))
                spot.angularExponent = detail::readNumber(*v, detail::kNonNegative);
            scene.lights.push_back(spot);
        } else {
            fail(key + ".type",
                 "expected point, spot or directional, got '" + light.type + "'");
        }
    }
}

std::optional<std::pair<size_t, glm::dmat4>> GltfReader::camera(
    const std::vector<NodeInstance>& instances, const std::string& selector) const {
    // Each camera with the first node that places it.
    std::map<size_t, glm::dmat4> placed;
    for (const NodeInstance& instance : instances) {
        int c = model_.nodes[instance.node].camera;
        if (c >= 0) placed.emplace(size_t(c), instance.worldFromNode);
    }
    std::vector<std::string> usable;
    for (const auto& [c, transform] : placed) {
        const tinygltf::Camera& camera = model_.cameras[c];
        if (camera.type != "perspective") continue;
        usable.push_back(std::to_string(c) +
                         (camera.name.empty() ? "" : " '" + camera.name + "'"));
    }
    for (const auto& [c, transform] : placed) {
        if (model_.cameras[c].type != "perspective")
            warn(index("cameras", c) + " is not a perspective camera; it is not used");
    }
    auto isChosen = [&](size_t c) {
        if (selector.empty()) return true;
        if (model_.cameras[c].name == selector) return true;
        auto digit = [](char ch) { return ch >= '0' && ch <= '9'; };
        return std::all_of(selector.begin(), selector.end(), digit) &&
               selector.size() < 10 && std::stoul(selector) == c;
    };
    for (const auto& [c, transform] : placed) {
        if (model_.cameras[c].type == "perspective" && isChosen(c))
            return std::pair{c, transform};
    }
    if (!selector.empty()) {
        throw SceneError(
            path_, "cameras",
            "no perspective camera in the scene is named or numbered '" + selector +
                "'; the scene's: " +
                (usable.empty() ? std::string("none") : listWithLimit(usable, 20)));
    }
    return std::nullopt;
}

CameraSettings GltfReader::cameraSettings(size_t c, const glm::dmat4& worldFromNode,
                                          glm::dvec3& eye) const {
    const tinygltf::PerspectiveCamera& perspective = model_.cameras[c].perspective;
    const std::string key = index("cameras", c) + ".perspective";
    constexpr double kPi = 3.14159265358979323846;
    if (!(perspective.yfov > 0.0 && perspective.yfov < kPi))
        fail(key + ".yfov", "expected an angle in (0, pi) radians");
    CameraSettings camera;
    camera.fovYDegrees = float(perspective.yfov * 180.0 / kPi);
    camera.width = kDefaultWidth;
    camera.height = kDefaultWidth * 3 / 4;
    if (perspective.aspectRatio != 0.0) {
        double aspect = perspective.aspectRatio;
        if (!(aspect >= 1.0 / kDefaultWidth && aspect <= kMaxImageSide))
            fail(key + ".aspectRatio", "expected a number > 0 that gives an image");
        camera.height = std::max(1, int(std::lround(kDefaultWidth / aspect)));
        if (camera.height > kMaxImageSide) camera.height = kMaxImageSide;
    }
    IllumExtras extras(model_.cameras[c].extras_json_string, index("cameras", c), path_);
    if (auto v = extras.find("width"))
        camera.width = detail::readInteger(*v, 1, kMaxImageSide);
    if (auto v = extras.find("height"))
        camera.height = detail::readInteger(*v, 1, kMaxImageSide);
    eye = glm::dvec3(worldFromNode * glm::dvec4(0.0, 0.0, 0.0, 1.0));
    glm::dvec3 forward = glm::dmat3(worldFromNode) * glm::dvec3(0.0, 0.0, -1.0);
    glm::dvec3 up = glm::dmat3(worldFromNode) * glm::dvec3(0.0, 1.0, 0.0);
    double forwardLength = glm::length(forward), upLength = glm::length(up);
    if (!(forwardLength > 0.0 && upLength > 0.0 && std::isfinite(forwardLength) &&
          std::isfinite(upLength) && std::isfinite(eye.x + eye.y + eye.z)) ||
        glm::length(glm::cross(forward / forwardLength, up / upLength)) < 1e-6) {
        fail(index("cameras", c), "the camera's node transform is singular");
    }
    camera.eye = Vec3(0.0f);
    camera.lookAt = Vec3(forward / forwardLength);
    camera.up = Vec3(up / upLength);
    return camera;
}

}  // namespace

bool isGltfPath(const std::string& path) {
    std::string lower = lowerCase(path);
    return endsWith(lower, ".gltf") || endsWith(lower, ".glb");
}

Scene parseGltfScene(const std::string& path, const SceneFiles& files,
                     const GltfSceneOptions& options, GltfContents* contents) {
    GltfReader reader(path, fs::path(path).filename().string(), files);
    reader.load();
    std::vector<NodeInstance> instances = reader.instances();
    Scene scene;
    scene.sourcePath = path;
    scene.sourceHash = reader.hash();
    scene.materials = {Material{"default"}};  // as a scene file's materials[0]
    reader.applySceneExtras(scene);
    GltfContents found;
    if (auto camera = reader.camera(instances, options.camera)) {
        scene.camera =
            reader.cameraSettings(camera->first, camera->second, scene.worldOrigin);
        found.camera = true;
    }
    glm::dmat4 sceneFromFile = glm::translate(glm::dmat4(1.0), -scene.worldOrigin);
    reader.addMeshes(instances, sceneFromFile, std::nullopt, std::nullopt, std::nullopt,
                     scene);
    reader.addLights(instances, sceneFromFile, scene);
    found.lights = scene.lights.size();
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
    reader.load();
    std::vector<NodeInstance> instances = reader.instances();
    reader.addMeshes(instances, sceneFromObject, overrideMaterial, meshName, thin, scene);
    if (lights) reader.addLights(instances, sceneFromObject, scene);
    reader.addWarnings(scene);
}

}  // namespace detail

}  // namespace illum
