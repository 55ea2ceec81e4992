#pragma once
// Wavefront OBJ/MTL meshes (obj_file.cpp, mtl_file.cpp), and strip light paths from OBJ
// line elements (obj_line_path.cpp): what the scene file reader needs. The public
// loadObjMesh(objPath, worldFromObject, key, scene, files) is declared in scene_file.h.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/math/types.h"
#include "engine/scene/mesh.h"
#include "engine/scene/scene.h"
#include "engine/scene/scene_files.h"

namespace illum {

// Where an OBJ's errors point: the OBJ file and the JSON key that named it. `fileName`
// starts its warnings and names its mesh and materials. The OBJ and its MTL files are
// read through `files`.
struct ObjSource {
    std::string path;
    std::string key;
    std::string fileName;
    const SceneFiles& files;

    [[noreturn]] void fail(const std::string& message) const;  // throws SceneError
};

// Appends the OBJ's triangles and MTL materials to `scene`, as the public loadObjMesh
// does, but placed by `sceneFromObject` (object space to scene space, i.e. already
// relative to scene.worldOrigin), in double. With `overrideMaterial` every face uses it
// and no MTL material is added; `meshName` replaces the file name as the mesh's name.
void loadObjMesh(const ObjSource& source, const glm::dmat4& sceneFromObject,
                 std::optional<uint32_t> overrideMaterial,
                 const std::optional<std::string>& meshName, Scene& scene);

// Positions by sceneFromObject, normals by its inverse transpose (renormalized), both in
// double and rounded to float at the end. A mirror transform reverses the winding, so
// the triangles are flipped to stay counter-clockwise. Returns false, leaving the mesh
// half transformed, if a position does not fit in a float.
[[nodiscard]] bool transformMesh(TriangleMesh& mesh, const glm::dmat4& sceneFromObject);

// A strip light's path (light.h) from the OBJ's line elements (`l v1 v2 ...`, also
// `l v1/vt1 ...` and negative, relative, indices): those of the object or group named
// `objectName` (the last `o` or `g` before them), or without a name those of the file's
// only object with line elements. They are chained in file order: each element starts at
// the vertex (the same index or the same position) where the previous one ends, as a
// curve exported as edges `l 1 2`, `l 2 3`, ...; a shared vertex is listed once. The
// positions are the OBJ's, in double. Faces, materials and points are not read. Problems
// of the file fail at source.key; an object that is not in the file, has no line
// elements, or whose elements are not one chain, at `objectKey`.
std::vector<glm::dvec3> readObjLinePath(const ObjSource& source,
                                        const std::optional<std::string>& objectName,
                                        const std::string& objectKey);

}  // namespace illum
