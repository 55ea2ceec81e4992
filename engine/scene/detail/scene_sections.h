#pragma once
// Private to engine/scene/: the scene file's top-level sections other than "objects"
// (Lecture 07 §II lights, §IV-V materials, §VIII fog). See docs/scene-format.md.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/scene/detail/json_value.h"
#include "engine/scene/detail/texture_images.h"
#include "engine/scene/scene.h"
#include "engine/scene/scene_files.h"

namespace illum::detail {

// The scene file's "camera" (the eye becomes the scene's worldOrigin) and "render"
// objects, read into `scene` by the settings table (settings.h) and checked.
void readCamera(const Value& value, Scene& scene);
void readRender(const Value& value, Scene& scene);
Fog readFog(const Value& value);
// Positions relative to `worldOrigin`; directions as written.
// The file's lights, in its order, into `lights`. A strip's OBJ file is relative to
// `directory`, as a mesh's, and read through `files`. An environment light's image
// goes to `sink` (refused without one).
void readLights(const Value& value, const std::filesystem::path& directory,
                const SceneFiles& files, const glm::dvec3& worldOrigin,
                std::vector<Light>& lights, TextureSink* sink = nullptr);
// Rays that miss everything see the environment lights' sky (their radiance summed) in
// place of the background; a file that gives both (`backgroundGiven`) is warned.
// An environment image is seen through its map (environment_map.h's SkyView), not the
// background.
void seeTheSky(Scene& scene, bool backgroundGiven, const std::string& file);
// materials[0] is the built-in "default"; a file's "default" replaces its values. A
// colour or number may be a texture ({"texture": ...}) when `sink` is given, otherwise
// it is refused.
std::vector<Material> readMaterials(const std::optional<Value>& value,
                                    TextureSink* sink = nullptr);
// One entry of "materials", named `name`; one light's "attenuation".
Material readMaterial(const Value& value, const std::string& name,
                      TextureSink* sink = nullptr);
Attenuation readAttenuation(const Value& value);

// Lecture 07's reflection coefficients k_a, k_d and k_s are "in [0, 1]"; a component
// above 1 is most often a colour written 0..255 (178 for 0.7). A transparent surface's
// own terms are weighted by 1 - K_t in the blend I = (1 - K_t) I_refl + K_t I_trans
// (§V.B-vi), so glass may carry k_s 6 at K_t 0.9 and still return 0.6: what is checked
// is (1 - K_t) k. The problem with `color`, "a component above 1 (178); reflectances
// are 0..1, not 0..255" (the largest component), or "" when none is above 1.
std::string reflectanceAboveOne(const Color& color, float transparency = 0.0f);
// One warning "<where>.<key>: <the problem>" for each of `material`'s ambient, diffuse
// and specular with a component above 1 (`where` names the material: "scene.json:
// materials.red"). Warned of, not refused.
void warnOfReflectancesAboveOne(const Material& material, const std::string& where,
                                std::vector<std::string>& warnings);

}  // namespace illum::detail
