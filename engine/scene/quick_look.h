#pragma once
// The quick look (docs/scene-format.md, "Quick look"): a whole Scene for a model file
// (.obj, .obj.gz, .gltf, .glb) with no scene file. What the file does not bring is filled
// in: a camera that finds the model, lights and, for an object, a neutral floor. The
// rule: an OBJ always gets all of them; a glTF keeps its own camera when it has one
// (unless a turntable frame or `force` asks for the framing camera), and its own lights
// when it has any; without lights it gets the rig (and the floor, for an object).
//
// Directions follow glTF and most OBJ files: y is up, the model faces +z. An azimuth is
// measured about +y from +z towards +x (counter-clockwise seen from above, so a larger
// azimuth moves the camera to its right); an elevation above the xz-plane. Angles in
// degrees.
//
// Object or interior, decided by a probe (raycast/face_probe.h: Embree through the
// renderer's own trace, a few thousand rays), so that a room is seen from inside:
// - the object probe: for each of the 8 azimuths kQuickLookAzimuth + 45 k (k = 0..7) at
//   kQuickLookElevation, a kQuickLookProbeColumns-wide grid of rays through the framing
//   camera's image, counting the first hits' front and back faces;
// - the inside probe: kQuickLookInsideRays rays from the bounds' centre, evenly over the
//   sphere (a Fibonacci lattice), counting the rays whose first hit is a front face.
// The model is an interior when at least kQuickLookInsideFront of the inside probe's
// rays meet a front face (a room's walls face its inside; a closed object's inside shows
// the backs of its faces) and fewer than kQuickLookSeenOutside of those hits are on
// faces that the object probe sees in front from any of its 8 views (the inside cannot
// be seen from outside: a room's outside shows the backs of its walls, or outer walls
// of their own; an open box shows its inside through its open side, and is an object:
// measured, the conference room 0.08 and the Cornell boxes 0.44 to 0.86), and the outside
// is plain: the object probe's front hits fall on fewer than kQuickLookPlainOutside
// distinct faces per hit (a building's outer walls are a few large faces; a closed object
// with a hollow, a teapot or a car's cabin, shows a finely tessellated surface; measured
// on the shared models: Sponza 0.04, Šibenik 0.47, the conference room 0.29, against 0.84
// for the sports car and 0.88 for McGuire's teapot). Anything else is an object, framed
// from the azimuth whose probe sees the most front faces: the first, in the order k =
// 0..7, that sees at least kQuickLookAzimuthTie of the most (so a model that looks about
// alike from everywhere keeps kQuickLookAzimuth).
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "engine/math/types.h"
#include "engine/raycast/face_probe.h"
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

// The probes (above).
inline constexpr int kQuickLookAzimuths = 8;       // 45 degrees apart
inline constexpr int kQuickLookProbeColumns = 48;  // rows: the image's shape
inline constexpr double kQuickLookAzimuthTie = 0.9;
inline constexpr int kQuickLookInsideRays = 512;
inline constexpr double kQuickLookInsideFront = 0.5;
inline constexpr double kQuickLookSeenOutside = 0.25;
inline constexpr double kQuickLookPlainOutside = 0.65;

// An interior's camera stands in the room: over the bounds' centre, at eye height above
// the floor, the lowest upward-facing surface a ray straight down from the centre meets
// (else the bounds' lowest y). The room's height H is from there to the bounds' top. Eye
// height: kQuickLookEyeHeight when H is in kQuickLookMetreRoom (the units look like
// metres), else kQuickLookEyeFraction H. It looks level along the bounds' longer
// horizontal axis, towards the side with more free space along it, standing back from the
// centre by kQuickLookStandBack of the free space behind; its vertical field of view is
// kQuickLookInteriorFovY.
inline constexpr double kQuickLookEyeHeight = 1.6;
inline constexpr double kQuickLookMetreRoom[2] = {2.2, 100.0};
inline constexpr double kQuickLookEyeFraction = 0.6;
inline constexpr double kQuickLookStandBack = 0.5;
inline constexpr float kQuickLookInteriorFovY = 60.0f;

