#include "engine/scene/gltf_file.h"

#include "engine/core/error.h"
#include "engine/scene/detail/text.h"

namespace illum {

bool isGltfPath(const std::string& path) {
    std::string lower = lowerCase(path);
    return endsWith(lower, ".gltf") || endsWith(lower, ".glb");
}

Scene parseGltfScene(const std::string& path, const SceneFiles&, const GltfSceneOptions&,
                     GltfContents*) {
    throw SceneError(path, "", "glTF import is being written");
}

}  // namespace illum
