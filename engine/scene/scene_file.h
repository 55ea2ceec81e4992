#pragma once
// Reading scene files (JSON; see docs/scene-format.md) and Wavefront OBJ/MTL meshes.
// Every error is a SceneError naming the file, the JSON path and what was expected;
// nothing is returned from a half-read scene. Every file is read through `files`
// (scene_files.h): by default the file system.

#include <string>
#include <string_view>

#include "engine/scene/scene.h"
#include "engine/scene/scene_files.h"

namespace illum {

Scene parseSceneFile(const std::string& path, const SceneFiles& files = SceneFiles());

// Parses scene text; `path` names it in errors and resolves relative mesh paths. The
// text itself is not read through `files`; the files it names are.
Scene parseSceneText(const std::string& text, const std::string& path,
                     const SceneFiles& files = SceneFiles());

// Scene::sourceHash of a file's bytes: "fnv1a64:" and the 16 lowercase hex digits of
// their FNV-1a 64-bit hash.
std::string sourceHashOf(std::string_view bytes);

// Appends the OBJ's triangles as one mesh (world space after `worldFromObject`) and its
// MTL materials to `scene`. `.obj.gz` files are read through zlib. `key` names the JSON
// object in errors.
void loadObjMesh(const std::string& objPath, const Mat4& worldFromObject,
                 const std::string& key, Scene& scene,
                 const SceneFiles& files = SceneFiles());

}  // namespace illum
