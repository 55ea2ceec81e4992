#include "engine/raycast/embree_scene.h"

#if defined(__GLIBC__)
#include <malloc.h>

#include <algorithm>
#endif

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>

#include "engine/core/error.h"
#include "engine/core/overloaded.h"
#include "engine/raycast/detail/embree_scene_impl.h"
#include "engine/shading/lights.h"
#include "engine/texture/surface_terms.h"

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

// Embree's memory monitor: bytes > 0 for an allocation, < 0 for a free (any thread).
bool countBytes(void* userPtr, ssize_t bytes, bool /*post*/) {
    auto* impl = static_cast<EmbreeScene::Impl*>(userPtr);
    int64_t now = impl->embreeBytes.fetch_add(bytes) + bytes;
    int64_t peak = impl->peakEmbreeBytes.load();
    while (now > peak && !impl->peakEmbreeBytes.compare_exchange_weak(peak, now)) {
    }
    return true;  // never refuse
}

RTCBuildQuality embreeQuality(BuildQuality quality) {
    switch (quality) {
        case BuildQuality::Low:
            return RTC_BUILD_QUALITY_LOW;
        case BuildQuality::High:
            return RTC_BUILD_QUALITY_HIGH;
        case BuildQuality::Medium:
            break;
    }
    return RTC_BUILD_QUALITY_MEDIUM;
}

// A cut-out mesh's filter, for closest-hit and shadow rays alike: each candidate hit
// on a triangle whose material's coverage there is below its cutoff is rejected, and
// Embree goes on to the next surface along the ray. The hit's barycentrics are
// recomputed from the triangle's edges (as recomputeHit does), so that the verdict is
// the same on every ISA. Without textures in the trace's context, nothing is cut.
void cutAwayHits(const RTCFilterFunctionNArguments* args) {
    const auto* context = reinterpret_cast<const TraceContext*>(args->context);
    if (!context->textures) return;
    const auto& cutout = *static_cast<const CutoutMesh*>(args->geometryUserPtr);
    const Scene& scene = *cutout.scene;
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] == 0) continue;
        const TriangleRecord& record =
            cutout.shading->records[RTCHitN_primID(args->hit, args->N, i)];
        const Material& material = scene.materials[record.materialId];
        if (!material.textured()) continue;
        const MaterialTextures& textures = scene.materialTextures[material.textures];
        if (!cutsOut(textures)) continue;
        const TriangleEdges& edges =
            (*cutout.edges)[cutout.firstEdge + RTCHitN_primID(args->hit, args->N, i)];
        Vec3 origin(RTCRayN_org_x(args->ray, args->N, i),
                    RTCRayN_org_y(args->ray, args->N, i),
                    RTCRayN_org_z(args->ray, args->N, i));
        Vec3 direction(RTCRayN_dir_x(args->ray, args->N, i),
                       RTCRayN_dir_y(args->ray, args->N, i),
                       RTCRayN_dir_z(args->ray, args->N, i));
        TriangleCrossing c =
            crossTriangle(origin, direction, edges.p0, edges.e1, edges.e2);
        float u = RTCHitN_u(args->hit, args->N, i), v = RTCHitN_v(args->hit, args->N, i);
        if (finiteCrossing(c)) u = c.u, v = c.v;
        if (cutAway(textures, *context->textures, *cutout.shading->mesh, record.vertices,
                    u, v))
            args->valid[i] = 0;
    }
}

void attachMesh(RTCDevice device, RTCScene scene, const TriangleMesh& mesh,
                const ShadingMesh& shading, const CutoutMesh* cutout) {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    // A new vertex buffer: Embree allocates it with the padding its SIMD loads need.
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), mesh.positions.size()));
    if (vertices) {
        std::memcpy(vertices, mesh.positions.data(),
                    mesh.positions.size() * sizeof(Vec3));
    }
    // The indices are read in place from the records (their first field): 12 bytes per
    // triangle less than a copy. Index reads need no padding.
    static_assert(offsetof(TriangleRecord, vertices) == 0);
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                               shading.records.data(), 0, sizeof(TriangleRecord),
                               shading.records.size());
    if (cutout) {  // only meshes with cut-outs pay for a filter
        rtcSetGeometryUserData(geometry, const_cast<CutoutMesh*>(cutout));
        rtcSetGeometryIntersectFilterFunction(geometry, cutAwayHits);
        rtcSetGeometryOccludedFilterFunction(geometry, cutAwayHits);
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene, geometry);
    rtcReleaseGeometry(geometry);
}

