#include "engine/raycast/embree_scene.h"

#include <chrono>
#include <cstring>
#include <string>

#include "engine/core/error.h"
#include "engine/raycast/embree_scene_impl.h"

namespace illum {

namespace {

// Embree reports errors through one callback (tutorials/minimal); we keep the first.
void recordError(void* userPtr, RTCError, const char* message) {
    auto* firstError = static_cast<std::string*>(userPtr);
    if (firstError->empty()) firstError->assign(message ? message : "unknown error");
}

void checkDevice(RTCDevice device, const std::string& firstError, const char* step) {
    if (rtcGetDeviceError(device) != RTC_ERROR_NONE || !firstError.empty()) {
        throw Error(std::string("Embree: ") + step + ": " + firstError);
    }
}

RTCBuildQuality embreeQuality(BuildQuality quality) {
    switch (quality) {
        case BuildQuality::Low: return RTC_BUILD_QUALITY_LOW;
        case BuildQuality::High: return RTC_BUILD_QUALITY_HIGH;
        case BuildQuality::Medium: break;
    }
    return RTC_BUILD_QUALITY_MEDIUM;
}

void attachMesh(RTCDevice device, RTCScene scene, const TriangleMesh& mesh,
                const ShadingMesh& shading) {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    // New buffers are allocated by Embree with the padding its SIMD loads need.
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
        mesh.positions.size()));
    auto* indices = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t),
        mesh.triangles.size()));
    if (vertices && indices) {
        std::memcpy(vertices, mesh.positions.data(), mesh.positions.size() * sizeof(Vec3));
        for (size_t i = 0; i < shading.records.size(); ++i) {
            for (int corner = 0; corner < 3; ++corner) {
                indices[3 * i + corner] = shading.records[i].vertices[corner];
            }
        }
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene, geometry);
    rtcReleaseGeometry(geometry);
}

uint32_t attachSpheres(RTCDevice device, RTCScene scene,
                       const std::vector<AnalyticSphere>& spheres) {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    auto* points = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float),
        spheres.size()));
    if (points) {
        for (size_t i = 0; i < spheres.size(); ++i) {
            points[4 * i + 0] = spheres[i].center.x;
            points[4 * i + 1] = spheres[i].center.y;
            points[4 * i + 2] = spheres[i].center.z;
            points[4 * i + 3] = spheres[i].radius;
        }
    }
    rtcCommitGeometry(geometry);
    uint32_t id = rtcAttachGeometry(scene, geometry);
    rtcReleaseGeometry(geometry);
    return id;
}

}  // namespace

EmbreeScene::EmbreeScene(const Scene& scene, BuildQuality quality)
    : impl_(std::make_unique<Impl>()) {
    std::string& firstError = impl_->firstError;
    impl_->device = rtcNewDevice(nullptr);
    if (!impl_->device) throw Error("Embree: cannot create a device");
    rtcSetDeviceErrorFunction(impl_->device, recordError, &firstError);

    using Clock = std::chrono::steady_clock;
    auto start = Clock::now();
    uint32_t firstTriangleId = 0;
    for (const TriangleMesh& mesh : scene.meshes) {
        impl_->shadingMeshes.push_back(makeShadingMesh(mesh, mortonOrder(mesh), firstTriangleId));
        firstTriangleId += uint32_t(mesh.triangleCount());
    }
    impl_->scene = rtcNewScene(impl_->device);
    rtcSetSceneBuildQuality(impl_->scene, embreeQuality(quality));
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
        attachMesh(impl_->device, impl_->scene, scene.meshes[i], impl_->shadingMeshes[i]);
    }
    if (!scene.spheres.empty()) {
        impl_->sphereGeometryId = attachSpheres(impl_->device, impl_->scene, scene.spheres);
    }
    auto attached = Clock::now();
    rtcCommitScene(impl_->scene);
    impl_->prepareSeconds = std::chrono::duration<double>(attached - start).count();
    impl_->buildSeconds = std::chrono::duration<double>(Clock::now() - attached).count();
    checkDevice(impl_->device, firstError, "building the scene");
}

EmbreeScene::~EmbreeScene() = default;

double EmbreeScene::buildSeconds() const { return impl_->buildSeconds; }
double EmbreeScene::prepareSeconds() const { return impl_->prepareSeconds; }
const std::vector<ShadingMesh>& EmbreeScene::shadingMeshes() const {
    return impl_->shadingMeshes;
}
uint32_t EmbreeScene::sphereGeometryId() const { return impl_->sphereGeometryId; }

}  // namespace illum