// An interior's rig: no floor, the ambient and background of the object's rig, a key
// point light at eye height over the bounds' centre (a lamp in the middle of the room)
// that casts shadows, and a headlight at the eye that does not; no attenuation, so the
// exposure does not depend on the room's size.
inline constexpr float kQuickLookRoomKey = 0.55f;
inline constexpr float kQuickLookHeadlight = 0.35f;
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
    // degrees of azimuth about the bounds' vertical axis (an interior's: its view
    // direction about its eye).
    std::optional<double> turntableDegrees;
    int width = CameraSettings{}.width;  // the framing camera's image
    int height = CameraSettings{}.height;
    // The camera flags (docs/scene-format.md, "Quick look"). Any of azimuth, elevation
    // and distance asks for the orbit camera, an interior's too: from that azimuth
    // (default: the probe's choice) and elevation (default kQuickLookElevation), at
    // `distance` times the framing distance (default 1).
    std::optional<double> azimuth, elevation, distance;
    // --fov, --eye and --look-at (world space), so that the framing and the rig follow
    // the camera they make; the settings table then sets them as on any scene.
    std::optional<double> fovYDegrees;
    std::optional<glm::dvec3> eye, lookAt;
    // --emissive-lights: the model's emitting materials light it (mesh lights), and so
    // count as its own lights: a model that has some gets no rig.
    bool emissiveLights = false;
};

// What the quick look added to the file's contents, and what it found.
struct QuickLookContents {
    bool framed = false;    // the framing camera (else the glTF's own)
    bool rig = false;       // the lights, the ambient and (for an object) the floor
    bool interior = false;  // framed from inside (the probe's rule above)
    double azimuth = 0.0;   // an object's framing azimuth, before any turntable turn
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

// The framing distance: where the bounding sphere fits the narrower field of view of a
// `width` x `height` image of vertical field of view `fovYDegrees`, with
// kQuickLookMargin to spare: d = margin r / sin(min(fovX, fovY) / 2).
double framingDistance(const Bounds& bounds, int width, int height, double fovYDegrees);

// The orbit camera: looking at the bounds' centre from `azimuth` and `elevation`, at
// distanceScale times the framing distance.
WorldCamera orbitCamera(const Bounds& bounds, double azimuth, double elevation,
                        double distanceScale, int width, int height, double fovYDegrees);

// The framing camera for `bounds` at azimuth kQuickLookAzimuth + azimuthOffset and
// kQuickLookElevation, at the framing distance.
WorldCamera framingCamera(const Bounds& bounds, double azimuthOffset, int width,
                          int height, double fovYDegrees = CameraSettings{}.fovYDegrees);

// The object probe of `camera`'s view (kQuickLookProbeColumns wide, the image's shape),
// in the space of `scene` (which `probe` was built from).
FaceCounts probeView(const FaceProbe& probe, const Scene& scene,
                     const WorldCamera& camera, int width, int height, double fovYDegrees,
                     std::vector<uint64_t>* frontFaces = nullptr);

// The probes' verdict on the model in `scene` (the rule above): whether it is an
// interior, and an object's framing azimuth.
struct QuickLookFraming {
    bool interior = false;
    double azimuth = kQuickLookAzimuth;
    std::vector<FaceCounts> azimuths;  // the object probe's counts, k = 0..7
    FaceCounts inside;                 // the inside probe's
    int insideSeenOutside = 0;  // its front hits on faces the object probe saw in front
    double outsideDistinct = 0.0;  // the object probe's distinct front faces per hit
};
QuickLookFraming chooseFraming(const FaceProbe& probe, const Scene& scene,
                               const Bounds& bounds, int width, int height,
                               double fovYDegrees);

// An interior's camera and what its rig needs: the eye, the floor's y and the room's
// height above it (the rule above), the view turned by `turnDegrees` about +y.
struct InteriorView {
    WorldCamera camera;
    double floorY = 0.0, roomHeight = 0.0;
    glm::dvec3 keyLight{0.0};  // over the bounds' centre, at eye height
};
InteriorView interiorView(const FaceProbe& probe, const Scene& scene,
                          const Bounds& bounds, double turnDegrees = 0.0);

// Moves `scene` (its meshes, spheres, point and spot lights and strips) so that
// `camera`'s eye becomes its worldOrigin, and makes `camera` its camera; width, height
// and fovY are kept. The stored lookAt is brought within 1e15 of the eye along its
// direction when it is further (a huge model's centre), for the camera's float
// arithmetic.
void placeCamera(Scene& scene, const WorldCamera& camera);

// Adds the three rig lights (placed by the camera's azimuth), the ambient, the
// background, shadows on, and the floor under `bounds`, to a scene whose camera is set.
void addLightRig(Scene& scene, const Bounds& bounds);

// An interior's rig (above) for `view`, to a scene whose camera is set.
void addInteriorRig(Scene& scene, const InteriorView& view);

}  // namespace illum
