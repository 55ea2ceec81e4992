#pragma once
// Private to engine/scene/: a glTF file as one object of a scene file ({"type": "gltf"}).

#include <optional>
#include <string>

#include "engine/math/types.h"
#include "engine/scene/gltf_file.h"
#include "engine/scene/scene.h"
#include "engine/scene/scene_files.h"

namespace illum::detail {

// The glTF file, read through `files`; `fileName` starts its warnings and names its
// meshes and materials. `volume` is the object's "volume"; `closedOption` names what
// would read closed meshes as media, for the warning GltfVolume::Spec gives.
struct GltfObjectSource {
    std::string path;
    std::string fileName;
    const SceneFiles& files;
    GltfVolume volume = GltfVolume::Spec;
    std::string closedOption;
};

// Appends the file's default scene to `scene`, placed by `sceneFromObject` (object space
// to scene space): one mesh per node with a mesh, its materials mapped (or every
// primitive `overrideMaterial`), and with `lights` its KHR_lights_punctual lights. Errors
// name the glTF file and its JSON path.
void loadGltfObject(const GltfObjectSource& source, const glm::dmat4& sceneFromObject,
                    std::optional<uint32_t> overrideMaterial,
                    const std::optional<std::string>& meshName, std::optional<bool> thin,
                    bool lights, Scene& scene);

}  // namespace illum::detail