uint32_t attachSpheres(RTCDevice device, RTCScene scene,
                       const std::vector<AnalyticSphere>& spheres) {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    auto* points = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                4 * sizeof(float), spheres.size()));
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

// A strip light's tube in single precision, as Embree and recomputeTubeHit (trace.h)
// both take it.
EmitterGeometry stripTube(const StripLight& strip) {
    EmitterGeometry tube;
    tube.shape = EmitterGeometry::Shape::Tube;
    for (const glm::dvec3& point : strip.path->vertices())
        tube.points.push_back(Vec3(point));
    tube.radius = strip.radius;
    return tube;
}

// A strip light's tube: Embree's round linear curve along its path's chords (each a cone
// with round ends, here of one radius), as geometry `id` of the tubes' own scene.
void attachStripTube(RTCDevice device, RTCScene scene, const EmitterGeometry& tube,
                     uint32_t id) {
    const std::vector<Vec3>& centre = tube.points;
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE);
    auto* points = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                4 * sizeof(float), centre.size()));
    auto* segments = static_cast<uint32_t*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT,
                                sizeof(uint32_t), centre.size() - 1));
    if (points && segments) {
        for (size_t i = 0; i < centre.size(); ++i) {
            points[4 * i + 0] = centre[i].x;
            points[4 * i + 1] = centre[i].y;
            points[4 * i + 2] = centre[i].z;
            points[4 * i + 3] = tube.radius;
        }
        for (size_t i = 0; i + 1 < centre.size(); ++i) segments[i] = uint32_t(i);
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometryByID(scene, geometry, id);
    rtcReleaseGeometry(geometry);
}

// A quad light's face: two triangles (corner, +edge1, +edge1+edge2) and (corner,
// +edge1+edge2, +edge2), both of normal edge1 x edge2, as Embree and recomputeHit take
// them.
EmitterGeometry quadFace(const QuadLight& quad) {
    Vec3 opposite = quad.corner + quad.edge1 + quad.edge2;
    EmitterGeometry face;
    face.shape = EmitterGeometry::Shape::Face;
    face.points = {quad.corner, quad.corner + quad.edge1, opposite,
                   quad.corner + quad.edge2};
    face.triangles = {TriangleEdges{quad.corner, quad.edge1, opposite - quad.corner},
                      TriangleEdges{quad.corner, opposite - quad.corner, quad.edge2}};
    return face;
}

// A disc light's face: light.h's fan (discRimPoint).
EmitterGeometry discFace(const DiscLight& disc) {
    Vec3 tangent, bitangent;
    discAxes(disc.normal, tangent, bitangent);
    EmitterGeometry face;
    face.shape = EmitterGeometry::Shape::Face;
    for (int k = 0; k < kDiscFaceSegments; ++k) {
        Vec3 a = discRimPoint(disc, tangent, bitangent, k),
             b = discRimPoint(disc, tangent, bitangent, k + 1);
        face.points.insert(face.points.end(), {disc.center, a, b});
        face.triangles.push_back(
            TriangleEdges{disc.center, a - disc.center, b - disc.center});
    }
    return face;
}

// A light's face (a quad's, a disc's: its triangles, three points each but the quad's,
// whose two share four) as geometry `id` of the emitters' own scene.
void attachFace(RTCDevice device, RTCScene scene, const EmitterGeometry& face,
                uint32_t id) {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    size_t corners = face.points.size(), triangles = face.triangles.size();
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), corners));
    auto* indices = static_cast<uint32_t*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(uint32_t), triangles));
    if (vertices && indices) {
        for (size_t i = 0; i < corners; ++i) {
            vertices[3 * i + 0] = face.points[i].x;
            vertices[3 * i + 1] = face.points[i].y;
            vertices[3 * i + 2] = face.points[i].z;
        }
        if (corners == 4) {  // a quad: (0, 1, 2) and (0, 2, 3)
            const uint32_t quad[6] = {0, 1, 2, 0, 2, 3};
            std::copy(quad, quad + 6, indices);
        } else {
            for (size_t i = 0; i < 3 * triangles; ++i) indices[i] = uint32_t(i);
        }
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometryByID(scene, geometry, id);
    rtcReleaseGeometry(geometry);
}

// A sphere light's ball: one of Embree's sphere points, as geometry `id` of the emitters'
// scene, recomputed as analytic spheres are (trace.h's recomputeHit).
EmitterGeometry sphereBall(const SphereLight& sphere) {
    EmitterGeometry ball;
    ball.shape = EmitterGeometry::Shape::Ball;
    ball.points = {sphere.center};
    ball.radius = sphere.radius;
    return ball;
}

