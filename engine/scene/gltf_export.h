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
#include "engine/scene/scene_files.h"

namespace illum {

struct GltfExport {
    std::string bytes;  // the file: .gltf JSON text, or a .glb
    // What the file leaves out (strip lights), or says only in extras.illum (a texture
    // map glTF has no slot for), naming the material and the map.
    std::vector<std::string> warnings;
};

enum class GltfContainer { Text, Binary };  // .gltf, .glb

inline constexpr int kExportSphereSegments = 96;

// Analytic spheres become UV spheres of `sphereSegments` around the axis. The
// textures' images are copied into the file as their bytes are, read through `files`
// as the renderer reads them (PNG or JPEG, as glTF's textures take).
GltfExport exportGltf(const Scene& scene, GltfContainer container = GltfContainer::Text,
                      int sphereSegments = kExportSphereSegments,
                      const SceneFiles& files = SceneFiles());

}  // namespace illum
