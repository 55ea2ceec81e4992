#include "engine/scene/quick_look.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "engine/core/error.h"
#include "engine/scene/camera.h"
#include "engine/scene/detail/text.h"
#include "engine/scene/gltf_file.h"
#include "engine/scene/mesh_lights.h"
#include "engine/scene/scene_file.h"

namespace illum {
namespace {

constexpr double kMaxLookAtDistance = 1e15;
constexpr double kPiDouble = 3.14159265358979323846;

double toRadians(double degrees) { return degrees * (kPiDouble / 180.0); }

// The unit vector at `azimuth` and `elevation` (degrees; quick_look.h's convention).
glm::dvec3 direction(double azimuth, double elevation) {
    double a = toRadians(azimuth), e = toRadians(elevation);
    return {std::sin(a) * std::cos(e), std::sin(e), std::cos(a) * std::cos(e)};
}

void include(Bounds& bounds, const glm::dvec3& point) {
    bounds.lower = glm::min(bounds.lower, point);
    bounds.upper = glm::max(bounds.upper, point);
}

Vec3 storedPosition(const glm::dvec3& position, const std::string& path) {
    Vec3 stored(position);
    if (!std::isfinite(stored.x) || !std::isfinite(stored.y) || !std::isfinite(stored.z))
        throw SceneError(path, "",
                         "a position does not fit in a float measured from the "
                         "quick look's camera");
    return stored;
}

// The file's bytes' hash (Scene::sourceHash); fails as a scene file does when the
// model cannot be read.
std::string modelHash(const std::string& path, const SceneFiles& files) {
    if (std::string problem = files.problem(path); !problem.empty())
        throw SceneError(path, "", "cannot open the model file: " + problem);
    std::string problem;
    std::optional<FileBytes> bytes = files.read(path, problem);
    if (!bytes) throw SceneError(path, "", "cannot read the model file: " + problem);
    return sourceHashOf(bytes->bytes());
}

void addFloor(Scene& scene, const Bounds& bounds) {
    const double radius = bounds.radius();
    const glm::dvec3 center = bounds.center();
    const double lowest = bounds.empty() ? center.y - radius : bounds.lower.y;
    const glm::dvec3 floorCenter(center.x, lowest - kQuickLookFloorGap * radius,
                                 center.z);
    const double side = kQuickLookFloorScale * 2.0 * radius;

    Material material{kQuickLookFloorName};
    material.diffuse = Color(kQuickLookFloorDiffuse);
    const uint32_t materialId = uint32_t(scene.materials.size());
    scene.materials.push_back(material);
    TriangleMesh floor = makeQuad(Vec2(1.0f), materialId);
    floor.name = kQuickLookFloorName;
    for (Vec3& p : floor.positions) {
        p = storedPosition(floorCenter + side * glm::dvec3(p) - scene.worldOrigin,
                           scene.sourcePath);
    }
    scene.meshes.push_back(std::move(floor));
}

}  // namespace

bool isModelPath(const std::string& path) {
    std::string lower = lowerCase(path);
    return endsWith(lower, ".obj") || endsWith(lower, ".obj.gz") || isGltfPath(path);
}

double Bounds::radius() const {
    if (empty()) return 1.0;
    double size = 0.5 * glm::length(upper - lower);
    double far = std::max({std::abs(lower.x), std::abs(lower.y), std::abs(lower.z),
                           std::abs(upper.x), std::abs(upper.y), std::abs(upper.z)});
    return std::max({size, kQuickLookRelativeMinRadius * far, kQuickLookMinRadius});
}

Bounds worldBounds(const Scene& scene) {
    Bounds bounds;
    for (const TriangleMesh& mesh : scene.meshes) {
        for (const Vec3& p : mesh.positions)
            include(bounds, scene.worldOrigin + glm::dvec3(p));
    }
    for (const AnalyticSphere& sphere : scene.spheres) {
        glm::dvec3 center = scene.worldOrigin + glm::dvec3(sphere.center);
        include(bounds, center - glm::dvec3(sphere.radius));
        include(bounds, center + glm::dvec3(sphere.radius));
    }
    return bounds;
}

double framingDistance(const Bounds& bounds, int width, int height, double fovYDegrees) {
    // The bounding sphere fits a cone of half-angle h seen from distance r / sin(h).
    const double halfY = 0.5 * toRadians(fovYDegrees);
    const double halfX = std::atan(std::tan(halfY) * double(width) / double(height));
    return kQuickLookMargin * bounds.radius() / std::sin(std::min(halfX, halfY));
}

WorldCamera orbitCamera(const Bounds& bounds, double azimuth, double elevation,
                        double distanceScale, int width, int height, double fovYDegrees) {
    WorldCamera camera;
    camera.lookAt = bounds.center();
    camera.eye = camera.lookAt + distanceScale *
                                     framingDistance(bounds, width, height, fovYDegrees) *
                                     direction(azimuth, elevation);
    return camera;
}

WorldCamera framingCamera(const Bounds& bounds, double azimuthOffset, int width,
                          int height, double fovYDegrees) {
    return orbitCamera(bounds, kQuickLookAzimuth + azimuthOffset, kQuickLookElevation,
                       1.0, width, height, fovYDegrees);
}

FaceCounts probeView(const FaceProbe& probe, const Scene& scene,
                     const WorldCamera& camera, int width, int height, double fovYDegrees,
                     std::vector<uint64_t>* frontFaces) {
    const int columns = kQuickLookProbeColumns;
    const int rows = std::max(1, int(std::lround(double(columns) * height / width)));
    CameraSettings settings;
    settings.eye = Vec3(camera.eye - scene.worldOrigin);
    settings.lookAt = Vec3(camera.lookAt - scene.worldOrigin);
    settings.up = Vec3(camera.up);
    settings.fovYDegrees = float(fovYDegrees);
    const Camera grid(settings, columns, rows);
    std::vector<Ray> rays;
    for (int y = 0; y < rows; ++y) {
        for (int x = 0; x < columns; ++x)
            rays.push_back(grid.primaryRay(float(x) + 0.5f, float(y) + 0.5f));
    }
    return probe.count(rays, frontFaces);
}

QuickLookFraming chooseFraming(const FaceProbe& probe, const Scene& scene,
                               const Bounds& bounds, int width, int height,
                               double fovYDegrees) {
    QuickLookFraming framing;
    int most = 0;
    std::vector<uint64_t> outside;  // the front faces any azimuth sees
    for (int k = 0; k < kQuickLookAzimuths; ++k) {
        const double offset = 360.0 * k / kQuickLookAzimuths;
        framing.azimuths.push_back(probeView(
            probe, scene, framingCamera(bounds, offset, width, height, fovYDegrees),
            width, height, fovYDegrees, &outside));
        most = std::max(most, framing.azimuths.back().front);
    }
    int chosen = 0;
    while (framing.azimuths[chosen].front < kQuickLookAzimuthTie * most) ++chosen;
    framing.azimuth = kQuickLookAzimuth + 360.0 * chosen / kQuickLookAzimuths;

    // The inside probe: a Fibonacci lattice of directions from the bounds' centre.
    std::vector<Ray> rays;
    const Vec3 center(bounds.center() - scene.worldOrigin);
    const double golden = kPiDouble * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < kQuickLookInsideRays; ++i) {
        const double y = 1.0 - 2.0 * (i + 0.5) / kQuickLookInsideRays;
        const double ring = std::sqrt(std::max(0.0, 1.0 - y * y));
        rays.push_back(Ray{
            center, Vec3(ring * std::cos(golden * i), y, ring * std::sin(golden * i))});
    }
    std::vector<uint64_t> inside;
    framing.inside = probe.count(rays, &inside);
    std::sort(outside.begin(), outside.end());
    for (uint64_t face : inside)
        framing.insideSeenOutside +=
            std::binary_search(outside.begin(), outside.end(), face);
    // How plain the outside is: distinct faces per front hit, over the 8 views.
    const size_t outsideHits = outside.size();
    outside.erase(std::unique(outside.begin(), outside.end()), outside.end());
    framing.outsideDistinct = outsideHits ? double(outside.size()) / outsideHits : 0.0;
    framing.interior =
        framing.inside.front >= kQuickLookInsideFront * kQuickLookInsideRays &&
        framing.insideSeenOutside < kQuickLookSeenOutside * framing.inside.front &&
        framing.outsideDistinct < kQuickLookPlainOutside;
    return framing;
}

