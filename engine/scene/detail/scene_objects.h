#pragma once
// Private to engine/scene/: the scene file's "objects" (meshes from OBJ files, analytic
// and tessellated spheres, quads, boxes, checkerboards) and their transforms.

#include <filesystem>
#include <map>
#include <string>

#include "engine/scene/detail/json_value.h"
#include "engine/scene/scene.h"
#include "engine/scene/scene_files.h"

namespace illum::detail {

struct SceneContext {
    std::filesystem::path directory;              // mesh paths are relative to it
    const SceneFiles& files;                      // every file is read through it
    std::map<std::string, uint32_t> materialIds;  // the scene file's own materials
    glm::dvec3 worldOrigin{0.0};                  // Scene::worldOrigin, the camera eye
};

// The OBJ file named at `file` (a mesh's, a strip light's points): a .obj or .obj.gz,
// relative to `directory` unless absolute; fails at `file` if `files` cannot read it.
std::string resolveObjPath(const Value& file, const std::filesystem::path& directory,
                           const SceneFiles& files);

// Appends every object of the array at `value` to `scene`, in scene space.
void readObjects(const Value& value, const SceneContext& context, Scene& scene);

}  // namespace illum::detail
