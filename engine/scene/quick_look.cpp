#include "engine/scene/quick_look.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "engine/core/error.h"
#include "engine/scene/detail/text.h"
#include "engine/scene/gltf_file.h"
#include "engine/scene/scene_file.h"

namespace illum {
namespace {

constexpr double kMaxLookAtDistance = 1e15;

double toRadians(double degrees) { return degrees * (3.14159265358979323846 / 180.0); }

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

WorldCamera framingCamera(const Bounds& bounds, double azimuthOffset, int width,
                          int height, double fovYDegrees) {
    // The bounding sphere fits a cone of half-angle h seen from distance r / sin(h).
    const double halfY = 0.5 * toRadians(fovYDegrees);
    const double halfX = std::atan(std::tan(halfY) * double(width) / double(height));
    const double distance =
        kQuickLookMargin * bounds.radius() / std::sin(std::min(halfX, halfY));
    WorldCamera camera;
    camera.lookAt = bounds.center();
    camera.eye = camera.lookAt + distance * direction(kQuickLookAzimuth + azimuthOffset,
                                                      kQuickLookElevation);
    return camera;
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
    }
    for (StripLight& strip : scene.strips) {
        for (Vec3& p : strip.points) p = move(p);
        strip.path = makeStripPath(strip);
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
        scene.lights.push_back(light);
    }
    scene.ambientIntensity = Color(kQuickLookAmbient);
    scene.background = Color(kQuickLookBackground);
    scene.settings.shadows = true;
    addFloor(scene, bounds);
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

    QuickLookContents added;
    added.framed = !ownCamera || options.force || options.turntableDegrees.has_value();
    added.rig = !ownLights || options.force;
    const Bounds bounds = worldBounds(scene);
    if (added.framed) {
        scene.camera.width = options.width;
        scene.camera.height = options.height;
        placeCamera(scene, framingCamera(bounds, options.turntableDegrees.value_or(0.0),
                                         options.width, options.height,
                                         scene.camera.fovYDegrees));
    }
    if (added.rig) {
        scene.lights.clear();  // the file's own, when forced
        scene.strips.clear();
        addLightRig(scene, bounds);
    }
    if (contents) *contents = added;
    return scene;
}

}  // namespace illum