InteriorView interiorView(const FaceProbe& probe, const Scene& scene,
                          const Bounds& bounds, double turnDegrees) {
    const glm::dvec3 center = bounds.center();
    const double step = 1e-4 * bounds.radius();  // past a hit, to trace on
    auto hitDistance = [&](const glm::dvec3& from, const glm::dvec3& along) {
        return probe.firstHit(Ray{Vec3(from - scene.worldOrigin), Vec3(along)});
    };
    // The floor: the lowest upward-facing surface straight down from the centre (below
    // any table).
    InteriorView view;
    view.floorY = bounds.lower.y;
    glm::dvec3 from = center;
    for (int i = 0; i < 256; ++i) {
        std::optional<FaceProbe::Hit> hit = hitDistance(from, {0.0, -1.0, 0.0});
        if (!hit) break;
        from.y -= double(hit->t);
        if (hit->front) view.floorY = from.y;
        from.y -= step;
    }
    const glm::dvec3 floor(center.x, view.floorY, center.z);
    view.roomHeight = bounds.upper.y - view.floorY;
    const bool metres = view.roomHeight >= kQuickLookMetreRoom[0] &&
                        view.roomHeight <= kQuickLookMetreRoom[1];
    const double eyeHeight =
        metres ? kQuickLookEyeHeight : kQuickLookEyeFraction * view.roomHeight;
    const glm::dvec3 standing = floor + glm::dvec3(0.0, eyeHeight, 0.0);
    view.keyLight = standing;

    // Along the longer horizontal axis, towards the side with more free space.
    const glm::dvec3 extent = bounds.upper - bounds.lower;
    const glm::dvec3 axis =
        extent.x >= extent.z ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 0, 1);
    auto freeSpace = [&](double sign) {  // along sign * axis, at most to the bounds
        const double toBounds = glm::dot(
            axis, sign > 0.0 ? bounds.upper - standing : standing - bounds.lower);
        std::optional<FaceProbe::Hit> hit = hitDistance(standing, sign * axis);
        return std::max(0.0, hit ? std::min(double(hit->t), toBounds) : toBounds);
    };
    const double ahead = freeSpace(1.0), behind = freeSpace(-1.0);
    glm::dvec3 forward = ahead >= behind ? axis : -axis;
    const double back = std::min(ahead, behind);
    const glm::dvec3 eye = standing - kQuickLookStandBack * back * forward;
    const double turn = toRadians(turnDegrees);  // about +y: (x, z) -> rotated
    forward = glm::dvec3(forward.x * std::cos(turn) + forward.z * std::sin(turn), 0.0,
                         -forward.x * std::sin(turn) + forward.z * std::cos(turn));
    view.camera.eye = eye;
    view.camera.lookAt = eye + std::max(ahead, behind) * forward;
    return view;
}

