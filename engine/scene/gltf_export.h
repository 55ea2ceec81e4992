#pragma once
// A Scene as one self-contained glTF 2.0 file (`illum export`): its buffer a base64 data
// URI, its meshes, camera and lights in world space, its materials through the inverse
// of the import mapping (gltf_mapping.h), and what glTF cannot say (every material's and
// light's own values, the ambient light, the background, fog and render settings) in
// `extras.illum`, where illum's importer reads it back (docs/scene-format.md, "glTF").

#include <string>
#include <vector>

#include "engine/scene/scene.h"

namespace illum {

struct GltfExport {
    std::string text;                   // the .gltf file's JSON
    std::vector<std::string> warnings;  // what the file leaves out (strip lights)
};

// Analytic spheres become UV spheres of `sphereSegments` around the axis.
GltfExport exportGltf(const Scene& scene, int sphereSegments = 96);

}  // namespace illum
