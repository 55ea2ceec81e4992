#include "engine/scene/obj_file.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <span>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "engine/core/error.h"
#include "engine/scene/detail/text.h"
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

using Json = nlohmann::ordered_json;  // writes numbers in messages as the scene file does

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

// A read-only stream over text held elsewhere (std::istringstream would copy it).
class TextViewBuffer : public std::streambuf {
  public:
    explicit TextViewBuffer(const std::string& text) {
        char* begin = const_cast<char*>(text.data());
        setg(begin, begin, begin + text.size());
    }
};

// tinyobj's MTL reader on the MTL files of `files`, each found as
// tinyobj::MaterialFileReader finds it on disk (`directory`/name); plus what tinyobj does
// not report: the MTL files it could not read and which materials state an illum model
// (tinyobj's default, 0, would mean "unlit").
class MtlReader : public tinyobj::MaterialReader {
  public:
    MtlReader(const SceneFiles& files, std::string directory)
        : files_(files), directory_(std::move(directory)) {}

    bool operator()(const std::string& mtlName,
                    std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* nameToIndex, std::string* warning,
                    std::string* error) override {
        std::string problem;
        std::optional<FileBytes> file = files_.read(directory_ + "/" + mtlName, problem);
        if (!file) {
            if (warning) {
                *warning += "Material file [ " + mtlName +
                            " ] not found in a path : " + directory_ + "/\n";
            }
            missingFiles.push_back(mtlName);
            return false;
        }
        TextViewBuffer buffer(file->bytes());
        std::istream stream(&buffer);
        tinyobj::LoadMtl(nameToIndex, materials, &stream, warning, error);
        scanIllum(file->bytes());
        return true;
    }

    std::vector<std::string> missingFiles;
    std::set<std::string> namesWithIllum;