void placeCamera(Scene& scene, const WorldCamera& camera) {
    const glm::dvec3 shift = scene.worldOrigin - camera.eye;  // old scene -> new scene
    auto move = [&](const Vec3& p) {
        return storedPosition(glm::dvec3(p) + shift, scene.sourcePath);
    };
    for (TriangleMesh& mesh : scene.meshes) {
        for (Vec3& p : mesh.positions) p = move(p);
    }
    for (AnalyticSphere& sphere : scene.spheres) sphere.center = move(sphere.center);
    for (Light& light : scene.lights) {
        if (auto* point = std::get_if<PointLight>(&light))
            point->position = move(point->position);
        if (auto* spot = std::get_if<SpotLight>(&light))
            spot->position = move(spot->position);
        if (auto* strip = std::get_if<StripLight>(&light)) {
            for (Vec3& p : strip->points) p = move(p);
            strip->path = makeStripPath(*strip);
        }
    }
    scene.worldOrigin = camera.eye;
    scene.camera.eye = Vec3(0.0f);
    // lookAt gives the direction only: kept within kMaxLookAtDistance, so that the
    // camera's float arithmetic (the square of its length) stays finite for huge models.
    glm::dvec3 forward = camera.lookAt - camera.eye;
    const double length = glm::length(forward);
    if (length > kMaxLookAtDistance) forward *= kMaxLookAtDistance / length;
    scene.camera.lookAt = storedPosition(forward, scene.sourcePath);
    scene.camera.up = Vec3(camera.up);
}

