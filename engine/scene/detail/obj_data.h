#pragma once
// Private to engine/scene/: what the OBJ reader (obj_file.cpp), its MTL materials
// (mtl_file.cpp) and strip light paths from OBJ line elements (obj_line_path.cpp) share:
// tinyobj's view of a file and what loading one adds to a scene.

#include <tiny_obj_loader.h>

#include <map>
#include <set>
#include <streambuf>
#include <string>
#include <vector>

#include "engine/math/types.h"
#include "engine/scene/material.h"
#include "engine/scene/mesh.h"
#include "engine/scene/obj_file.h"
#include "engine/scene/scene_files.h"

namespace illum::detail {

// A read-only stream over text held elsewhere (std::istringstream would copy it).
class TextViewBuffer : public std::streambuf {
  public:
    explicit TextViewBuffer(const std::string& text) {
        char* begin = const_cast<char*>(text.data());
        setg(begin, begin, begin + text.size());
    }
};

// Where an MTL material and its maps were written: its MTL file (as SceneFiles reads it)
// and the line of each map's key (as written: "map_Kd", "bump") and of each colour a map
// multiplies (Ka, Kd, Ks, Ke), if written.
struct MtlMapLines {
    std::string file;
    std::map<std::string, int> lines;
};

struct ObjData {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warnings;
    std::vector<std::string> missingMtlFiles;
    std::set<std::string> namesWithIllum;
    std::map<std::string, MtlMapLines> mapLines;  // by material name
};

// What loading one OBJ adds to the scene; appended only once everything is read.
// Its materials' textures are numbered among its own `textures` and `materialTextures`
// until appended to the scene's.
struct ObjResult {
    TriangleMesh mesh;
    std::vector<Material> materials;
    std::vector<TextureImage> textures;
    std::vector<MaterialTextures> materialTextures;
    std::vector<std::string> warnings;
};

// tinyobj's MTL reader on the MTL files of `files`, each found as
// tinyobj::MaterialFileReader finds it on disk (`directory`/name); plus what tinyobj does
// not report: the MTL files it could not read and which materials state an illum model
// (tinyobj's default, 0, would mean "unlit"). In mtl_file.cpp.
class MtlReader : public tinyobj::MaterialReader {
  public:
    MtlReader(const SceneFiles& files, std::string directory)
        : files_(files), directory_(std::move(directory)) {}

    bool operator()(const std::string& mtlName,
                    std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* nameToIndex, std::string* warning,
                    std::string* error) override;

    std::vector<std::string> missingFiles;
    std::set<std::string> namesWithIllum;
    std::map<std::string, MtlMapLines> mapLines;

  private:
    void scanLines(const std::string& text, const std::string& path);

    const SceneFiles& files_;
    std::string directory_;
};

// The OBJ's text: its bytes, inflated by SceneFiles when it is a .gz; fails at
// source.key when the file cannot be read or passes 2 GiB.
FileBytes readObjText(const ObjSource& source);

// tinyobj on `text`, with `mtlReader` for `mtllib` (nullptr: mtllib is skipped).
void parseObjText(const ObjSource& source, const std::string& text,
                  tinyobj::MaterialReader* mtlReader, ObjData& obj);

// `text` without its trailing white space.
std::string trimmed(std::string text);

// The `index`th of tinyobj's packed triples (a position or a normal).
Vec3 attribute(const std::vector<tinyobj::real_t>& values, int index);

// Scene materials for the OBJ's MTL materials, added to `result` and numbered from
// `firstId`, with their texture maps (docs/scene-format.md, Textures; a map whose file
// is missing is warned of, and the term keeps its constant); the scene material id for
// each of tinyobj's material indices (unnamed entries stay "default", 0). In
// mtl_file.cpp.
std::vector<uint32_t> convertMaterials(const ObjData& obj, const ObjSource& source,
                                       uint32_t firstId, ObjResult& result);

}  // namespace illum::detail
