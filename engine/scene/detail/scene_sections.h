#pragma once
// Private to engine/scene/: the scene file's top-level sections other than "objects"
// (Lecture 07 §II lights, §IV-V materials, §VIII fog). See docs/scene-format.md.

#include <filesystem>
#include <optional>
#include <vector>

#include "engine/scene/detail/json_value.h"
#include "engine/scene/scene.h"
#include "engine/scene/scene_files.h"

namespace illum::detail {

// The scene file's "camera" (the eye becomes the scene's worldOrigin) and "render"
// objects, read into `scene` by the settings table (settings.h) and checked.
void readCamera(const Value& value, Scene& scene);
void readRender(const Value& value, Scene& scene);
Fog readFog(const Value& value);
// Positions relative to `worldOrigin`; directions as written.
// The file's lights: point, directional and spot lights into `lights`, strips into
// `strips`. A strip's OBJ file is relative to `directory`, as a mesh's, and read through
// `files`.
void readLights(const Value& value, const std::filesystem::path& directory,
                const SceneFiles& files, const glm::dvec3& worldOrigin,
                std::vector<Light>& lights, std::vector<StripLight>& strips);
// materials[0] is the built-in "default"; a file's "default" replaces its values.
std::vector<Material> readMaterials(const std::optional<Value>& value);
// One entry of "materials", named `name`; one light's "attenuation".
Material readMaterial(const Value& value, const std::string& name);
Attenuation readAttenuation(const Value& value);

}  // namespace illum::detail
