#pragma once
// Private to engine/scene/: the glTF reader that gltf_file.cpp (the file, its checks, the
// node graph), gltf_accessors.cpp (accessors and mesh primitives), gltf_materials.cpp
// (materials) and gltf_nodes.cpp (meshes, lights and cameras placed by their nodes)
// share.

#include <cstdint>
#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/error.h"
#include "engine/math/types.h"
#include "engine/scene/detail/json_value.h"
#include "engine/scene/detail/scene_sections.h"
#include "engine/scene/detail/tinygltf.h"
#include "engine/scene/gltf_file.h"
#include "engine/scene/scene.h"
#include "engine/scene/scene_files.h"

namespace illum::detail {

constexpr uintmax_t kMaxGltfBytes = uintmax_t(2) << 30;  // 2 GiB, each file
// All the triangles of one glTF file, instances counted: as the scene file's limit.
constexpr uint64_t kMaxGltfTriangles = uint64_t(1) << 25;
constexpr int kDefaultWidth = 640;
// An accessor without a bufferView holds zeros: its count is bounded by no buffer.
constexpr size_t kMaxZeroElements = size_t(1) << 25;

inline std::string index(const char* array, size_t i) {
    return std::string(array) + "[" + std::to_string(i) + "]";
}

// A glTF colour (the first three numbers), or `fallback` when there are fewer.
inline Color colorOf(const std::vector<double>& values, Color fallback) {
    if (values.size() < 3) return fallback;
    return Color(float(values[0]), float(values[1]), float(values[2]));
}

// The files tinygltf asks for, and the first it could not have with the reason.
struct FileAccess {
    const SceneFiles& files;
    std::string missing, problem;

    void note(const std::string& path, const std::string& why) {
        if (missing.empty()) missing = path, problem = why;
    }
};

// them), read by the scene file's readers at `key` + ".extras.illum".
class IllumExtras {
  public:
    IllumExtras(const std::string& extrasJson, std::string key, const std::string& file)
        : key_(key.empty() ? "extras.illum" : key + ".extras.illum"), file_(file) {
        if (extrasJson.empty()) return;
        Json extras = Json::parse(extrasJson, nullptr, false);
        if (extras.is_object() && extras.contains("illum")) json_ = extras["illum"];
    }

    bool present() const { return !json_.is_null(); }
    // Takes `member` out (the exporter's "textures", which the material reader does not
    // read), giving it as it was, or null.
    Json take(const char* member) {
        if (!json_.is_object() || !json_.contains(member)) return nullptr;
        Json taken = std::move(json_[member]);
        json_.erase(member);
        return taken;
    }
    Value value() const { return {json_, key_, file_}; }
    std::optional<Value> find(const char* member) const {
        if (!json_.is_object() || !json_.contains(member)) return std::nullopt;
        return value().member(member);
    }

  private:
    Json json_;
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
    // TEXCOORD_0, _1, ..., v stored as 1 - v; read only for a textured material.
    std::vector<std::vector<Vec2>> uvSets;
    int material = -1;  // into the file's materials; -1 for the default
    // Primitives of one mesh often share their POSITION and NORMAL accessors (one per
    // material): a later one indexes the vertices of the first, part `sharedWith`, and
    // holds none of its own.
    int sharedWith = -1;
};

// A textureInfo as a material, or an extension of one, writes it (gltf_textures.cpp).
struct TextureRef {
    int index = -1;
    int texCoord = 0;
    const tinygltf::ExtensionMap* extensions = nullptr;  // the textureInfo's own
    tinygltf::ExtensionMap ownExtensions;                // or parsed from an extension

    const tinygltf::ExtensionMap& extensionsOf() const {
        return extensions ? *extensions : ownExtensions;
    }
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
    // How transmission without a volume is read (GltfVolume); under Spec, a closed mesh
    // read as thin is warned of, naming `closedOption`, what reads it as a medium
    // ("--gltf-volume closed").
    void readVolumes(GltfVolume volume, std::string closedOption) {
        volume_ = volume;
        closedOption_ = std::move(closedOption);
    }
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
        ObjectReader object(extras.value(),
                            {"ambient", "background", "render", "fog", "lights"});
        if (auto v = object.find("ambient")) scene.ambientIntensity = readColor(*v);
        if (auto v = object.find("background")) scene.background = readColor(*v);
        if (auto v = object.find("render")) readRender(*v, scene);
        if (auto v = object.find("fog")) scene.fog = readFog(*v);
    }

