#pragma once
// A Scene as one self-contained glTF 2.0 file (`illum export`): a .gltf with its buffer a
// base64 data URI, or a .glb with it in the binary chunk; its meshes, camera and lights
// in world space, its materials through the inverse of the import mapping
// (gltf_mapping.h), and what glTF cannot say (every material's and light's own values,
// the ambient light, the background, fog and render settings) in `extras.illum`, where
// illum's importer reads it back (docs/scene-format.md, "glTF").

#include <string>
#include <vector>

#include "engine/scene/scene.h"

namespace illum {

struct GltfExport {
    std::string bytes;                  // the file: .gltf JSON text, or a .glb
    std::vector<std::string> warnings;  // what the file leaves out (strip lights)
};

enum class GltfContainer { Text, Binary };  // .gltf, .glb

// Analytic spheres become UV spheres of `sphereSegments` around the axis.
GltfExport exportGltf(const Scene& scene, GltfContainer container = GltfContainer::Text,
                      int sphereSegments = 96);

}  // namespace illum