void attachBall(RTCDevice device, RTCScene scene, const EmitterGeometry& ball,
                uint32_t id) {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    auto* point = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 1));
    if (point) {
        point[0] = ball.points[0].x;
        point[1] = ball.points[0].y;
        point[2] = ball.points[0].z;
        point[3] = ball.radius;
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometryByID(scene, geometry, id);
    rtcReleaseGeometry(geometry);
}

// What camera rays see of a light that visibleLightsOf lists; one case per kind (the
// one-sample kinds and mesh lights, seen as their objects, are never listed).
EmitterGeometry emitterGeometryOf(const Light& light) {
    return std::visit(
        Overloaded{[](const PointLight&) { return EmitterGeometry{}; },
                   [](const DirectionalLight&) { return EmitterGeometry{}; },
                   [](const SpotLight&) { return EmitterGeometry{}; },
                   [](const StripLight& strip) { return stripTube(strip); },
                   [](const QuadLight& quad) { return quadFace(quad); },
                   [](const DiscLight& disc) { return discFace(disc); },
                   [](const SphereLight& sphere) { return sphereBall(sphere); },
                   [](const MeshLight&) { return EmitterGeometry{}; },
                   [](const EnvironmentLight&) { return EmitterGeometry{}; }},
        light);
}

// Per material, whether it cuts out; empty when none does (the usual scene: then no
// mesh is looked at).
std::vector<uint8_t> cutoutMaterials(const Scene& scene) {
    std::vector<uint8_t> cuts(scene.materials.size(), 0);
    bool any = false;
    for (size_t m = 0; m < scene.materials.size(); ++m)
        any |= (cuts[m] = cutsOut(scene.materials[m], scene) ? 1 : 0) != 0;
    if (!any) cuts.clear();
    return cuts;
}

// Whether any of the mesh's triangles has a material that cuts out.
bool meshCutsOut(const std::vector<uint8_t>& cutoutMaterials,
                 const ShadingMesh& shading) {
    if (cutoutMaterials.empty()) return false;
    for (const TriangleRecord& record : shading.records) {
        if (record.materialId < cutoutMaterials.size() &&
            cutoutMaterials[record.materialId])
            return true;
    }
    return false;
}

}  // namespace

EmbreeScene::EmbreeScene(const Scene& scene)
    : EmbreeScene(scene, BvhOptions{scene.settings.bvh, BuildQuality::Medium}) {}