    // The file's extras.illum.lights (the lights glTF has no kind for, as `illum export`
    // writes them in a scene file's form), after the punctual ones; rays that miss see an
    // environment light's sky. When there are any, addMeshes then leaves out the nodes
    // marked extras.illum.lightSurface: the emitting meshes the export wrote for other
    // readers.
    void addExtrasLights(Scene& scene) {
        IllumExtras extras(model_.extras_json_string, "", path_);
        if (std::optional<Value> lights = extras.find("lights")) {
            readLights(*lights, std::filesystem::path(path_).parent_path(), files_,
                       scene.worldOrigin, scene.lights);
            seeTheSky(scene, false, fileName_);
            lightSurfacesAreLights_ = true;
        }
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
    // A TEXCOORD_n accessor, as stored: (u, 1 - v).
    std::vector<Vec2> readUvs(int a, const std::string& use) const;
    // Whether a primitive of glTF material `material` gets its TEXCOORD sets: the
    // material has a texture, or every primitive does when uvsForAll_.
    bool wantsUvs(int material) const;
    std::vector<uint32_t> readIndices(int a, const std::string& use) const;
    const std::vector<MeshPart>& meshParts(size_t mesh);
    uint32_t materialId(int material, Scene& scene);
    Material mapMaterial(size_t m) const;
    // Whether glTF material `material` hides its surface from every ray: alpha MASK with
    // no base colour texture, the factor's alpha below alphaCutoff.
    bool maskedOut(int material) const;
    // Material m's dielectric specular (KHR_materials_ior, KHR_materials_specular), for
    // its constants (mapMaterial) and its textured terms (mapTextures) alike.
    struct Specular {
        float ior = 1.5f, weight = 1.0f;
        Color color{1.0f};
    };
    static Specular specularOf(const tinygltf::Material& source);
    // Material m's textures (gltf_textures.cpp), `material` its mapped constants.
    MaterialTextures mapTextures(size_t m, const Material& material, Scene& scene);
    std::optional<TextureBinding> textureBinding(const TextureRef& ref,
                                                 const std::string& key,
                                                 TextureColorSpace colorSpace,
                                                 Color factor, Scene& scene);
    // Material m's extras.illum.textures, as `illum export` writes them
    // (detail/gltf_illum_textures.h); `textures` is their JSON, `key` its path.
    MaterialTextures illumTextures(const Json& textures, const std::string& key,
                                   Scene& scene);
    // Image i in scene.textures; a file's is checked through files_ (and kept for MPI).
    uint32_t imageId(int i, TextureColorSpace colorSpace, const std::string& key,
                     Scene& scene);

  public:
    // tinygltf's image loader: keeps a data URI's decoded bytes (dataUriImages_).
    static bool keepImage(tinygltf::Image* image, const int imageIndex, std::string*,
                          std::string*, int, int, const unsigned char* bytes, int size,
                          void* reader);

  private:
    // Whether material m has KHR_materials_transmission (factor > 0) but no
    // KHR_materials_volume (thickness > 0): glTF's thin wall.
    bool transmitsWithoutVolume(size_t m) const;
    // Under GltfVolume::Spec, whether `mesh` (no "thin" of its own) has a closed surface
    // of such a material, read as a thin sheet.
    bool closedThinGlass(const TriangleMesh& mesh) const;

    std::string path_, fileName_;
    const SceneFiles& files_;
    tinygltf::Model model_;
    std::vector<int> parent_;  // per node, -1 for none
    std::map<size_t, std::vector<MeshPart>> parts_;
    std::map<int, uint32_t> materialIds_;  // glTF material (-1: default) -> scene's
    std::set<uint32_t> thinGlassIds_;      // scene's, of transmitsWithoutVolume() ones
    GltfVolume volume_ = GltfVolume::Spec;
    std::string closedOption_ = "--gltf-volume closed";
    mutable std::vector<std::string> warnings_;
    std::map<int, std::shared_ptr<const std::vector<uint8_t>>> dataUriImages_;
    bool uvsForAll_ = false;               // the override material is textured
    bool lightSurfacesAreLights_ = false;  // addExtrasLights read the lights
    bool quantized_ = false;  // KHR_mesh_quantization: integer positions and normals
    std::string hash_;        // of the file's bytes (Scene::sourceHash)
};

}  // namespace illum::detail
