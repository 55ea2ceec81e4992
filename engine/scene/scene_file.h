#pragma once
// Reading scene files (JSON; see docs/scene-format.md) and Wavefront OBJ/MTL meshes.
// Every error is a SceneError naming the file, the JSON path and what was expected;
// nothing is returned from a half-read scene.

#include <string>

#include "engine/scene/scene.h"

namespace illum {

Scene parseSceneFile(const std::string& path);

// Parses scene text; `path` names it in errors and resolves relative mesh paths.
Scene parseSceneText(const std::string& text, const std::string& path);

// Appends the OBJ's triangles as one mesh (world space after `worldFromObject`) and its
// MTL materials to `scene`. `.obj.gz` files are read through zlib. `key` names the JSON
// object in errors.
void loadObjMesh(const std::string& objPath, const Mat4& worldFromObject,
                 const std::string& key, Scene& scene);

}  // namespace illum