EmbreeScene::EmbreeScene(const Scene& scene, const BvhOptions& options)
    : impl_(std::make_unique<Impl>()) {
    std::string& firstError = impl_->firstError;
    impl_->isa = activeIsa();  // throws for a bad ILLUM_ISA, before any work
    impl_->device = rtcNewDevice(embreeDeviceConfig(impl_->isa).c_str());
    if (!impl_->device) throw Error("Embree: cannot create a device");
    rtcSetDeviceErrorFunction(impl_->device, recordError, &firstError);
    rtcSetDeviceMemoryMonitorFunction(impl_->device, countBytes, impl_.get());

    using Clock = std::chrono::steady_clock;
    auto start = Clock::now();
    uint32_t firstTriangleId = 0;
    for (const TriangleMesh& mesh : scene.meshes) {
        impl_->shadingMeshes.push_back(makeShadingMesh(
            mesh, mortonOrder(mesh), firstTriangleId,
            thinSheetTriangles(mesh, scene.materials, scene.materialTextures)));
        if (std::any_of(
                mesh.materialIds.begin(), mesh.materialIds.end(), [&](uint32_t id) {
                    return id < scene.materials.size() && scene.materials[id].textured();
                }))
            setTriangleUvs(impl_->shadingMeshes.back());
        firstTriangleId += uint32_t(mesh.triangleCount());
    }
    impl_->scene = rtcNewScene(impl_->device);
    rtcSetSceneBuildQuality(impl_->scene, embreeQuality(options.quality));
    if (options.layout == BvhLayout::Compact) {
        rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_COMPACT);
    }
    std::vector<uint8_t> cuts = cutoutMaterials(scene);
    uint32_t firstEdge = 0;
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
        const ShadingMesh& shading = impl_->shadingMeshes[i];
        const CutoutMesh* cutout = nullptr;
        if (meshCutsOut(cuts, shading)) {
            impl_->cutoutMeshes.push_back(std::make_unique<CutoutMesh>(
                CutoutMesh{&scene, &shading, &impl_->edges, firstEdge}));
            cutout = impl_->cutoutMeshes.back().get();
        }
        attachMesh(impl_->device, impl_->scene, scene.meshes[i], shading, cutout);
        firstEdge += uint32_t(shading.records.size());
    }
    if (!impl_->cutoutMeshes.empty() &&
        !rtcGetDeviceProperty(impl_->device,
                              RTC_DEVICE_PROPERTY_FILTER_FUNCTION_SUPPORTED))
        throw Error("Embree: this build has no filter functions, which cut-outs need");
    if (!scene.spheres.empty()) {
        impl_->sphereGeometryId =
            attachSpheres(impl_->device, impl_->scene, scene.spheres);
    }
    // Lights' visible geometry in a scene of their own, with the ids after the surfaces':
    // only rays that see (camera, mirror, glass) trace it, so no shadow ray meets it.
    std::vector<const Light*> emitters = visibleLightsOf(scene.lights);
    if (!emitters.empty()) {
        impl_->emitters = rtcNewScene(impl_->device);
        rtcSetSceneBuildQuality(impl_->emitters, embreeQuality(options.quality));
        impl_->firstEmitterGeometryId =
            uint32_t(scene.meshes.size()) + (scene.spheres.empty() ? 0u : 1u);
        for (size_t k = 0; k < emitters.size(); ++k) {
            uint32_t id = impl_->firstEmitterGeometryId + uint32_t(k);
            impl_->emitterGeometry.push_back(emitterGeometryOf(*emitters[k]));
            const EmitterGeometry& emitter = impl_->emitterGeometry.back();
            switch (emitter.shape) {
                case EmitterGeometry::Shape::Tube:
                    attachStripTube(impl_->device, impl_->emitters, emitter, id);
                    break;
                case EmitterGeometry::Shape::Face:
                    attachFace(impl_->device, impl_->emitters, emitter, id);
                    break;
                case EmitterGeometry::Shape::Ball:
                    attachBall(impl_->device, impl_->emitters, emitter, id);
                    break;
            }
        }
    }
    impl_->edges.reserve(firstTriangleId);  // every mesh's triangles
    for (const ShadingMesh& mesh : impl_->shadingMeshes) {
        impl_->firstEdges.push_back(uint32_t(impl_->edges.size()));
        appendTriangleEdges(mesh, impl_->edges);
    }
    impl_->hitGeometry = HitGeometry{uint32_t(impl_->shadingMeshes.size()),
                                     impl_->edges.data(),
                                     impl_->firstEdges.data(),
                                     scene.spheres.data(),
                                     impl_->sphereGeometryId,
                                     impl_->emitterGeometry.data(),
                                     impl_->firstEmitterGeometryId};
    auto attached = Clock::now();
    rtcCommitScene(impl_->scene);
    if (impl_->emitters) rtcCommitScene(impl_->emitters);
    impl_->prepareSeconds = std::chrono::duration<double>(attached - start).count();
    impl_->buildSeconds = std::chrono::duration<double>(Clock::now() - attached).count();
    checkDevice(impl_->device, firstError, "building the scene");
#if defined(__GLIBC__)
    // The build's temporaries (about 50 bytes per triangle) are freed by now, but glibc
    // keeps freed heap pages resident; handing them back keeps them out of the render's
    // peak (docs/performance.md, Memory). It takes well under a millisecond.
    malloc_trim(0);
#endif
}

EmbreeScene::~EmbreeScene() = default;

Isa EmbreeScene::isa() const { return impl_->isa; }
double EmbreeScene::buildSeconds() const { return impl_->buildSeconds; }
double EmbreeScene::prepareSeconds() const { return impl_->prepareSeconds; }
size_t EmbreeScene::peakEmbreeBytes() const {
    return size_t(impl_->peakEmbreeBytes.load());
}
size_t EmbreeScene::embreeBytes() const { return size_t(impl_->embreeBytes.load()); }
size_t EmbreeScene::recordBytes() const {
    size_t bytes = impl_->edges.capacity() * sizeof(TriangleEdges);
    for (const ShadingMesh& mesh : impl_->shadingMeshes) {
        bytes += mesh.records.capacity() * sizeof(TriangleRecord);
    }
    return bytes;
}
const std::vector<ShadingMesh>& EmbreeScene::shadingMeshes() const {
    return impl_->shadingMeshes;
}
uint32_t EmbreeScene::sphereGeometryId() const { return impl_->sphereGeometryId; }
uint32_t EmbreeScene::firstEmitterGeometryId() const {
    return impl_->firstEmitterGeometryId;
}

}  // namespace illum