void addLightRig(Scene& scene, const Bounds& bounds) {
    // The camera's azimuth: of the direction from what it looks at to its eye.
    const glm::dvec3 toEye = glm::dvec3(scene.camera.eye - scene.camera.lookAt);
    const double cameraAzimuth =
        std::atan2(toEye.x, toEye.z) * (180.0 / 3.14159265358979323846);
    for (const RigLight& rig : {kQuickLookKey, kQuickLookFill, kQuickLookRim}) {
        DirectionalLight light;
        light.intensity = Color(rig.intensity);
        light.direction = Vec3(-direction(cameraAzimuth + rig.azimuth, rig.elevation));
        if (!rig.castShadows) light.castShadows = false;
        scene.lights.emplace_back(std::in_place_type<DirectionalLight>, light);
    }
    scene.ambientIntensity = Color(kQuickLookAmbient);
    scene.background = Color(kQuickLookBackground);
    scene.settings.shadows = true;
    addFloor(scene, bounds);
}

void addInteriorRig(Scene& scene, const InteriorView& view) {
    PointLight key;
    key.intensity = Color(kQuickLookRoomKey);
    key.position = storedPosition(view.keyLight - scene.worldOrigin, scene.sourcePath);
    scene.lights.emplace_back(std::in_place_type<PointLight>, key);
    PointLight headlight;
    headlight.intensity = Color(kQuickLookHeadlight);
    headlight.position = scene.camera.eye;
    headlight.castShadows = false;
    scene.lights.emplace_back(std::in_place_type<PointLight>, headlight);
    scene.ambientIntensity = Color(kQuickLookAmbient);
    scene.background = Color(kQuickLookBackground);
    scene.settings.shadows = true;
}

Scene loadQuickLook(const std::string& path, const SceneFiles& files,
                    const QuickLookOptions& options, QuickLookContents* contents) {
    const bool gltf = isGltfPath(path);
    Scene scene;
    bool ownCamera = false, ownLights = false;
    if (gltf) {
        GltfContents gltfContents;
        scene = parseGltfScene(path, files,
                               GltfSceneOptions{options.gltfCamera, options.gltfVolume},
                               &gltfContents);
        ownCamera = gltfContents.camera;
        ownLights = gltfContents.lights > 0;
    } else {
        if (!options.gltfCamera.empty()) {
            throw SceneError(path, "",
                             "has no cameras to choose from: only a glTF file has (got "
                             "camera '" +
                                 options.gltfCamera + "')");
        }
        const std::string hash = modelHash(path, files);  // glTF's parser sets it
        scene.materials.push_back(Material{"default"});
        loadObjMesh(path, Mat4(1.0f), "", scene, files);
        scene.sourceHash = hash;
    }
    scene.sourcePath = path;

    if (options.emissiveLights) {
        scene.settings.emissiveLights = true;
        syncMeshLights(scene);
        ownLights = ownLights || !scene.lights.empty();
    }
    QuickLookContents added;
    const bool orbit = options.azimuth || options.elevation || options.distance;
    added.framed =
        !ownCamera || options.force || options.turntableDegrees.has_value() || orbit;
    added.rig = !ownLights || options.force;
    const Bounds bounds = worldBounds(scene);
    std::optional<InteriorView> interior;
    if (added.framed) {
        const int width = options.width, height = options.height;
        const double fovY = options.fovYDegrees.value_or(scene.camera.fovYDegrees);
        const double turn = options.turntableDegrees.value_or(0.0);
        QuickLookFraming framing;
        if (!options.azimuth || !orbit) {
            const FaceProbe probe(scene);
            framing = chooseFraming(probe, scene, bounds, width, height, fovY);
            if (framing.interior && !orbit)
                interior = interiorView(probe, scene, bounds, turn);
        }
        added.interior = interior.has_value();
        added.azimuth = options.azimuth.value_or(framing.azimuth);
        WorldCamera camera =
            interior ? interior->camera
                     : orbitCamera(bounds, added.azimuth + turn,
                                   options.elevation.value_or(kQuickLookElevation),
                                   options.distance.value_or(1.0), width, height, fovY);
        if (options.eye) camera.eye = *options.eye;
        if (options.lookAt) camera.lookAt = *options.lookAt;
        scene.camera.width = width;
        scene.camera.height = height;
        scene.camera.fovYDegrees =
            float(options.fovYDegrees.value_or(interior ? kQuickLookInteriorFovY : fovY));
        placeCamera(scene, camera);
    }
    if (added.rig) {
        scene.lights.clear();  // the file's own, when forced
        if (interior)
            addInteriorRig(scene, *interior);
        else
            addLightRig(scene, bounds);
    }
    if (contents) *contents = added;
    return scene;
}

}  // namespace illum
