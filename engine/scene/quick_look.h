#pragma once
// The quick look (docs/scene-format.md, "Quick look"): a whole Scene for a model file
// (.obj, .obj.gz, .gltf, .glb) with no scene file. What the file does not bring is filled
// in: a camera framing the model's bounds from a fixed direction, a three-light rig and a
// neutral floor. The rule: an OBJ always gets all three; a glTF keeps its own camera when
// it has one (unless a turntable frame or `force` asks for the framing camera), and its
// own lights when it has any; without lights it gets the rig and the floor.
//
// Directions follow glTF and most OBJ files: y is up, the model faces +z. An azimuth is
// measured about +y from +z towards +x (counter-clockwise seen from above, so a larger
// azimuth moves the camera to its right); an elevation above the xz-plane. Angles in
// degrees.

#include <limits>
#include <optional>
#include <string>

#include "engine/math/types.h"
#include "engine/scene/gltf_file.h"
#include "engine/scene/scene.h"
#include "engine/scene/scene_files.h"

namespace illum {

// The framing camera: from the front right and above, looking at the bounds' centre,
// at the distance where the bounding sphere fits the narrower field of view with
// kQuickLookMargin to spare; fovY and the image size are CameraSettings' defaults.
inline constexpr double kQuickLookAzimuth = 35.0;
inline constexpr double kQuickLookElevation = 20.0;
inline constexpr double kQuickLookMargin = 1.1;  // sphere radius x this fits the view
// A model smaller than this fraction of its distance from the origin (or than
// kQuickLookMinRadius) is framed as a sphere of that radius, so that a point-like or
// empty model still gets a valid camera.
inline constexpr double kQuickLookRelativeMinRadius = 1e-6;
inline constexpr double kQuickLookMinRadius = 1e-12;

// The rig: directional lights (no attenuation, so the exposure does not depend on the
// model's size), each at an azimuth relative to the camera's and an elevation, with
// intensities that light a grey diffuse model (k_d 0.8) to at most about 0.7 where all
// three meet, and its side away from the key with the fill's 0.24. Shadows are on
// (RenderSettings::shadows, so that
// --shadows off turns them off); only the key light casts them, onto the floor.
struct RigLight {
    double azimuth;    // relative to the camera's azimuth
    double elevation;  // above the horizon
    float intensity;   // grey
    bool castShadows;
};
inline constexpr RigLight kQuickLookKey{-45.0, 45.0, 0.7f, true};    // camera's left
inline constexpr RigLight kQuickLookFill{60.0, 15.0, 0.3f, false};   // camera's right
inline constexpr RigLight kQuickLookRim{165.0, 50.0, 0.35f, false};  // from behind
inline constexpr float kQuickLookAmbient = 0.2f;      // Scene::ambientIntensity, grey
inline constexpr float kQuickLookBackground = 0.05f;  // Scene::background, grey

// The floor: a grey diffuse square (k_d kQuickLookFloorDiffuse, k_a 0.1), centred under
// the bounds' centre, kQuickLookFloorScale times the bounding sphere's diameter on a
// side, kQuickLookFloorGap times its radius below the bounds' lowest y.
inline constexpr float kQuickLookFloorDiffuse = 0.3f;
inline constexpr double kQuickLookFloorScale = 3.0;
inline constexpr double kQuickLookFloorGap = 0.01;
inline constexpr const char* kQuickLookFloorName = "quick-look floor";

// Whether `path` names a model file by its extension: .obj, .obj.gz, .gltf or .glb, in
// any case.
bool isModelPath(const std::string& path);

struct QuickLookOptions {
    std::string gltfCamera;  // GltfSceneOptions::camera: "" the first, a name or index
    GltfVolume gltfVolume = GltfVolume::Spec;  // GltfSceneOptions::volume
    bool force = false;  // the framing camera and the rig even on a glTF with its own
    // A turntable frame: the framing camera (and the rig with it) turned by this many
    // degrees of azimuth about the bounds' vertical axis.
    std::optional<double> turntableDegrees;
    int width = CameraSettings{}.width;  // the framing camera's image
    int height = CameraSettings{}.height;
};

// What the quick look added to the file's contents.
struct QuickLookContents {
    bool framed = false;  // the framing camera (else the glTF's own)
    bool rig = false;     // the three lights, the ambient and the floor
};

// The model at `path` (through `files`) as a whole Scene: an OBJ through loadObjMesh
// (after a "default" material, as a scene file has), a glTF through parseGltfScene; then
// the camera, rig and floor by the rule above. sourcePath is `path`, sourceHash the
// model file's (sourceHashOf). Throws SceneError as the readers do.
Scene loadQuickLook(const std::string& path, const SceneFiles& files = SceneFiles(),
                    const QuickLookOptions& options = {},
                    QuickLookContents* contents = nullptr);

// The world-space axis-aligned bounds of a scene's meshes and analytic spheres
// (worldOrigin + each stored position).
struct Bounds {
    glm::dvec3 lower{std::numeric_limits<double>::infinity()};
    glm::dvec3 upper{-std::numeric_limits<double>::infinity()};

    bool empty() const { return !(lower.x <= upper.x); }
    glm::dvec3 center() const {
        return empty() ? glm::dvec3(0.0) : 0.5 * (lower + upper);
    }
    // Half the diagonal, at least the minimum radius above (1 for empty bounds).
    double radius() const;
};
Bounds worldBounds(const Scene& scene);

// A camera in world space.
struct WorldCamera {
    glm::dvec3 eye{0.0}, lookAt{0.0}, up{0.0, 1.0, 0.0};
};

// The framing camera for `bounds` at azimuth kQuickLookAzimuth + azimuthOffset, for an
// image of `width` x `height` and a vertical field of view of `fovYDegrees`.
WorldCamera framingCamera(const Bounds& bounds, double azimuthOffset, int width,
                          int height, double fovYDegrees = CameraSettings{}.fovYDegrees);

// Moves `scene` (its meshes, spheres, point and spot lights and strips) so that
// `camera`'s eye becomes its worldOrigin, and makes `camera` its camera; width, height
// and fovY are kept. The stored lookAt is brought within 1e15 of the eye along its
// direction when it is further (a huge model's centre), for the camera's float
// arithmetic.
void placeCamera(Scene& scene, const WorldCamera& camera);

// Adds the three rig lights (placed by the camera's azimuth), the ambient, the
// background, shadows on, and the floor under `bounds`, to a scene whose camera is set.
void addLightRig(Scene& scene, const Bounds& bounds);

}  // namespace illum
