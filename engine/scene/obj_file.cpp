#include "engine/scene/obj_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <set>
#include <sstream>
#include <unordered_map>
#include <utility>
#include <vector>

#include "engine/core/error.h"
#include "engine/scene/detail/obj_data.h"
#include "engine/scene/detail/text.h"
#include "engine/scene/detail/texture_images.h"
#include "engine/scene/scene_file.h"

namespace illum {

void ObjSource::fail(const std::string& message) const {
    throw SceneError(path, key, message);
}

bool transformMesh(TriangleMesh& mesh, const glm::dmat4& sceneFromObject) {
    constexpr double kFloatMax = double(std::numeric_limits<float>::max());
    for (Vec3& position : mesh.positions) {
        glm::dvec3 p(sceneFromObject * glm::dvec4(glm::dvec3(position), 1.0));
        if (!(glm::all(glm::lessThanEqual(glm::abs(p), glm::dvec3(kFloatMax)))))
            return false;  // also NaN
        position = Vec3(p);
    }
    const glm::dmat3 normalFromObject =
        glm::inverseTranspose(glm::dmat3(sceneFromObject));
    for (Vec3& normal : mesh.normals)
        normal = Vec3(glm::normalize(normalFromObject * glm::dvec3(normal)));
    if (glm::determinant(glm::dmat3(sceneFromObject)) < 0.0) {
        for (glm::uvec3& triangle : mesh.triangles) std::swap(triangle.y, triangle.z);
    }
    return true;
}

namespace {

constexpr uintmax_t kMaxObjBytes = uintmax_t(2) << 30;  // 2 GiB, compressed or not

bool isGzip(const std::string& path) { return endsWith(lowerCase(path), ".gz"); }

void checkSize(const ObjSource& source, uintmax_t size) {
    if (size > kMaxObjBytes) {
        source.fail("mesh file is " + std::to_string(size) +
                    " bytes; the limit is 2 GiB");
    }
}

// Before the file is read: a 100 GB file costs nothing.
void checkFileSize(const ObjSource& source) {
    if (std::string problem = source.files.problem(source.path); !problem.empty()) {
        source.fail("cannot open mesh file '" + source.path + "': " + problem);
    }
    std::string problem;
    std::optional<uintmax_t> size = source.files.size(source.path, problem);
    if (!size) source.fail("cannot read mesh file '" + source.path + "': " + problem);
    checkSize(source, *size);
}

}  // namespace

// What obj_data.h shares with mtl_file.cpp and obj_line_path.cpp.
namespace detail {

// The OBJ's text: its bytes, inflated by SceneFiles when it is a .gz.
FileBytes readObjText(const ObjSource& source) {
    checkFileSize(source);
    std::string problem;
    std::optional<FileBytes> file;
    try {
        file = source.files.readInflated(source.path, kMaxObjBytes, problem);
    } catch (const GzipError& e) {
        source.fail(e.tooLarge()
                        ? std::string("mesh file decompresses to more than 2 GiB")
                        : "cannot decompress mesh file: " + std::string(e.what()));
    }
    if (!file) {
        source.fail(std::string(isGzip(source.path) ? "cannot open" : "cannot read") +
                    " mesh file '" + source.path + "'");
    }
    checkSize(source, file->bytes().size());  // in case the file grew
    return std::move(*file);
}

std::string trimmed(std::string text) {
    while (!text.empty() && std::isspace((unsigned char)text.back())) text.pop_back();
    return text;
}

// tinyobj on `text`, with `mtlReader` for `mtllib` (nullptr: mtllib is skipped).
void parseObjText(const ObjSource& source, const std::string& text,
                  tinyobj::MaterialReader* mtlReader, ObjData& obj) {
    TextViewBuffer buffer(text);
    std::istream stream(&buffer);
    std::string error;
    bool ok = tinyobj::LoadObj(&obj.attrib, &obj.shapes, &obj.materials, &obj.warnings,
                               &error, &stream, mtlReader, /*triangulate=*/true,
                               /*default_vcols_fallback=*/false);
    if (!ok || !error.empty()) {
        source.fail("cannot parse the OBJ: " +
                    trimmed(error.empty() ? obj.warnings : error));
    }
}

Vec3 attribute(const std::vector<tinyobj::real_t>& values, int index) {
    size_t i = 3 * size_t(index);
    return {float(values[i]), float(values[i + 1]), float(values[i + 2])};
}

}  // namespace detail

namespace {

using detail::attribute;
using detail::ObjData;
using detail::ObjResult;
using detail::trimmed;

ObjData readObj(const ObjSource& source) {
    FileBytes text = detail::readObjText(source);
    fs::path directory = fs::path(source.path).parent_path();
    detail::MtlReader mtlReader(source.files,
                                directory.empty() ? "." : directory.string());
    ObjData obj;
    detail::parseObjText(source, text.bytes(), &mtlReader, obj);
    obj.missingMtlFiles = std::move(mtlReader.missingFiles);
    obj.namesWithIllum = std::move(mtlReader.namesWithIllum);
    obj.mapLines = std::move(mtlReader.mapLines);
    return obj;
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

// Merges corners with equal (position, normal) indices into one vertex each; with UVs,
// equal (position, texture coordinate, normal) indices, the vt into uvSets[0] (a corner
// without one reads (0, 0)).
class VertexMerger {
  public:
    VertexMerger(const tinyobj::attrib_t& attrib, bool withNormals, bool withUvs,
                 TriangleMesh& mesh, const ObjSource& source)
        : attrib_(attrib),
          withNormals_(withNormals),
          withUvs_(withUvs),
          mesh_(mesh),
          source_(source) {
        if (withUvs) {
            mesh.uvSets.resize(1);
            byTriple_.reserve(attrib.vertices.size() / 3);
        } else if (withNormals) {
            byPair_.reserve(attrib.vertices.size() / 3);
        } else {
            byPosition_.assign(attrib.vertices.size() / 3, kNone);
        }
    }

    uint32_t vertex(const tinyobj::index_t& corner) {
        if (withUvs_) return vertexWithUv(corner);
        uint32_t& slot = withNormals_
                             ? byPair_.try_emplace(key(corner), kNone).first->second
                             : byPosition_[size_t(corner.vertex_index)];
        if (slot == kNone) slot = addVertex(corner);
        return slot;
    }

  private:
    static constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
    static uint64_t key(const tinyobj::index_t& corner) {
        return uint64_t(uint32_t(corner.vertex_index)) << 32 |
               uint32_t(corner.normal_index);
    }

    uint32_t addVertex(const tinyobj::index_t& corner) {
        uint32_t slot = uint32_t(mesh_.positions.size());
        mesh_.positions.push_back(attribute(attrib_.vertices, corner.vertex_index));
        if (withNormals_)
            mesh_.normals.push_back(attribute(attrib_.normals, corner.normal_index));
        return slot;
    }

    uint32_t vertexWithUv(const tinyobj::index_t& corner) {
        const int vt = corner.texcoord_index;
        const size_t uvCount = attrib_.texcoords.size() / 2;
        if (vt < -1 || (vt >= 0 && size_t(vt) >= uvCount)) {
            source_.fail(
                "a face refers to texture coordinate " +
                (vt < 0 ? std::string("before the first one") : std::to_string(vt + 1)) +
                " but the file has " + std::to_string(uvCount));
        }
        const int normal = withNormals_ ? corner.normal_index : -1;
        uint32_t& slot =
            byTriple_.try_emplace(Triple{corner.vertex_index, vt, normal}, kNone)
                .first->second;
        if (slot == kNone) {
            slot = addVertex(corner);
            mesh_.uvSets[0].push_back(
                vt < 0 ? Vec2(0.0f)
                       : Vec2(float(attrib_.texcoords[2 * size_t(vt)]),
                              float(attrib_.texcoords[2 * size_t(vt) + 1])));
        }
        return slot;
    }

    struct Triple {
        int v, vt, vn;
        bool operator==(const Triple&) const = default;
    };
    struct TripleHash {
        size_t operator()(const Triple& k) const {
            return size_t(uint32_t(k.v)) * 0x9E3779B97F4A7C15ull ^
                   size_t(uint32_t(k.vt)) * 0xC2B2AE3D27D4EB4Full ^
                   size_t(uint32_t(k.vn)) * 0x165667B19E3779F9ull;
        }
    };

    const tinyobj::attrib_t& attrib_;
    bool withNormals_, withUvs_;
    TriangleMesh& mesh_;
    const ObjSource& source_;
    std::vector<uint32_t> byPosition_;
    std::unordered_map<uint64_t, uint32_t> byPair_;
    std::unordered_map<Triple, uint32_t, TripleHash> byTriple_;
};

uint32_t faceMaterial(int mtlIndex, const std::vector<uint32_t>& sceneIds,
                      std::optional<uint32_t> overrideMaterial) {
    if (overrideMaterial) return *overrideMaterial;
    return mtlIndex >= 0 && size_t(mtlIndex) < sceneIds.size()
               ? sceneIds[size_t(mtlIndex)]
               : 0;
}

TriangleMesh buildMesh(const ObjData& obj, bool withNormals, bool withUvs,
                       const std::vector<uint32_t>& sceneIds,
                       std::optional<uint32_t> overrideMaterial,
                       const ObjSource& source) {
    TriangleMesh mesh;
    VertexMerger merger(obj.attrib, withNormals, withUvs, mesh, source);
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

// Whether the mesh gets texture coordinates: a material of its faces is textured (its
// own, or the override when `overrideTextured`) and the file has vt. Without vt, a
// warning: its textures read (0, 0).
bool readsUvs(const ObjData& obj, const ObjSource& source, bool overrideTextured,
              std::optional<uint32_t> overrideMaterial, ObjResult& result) {
    bool textured =
        overrideMaterial
            ? overrideTextured
            : std::any_of(result.materials.begin(), result.materials.end(),
                          [](const Material& material) { return material.textured(); });
    if (!textured) return false;
    if (obj.attrib.texcoords.empty()) {
        result.warnings.push_back(source.fileName +
                                  ": its material has textures but the file has no "
                                  "texture coordinates (vt); they read (0, 0)");
        return false;
    }
    return true;
}

ObjResult loadObj(const ObjSource& source, const glm::dmat4& sceneFromObject,
                  uint32_t firstMaterialId, std::optional<uint32_t> overrideMaterial,
                  bool overrideTextured) {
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
        sceneIds = detail::convertMaterials(obj, source, firstMaterialId, result);
    handleTinyobjWarnings(obj, source, overrideMaterial.has_value(), result);
    bool withUvs = readsUvs(obj, source, overrideTextured, overrideMaterial, result);
    result.mesh =
        buildMesh(obj, withNormals, withUvs, sceneIds, overrideMaterial, source);
    result.mesh.name = source.fileName;
    checkPositions(result.mesh, source);
    if (withNormals && !normalsUsable(result.mesh)) {
        result.warnings.push_back(source.fileName +
                                  ": some normals are zero or not finite; vertex normals "
                                  "were computed from the triangles instead");
        withNormals = false;
        result.mesh.normals.clear();
    }
    if (!transformMesh(result.mesh, sceneFromObject)) {
        source.fail(
            "a transformed vertex position does not fit in a float (about 3.4e38), "
            "measured from the camera eye");
    }
    if (!withNormals) computeVertexNormals(result.mesh);
    return result;
}

// The result's own image and binding numbers become the scene's; an image the scene
// already has (another OBJ's, the same file) is shared.
void appendObj(ObjResult&& result, Scene& scene) {
    scene.meshes.push_back(std::move(result.mesh));
    std::vector<uint32_t> imageIds;
    for (TextureImage& image : result.textures)
        imageIds.push_back(detail::addTextureImage(scene.textures, std::move(image)));
    for (Material& material : result.materials) {
        if (material.textured()) {
            MaterialTextures textures = result.materialTextures[material.textures];
            for (std::optional<TextureBinding>* binding : detail::bindingsOf(textures)) {
                if (*binding) (*binding)->image = imageIds[(*binding)->image];
            }
            material.textures = Material::kNoTextures;
            detail::attachTextures(material, std::move(textures), scene.materialTextures);
        }
        scene.materials.push_back(std::move(material));
    }
    for (std::string& warning : result.warnings)
        scene.warnings.push_back(std::move(warning));
}

}  // namespace

void loadObjMesh(const ObjSource& source, const glm::dmat4& sceneFromObject,
                 std::optional<uint32_t> overrideMaterial,
                 const std::optional<std::string>& meshName, Scene& scene) {
    bool overrideTextured = overrideMaterial &&
                            *overrideMaterial < scene.materials.size() &&
                            scene.materials[*overrideMaterial].textured();
    ObjResult result = loadObj(source, sceneFromObject, uint32_t(scene.materials.size()),
                               overrideMaterial, overrideTextured);
    if (meshName) result.mesh.name = *meshName;
    appendObj(std::move(result), scene);
}

void loadObjMesh(const std::string& objPath, const Mat4& worldFromObject,
                 const std::string& key, Scene& scene, const SceneFiles& files) {
    ObjSource source{objPath, childPath(key, "file"),
                     fs::path(objPath).filename().string(), files};
    // A hand-built Scene has worldOrigin 0, so this is worldFromObject itself.
    const glm::dmat4 sceneFromWorld = glm::translate(glm::dmat4(1.0), -scene.worldOrigin);
    loadObjMesh(source, sceneFromWorld * glm::dmat4(worldFromObject), std::nullopt,
                std::nullopt, scene);
}

}  // namespace illum