  private:
    // Reads the lines as tinyobj's LoadMtl does: trailing blanks, then '\r', are dropped.
    void scanIllum(const std::string& text) {
        TextViewBuffer buffer(text);
        std::istream in(&buffer);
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

    const SceneFiles& files_;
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

ObjData readObj(const ObjSource& source) {
    FileBytes text = readObjText(source);
    fs::path directory = fs::path(source.path).parent_path();
    MtlReader mtlReader(source.files, directory.empty() ? "." : directory.string());
    ObjData obj;
    parseObjText(source, text.bytes(), &mtlReader, obj);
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

// The MTL illum models, mapped to Lecture 07's model with mirror reflection and Fresnel
// (docs/scene-format.md, illum models): the reflecting ones mirror with k_r = Ks.
void applyIllumModel(Material& material, const tinyobj::material_t& mtl, int illum) {
    switch (illum) {
        case 0:  // constant colour Kd, no lighting
            material.emission += material.diffuse;
            material.ambient = material.diffuse = material.specular = Color(0.0f);
            break;
        case 1:  // ambient + diffuse
            material.specular = Color(0.0f);
            break;
        default:  // 2 and 10 Phong; the others reflect, refract or both
            if (isTransparentIllum(illum)) applyMtlTransparency(material, mtl, illum);
            if (illum == 3 || illum == 4 || illum == 5 || illum == 6 || illum == 8) {
                material.reflectance = glm::clamp(material.specular, 0.0f, 1.0f);
            }
            if (illum == 5 || illum == 7) material.fresnel = FresnelMode::Schlick;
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

ObjResult loadObj(const ObjSource& source, const glm::dmat4& sceneFromObject,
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
    if (!transformMesh(result.mesh, sceneFromObject)) {
        source.fail(
            "a transformed vertex position does not fit in a float (about 3.4e38), "
            "measured from the camera eye");
    }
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

// --- OBJ line elements -> a strip light's path ---

// What tinyobj is given to read a path. rc10 keeps a group (`g`) only when it has faces
// (an object, `o`, also when it has lines), so `o` and `g` both become `o`, the name
// trimmed; `v` and `l` pass as written. Every other statement becomes an empty line, so
// that tinyobj's line numbers stay the file's: faces are not triangulated and no MTL is
// opened. Lines end as tinyobj ends them: at "\n", "\r\n" or "\r".
struct LineStatements {
    std::string text;
    std::vector<size_t> lineNumbers;  // of each `l`, in file order
    std::set<std::string> names;      // of every `o` and `g`
};

LineStatements lineStatements(std::string_view text) {
    LineStatements result;
    result.text.reserve(text.size());
    size_t lineNumber = 0;
    for (size_t start = 0; start < text.size();) {
        size_t end = std::min(text.find_first_of("\r\n", start), text.size());
        std::string_view line = text.substr(start, end - start);
        bool crlf = end + 1 < text.size() && text[end] == '\r' && text[end + 1] == '\n';
        start = end + (crlf ? 2 : 1);
        ++lineNumber;
        // A keyword, then a blank, then its arguments (tinyobj's IS_SPACE test).
        size_t first = std::min(line.find_first_not_of(" \t"), line.size());
        size_t keywordEnd = std::min(line.find_first_of(" \t", first), line.size());
        std::string_view keyword = line.substr(first, keywordEnd - first);
        if (keywordEnd < line.size() && (keyword == "v" || keyword == "l")) {
            result.text += line;
            if (keyword == "l") result.lineNumbers.push_back(lineNumber);
        } else if (keywordEnd < line.size() && (keyword == "o" || keyword == "g")) {
            std::string_view name = line.substr(keywordEnd);
            name.remove_prefix(std::min(name.find_first_not_of(" \t"), name.size()));
            name = name.substr(0, name.find_last_not_of(" \t") + 1);
            result.names.emplace(name);
            result.text += "o ";
            result.text += name;
        }
        result.text += '\n';
    }
    return result;
}

// One `l` of the path's object: its corners and the file line it is on.
struct LineElement {
    std::span<const tinyobj::index_t> corners;
    size_t lineNumber;
};

std::string objectLabel(const std::string& name) {
    return name.empty() ? "the lines before any o or g" : "object '" + name + "'";
}

// The objects with line elements, in file order, each once.
std::vector<std::string> namesWithLines(const std::vector<tinyobj::shape_t>& shapes) {
    std::vector<std::string> names;
    for (const tinyobj::shape_t& shape : shapes) {
        if (!shape.lines.num_line_vertices.empty() &&
            std::find(names.begin(), names.end(), shape.name) == names.end()) {
            names.push_back(shape.name);
        }
    }
    return names;
}

// The object whose line elements make the path: `objectName`, or the file's only one.
std::string pathObject(const std::vector<tinyobj::shape_t>& shapes,
                       const std::set<std::string>& namesInFile,
                       const std::optional<std::string>& objectName,
                       const ObjSource& objectSource) {
    std::vector<std::string> names = namesWithLines(shapes);
    std::vector<std::string> shown;
    for (const std::string& name : names)
        shown.push_back(name.empty() ? "(unnamed)" : name);
    const std::string known =
        names.empty() ? "the file has no line elements (l)"
                      : "objects with line elements (l): " + listWithLimit(shown, 20);
    if (objectName) {
        if (std::find(names.begin(), names.end(), *objectName) != names.end())
            return *objectName;
        if (namesInFile.count(*objectName)) {
            objectSource.fail("expected an object with line elements (l), but object '" +
                              *objectName + "' has none; " + known);
        }
        objectSource.fail(
            "expected the name of an object or group (o or g) in the file, got '" +
            *objectName + "'; " + known);
    }
    if (names.size() == 1) return names[0];
    if (names.empty())
        objectSource.fail(
            "expected line elements (l) for the strip's path; the file has none");
    objectSource.fail("expected \"object\" naming one of the file's " +
                      std::to_string(names.size()) + " " + known);
}

// The line elements of object `name`, in file order, each index checked.
std::vector<LineElement> lineElements(const ObjData& obj,
                                      const LineStatements& statements,
                                      const std::string& name, const ObjSource& source) {
    const size_t positionCount = obj.attrib.vertices.size() / 3;
    std::vector<LineElement> elements;
    size_t statement = 0;
    for (const tinyobj::shape_t& shape : obj.shapes) {
        std::span<const tinyobj::index_t> corners(shape.lines.indices);
        for (int count : shape.lines.num_line_vertices) {
            size_t line = statement < statements.lineNumbers.size()
                              ? statements.lineNumbers[statement]
                              : 0;
            ++statement;
            LineElement element{corners.first(size_t(count)), line};
            corners = corners.subspan(size_t(count));
            if (shape.name != name) continue;
            for (const tinyobj::index_t& corner : element.corners) {
                int index = corner.vertex_index;
                if (index >= 0 && size_t(index) < positionCount) continue;
                std::string target = index < 0 ? "a vertex before the first one"
                                               : "vertex " + std::to_string(index + 1);
                source.fail("the l on line " + std::to_string(line) + " refers to " +
                            target + " but the file has " +
                            std::to_string(positionCount) + " vertices");
            }
            elements.push_back(element);
        }
    }
    return elements;
}

// The vertex indices of the chained elements, a shared vertex once.
std::vector<int> chainedVertices(const std::vector<LineElement>& elements,
                                 const ObjData& obj, const std::string& name,
                                 const ObjSource& objectSource) {
    std::vector<int> chain;
    size_t previousLine = 0;
    for (const LineElement& element : elements) {
        if (element.corners.empty()) continue;
        size_t first = 0;
        if (!chain.empty()) {
            int start = element.corners[0].vertex_index, end = chain.back();
            if (start != end && attribute(obj.attrib.vertices, start) !=
                                    attribute(obj.attrib.vertices, end)) {
                objectSource.fail(
                    objectLabel(name) +
                    ": expected its line elements to form one chain, each starting where "
                    "the one before ends (l 1 2, l 2 3, ...), but the l on line " +
                    std::to_string(element.lineNumber) + " starts at vertex " +
                    std::to_string(start + 1) + " and the one before (line " +
                    std::to_string(previousLine) + ") ends at vertex " +
                    std::to_string(end + 1));
            }
            first = 1;
        }
        for (size_t i = first; i < element.corners.size(); ++i)
            chain.push_back(element.corners[i].vertex_index);
        previousLine = element.lineNumber;
    }
    return chain;
}

}  // namespace

void loadObjMesh(const ObjSource& source, const glm::dmat4& sceneFromObject,
                 std::optional<uint32_t> overrideMaterial,
                 const std::optional<std::string>& meshName, Scene& scene) {
    ObjResult result = loadObj(source, sceneFromObject, uint32_t(scene.materials.size()),
                               overrideMaterial);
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

std::vector<glm::dvec3> readObjLinePath(const ObjSource& source,
                                        const std::optional<std::string>& objectName,
                                        const std::string& objectKey) {
    const LineStatements statements = lineStatements(readObjText(source).bytes());
    ObjData obj;
    parseObjText(source, statements.text, nullptr, obj);
    const ObjSource objectSource{source.path, objectKey, source.fileName, source.files};
    const std::string name =
        pathObject(obj.shapes, statements.names, objectName, objectSource);
    std::vector<LineElement> elements = lineElements(obj, statements, name, source);
    std::vector<glm::dvec3> points;
    for (int index : chainedVertices(elements, obj, name, objectSource)) {
        Vec3 p = attribute(obj.attrib.vertices, index);
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            source.fail("a vertex position is not a finite number");
        points.push_back(glm::dvec3(p));
    }
    return points;
}

}  // namespace illum
