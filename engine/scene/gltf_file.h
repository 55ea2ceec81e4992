#pragma once
// glTF 2.0 files (.gltf with its buffers, or .glb) through tinygltf: triangle meshes
// placed by the node hierarchy, perspective cameras, KHR_lights_punctual lights, and
// metallic-roughness materials with KHR_materials_ior, _transmission, _volume,
// _specular and _emissive_strength, mapped onto the chapter's terms (gltf_mapping.h;
// docs/scene-format.md, "glTF"). Every error is a SceneError naming the file and the
// glTF JSON path ("nodes[3].mesh"). Every byte is read through `files`.

#include <optional>
#include <string>

#include "engine/math/types.h"
#include "engine/scene/scene.h"
#include "engine/scene/scene_files.h"
#include "engine/scene/settings.h"

namespace illum {

// How KHR_materials_transmission without KHR_materials_volume is read
// (docs/scene-format.md, glTF, Glass). Spec: as glTF says, a thin wall that blends and
// tints but bends nothing. Closed: a medium of its KHR_materials_ior (default 1.5)
// wherever the mesh is closed (closedSurfaces(), mesh.h), as Cycles renders Blender's
// glass; open surfaces stay thin. KHR_materials_volume makes a medium under both.
enum class GltfVolume { Spec, Closed };

template <>
struct EnumNames<GltfVolume> {
    static constexpr std::string_view kWhat = "glTF volume rule";
    static constexpr std::array<std::pair<std::string_view, GltfVolume>, 2> kTable{
        {{"spec", GltfVolume::Spec}, {"closed", GltfVolume::Closed}}};
};

// Whether `path` names a glTF file by its extension (.gltf, .glb; any case).
bool isGltfPath(const std::string& path);

// What a glTF file brought besides its meshes.
struct GltfContents {
    bool camera = false;  // the scene's camera is the file's
    size_t lights = 0;    // lights from KHR_lights_punctual and extras.illum.lights
};

struct GltfSceneOptions {
    // Which of the file's perspective cameras: "" the first, else its name or its index
    // in `cameras` (as a decimal number).
    std::string camera;
    GltfVolume volume = GltfVolume::Spec;
};

// The file's default scene (`scene`, else scenes[0]; with no scenes, every node that
// is no other node's child) as a whole illum Scene: its meshes and materials, its lights
// and, when it has one, its camera (placed by its node; image 640 wide and
// 640 / aspectRatio high, or 640 x 480 without aspectRatio). Without a camera, the
// scene's camera is the default CameraSettings with worldOrigin 0 and `contents->camera`
// false: the caller frames one (quick_look.h). Ambient and background are black, and
// shadows are on (render.shadows), as glTF's lights cast them in every other viewer; the
// file's extras.illum.render and the command line's --shadows come after. With
// GltfVolume::Spec, a closed mesh read as a thin sheet is warned of, naming
// --gltf-volume closed.
Scene parseGltfScene(const std::string& path, const SceneFiles& files = SceneFiles(),
                     const GltfSceneOptions& options = {},
                     GltfContents* contents = nullptr);

}  // namespace illum
