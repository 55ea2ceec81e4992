#include "bench/trace_only.h"

#include <tbb/combinable.h>

#include <chrono>
#include <cstring>
#include <limits>
#include <optional>
#include <type_traits>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/vectorize.h"
#include "engine/math/robust.h"
#include "engine/raycast/detail/embree_scene_impl.h"
#include "engine/raycast/detail/packet_surface.h"
#include "engine/raycast/detail/trace.h"
#include "engine/render/tiles.h"
#include "engine/shading/lights.h"
#include "engine/shading/surface_methods.h"

namespace illum {

namespace {

// Single and Stream measure Embree itself, so they fill and read Embree's own structs
// here (as trace.h does, nowhere else in illum); Packet16 and the shadow rays go through
// trace.h's packets as the renderer does, their copies in and out included.
uint64_t traceTileSingle(RTCScene scene, const Camera& camera, int x0, int y0, int x1,
                         int y1) {
    uint64_t hits = 0;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            RTCRayHit rayHit = embreeRayHit(camera.primaryRay(x + 0.5f, y + 0.5f));
            rtcIntersect1(scene, &context, &rayHit);
            hits += rayHit.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        }
    }
    return hits;
}

uint64_t traceTilePackets(RTCScene scene, const Camera& camera, int x0, int y0, int x1,
                          int y1) {
    uint64_t hits = 0;
    for (int py = y0; py < y1; py += 4) {
        for (int px = x0; px < x1; px += 4) {
            PrimaryPacket packet;
            alignas(64) int valid[16];
            setPrimaryRays(camera, px, py, x1, y1, 0, SampleGrid{}, packet,
                           valid);  // as the renderer
            intersectPacket(SeenScenes{scene, nullptr}, valid, packet);
            for (int lane = 0; lane < 16; ++lane) {
                hits += valid[lane] && packet.hits.geometryId[lane] != kNoGeometry;
            }
        }
    }
    return hits;
}

// The shadow rays towards one light from a packet's hits, made as the renderer makes
// them (raycast/shadows.cpp) but from the face normal, without shading: one loop the
// compiler vectorizes.
template <bool Attenuated, bool ToTarget, typename Source>
ILLUM_VECTOR_BODY void setShadowRaysFromHits(const Source& sourceIn, Vec3 target,
                                             const PrimaryPacket& __restrict packet,
                                             const int* __restrict valid,
                                             ShadowPacket& __restrict rays,
                                             int* __restrict shadowValid) {
    const Source source = sourceIn;
    const RayLanes& primary = packet.rays;
    const HitLanes& hits = packet.hits;
    for (int lane = 0; lane < 16; ++lane) {
        Vec3 origin(primary.originX[lane], primary.originY[lane], primary.originZ[lane]);
        Vec3 direction(primary.directionX[lane], primary.directionY[lane],
                       primary.directionZ[lane]);
        Vec3 point = origin + hits.t[lane] * direction;
        Vec3 face =
            normalizeOr(Vec3(hits.geometricNormalX[lane], hits.geometricNormalY[lane],
                             hits.geometricNormalZ[lane]),
                        -direction);
        face *= glm::dot(face, direction) > 0.0f ? -1.0f : 1.0f;  // towards the eye
        LightSample sample = sampleLight<Attenuated>(source, point.x, point.y, point.z);
        Vec3 toLight(sample.toLightX, sample.toLightY, sample.toLightZ);
        bool cast = (valid[lane] != 0) & (hits.geometryId[lane] != kNoGeometry) &
                    (sample.attenuation > 0.0f) & (glm::dot(face, toLight) > 0.0f);
        Vec3 start = spawnRay(point, face, toLight, origin).origin;
        float tMax = std::numeric_limits<float>::infinity();
        if constexpr (ToTarget) tMax = glm::length(target - start);
        setShadowLane(rays, lane, start, toLight, tMax);
        shadowValid[lane] = cast ? -1 : 0;
    }
}

// Primary packets, then a shadow packet per light; returns the shadow rays.
uint64_t traceTileShadows(RTCScene scene, const Camera& camera,
                          const std::vector<Light>& lights, int x0, int y0, int x1,
                          int y1, uint64_t& hits) {
    uint64_t shadowRays = 0;
    for (int py = y0; py < y1; py += 4) {
        for (int px = x0; px < x1; px += 4) {
            PrimaryPacket packet;
            alignas(64) int valid[16];
            setPrimaryRays(camera, px, py, x1, y1, 0, SampleGrid{}, packet, valid);
            intersectPacket(SeenScenes{scene, nullptr}, valid, packet);
            for (const Light& light : lights) {
                ShadowPacket shadows;
                alignas(64) int shadowValid[16] = {};
                forEachSource(light, [&](const auto& source, auto attenuated) {
                    constexpr bool kAttenuated = decltype(attenuated)::value;
                    using Source = std::decay_t<decltype(source)>;
                    // One ray per lane: the benchmarks' lights have one sample.
                    if constexpr (Source::kOneSample) {
                        if (std::optional<Vec3> target = shadowEnd(source)) {
                            vectorized<&setShadowRaysFromHits<kAttenuated, true, Source>>(
                                source, *target, packet, valid, shadows, shadowValid);
                        } else {
                            vectorized<
                                &setShadowRaysFromHits<kAttenuated, false, Source>>(
                                source, Vec3(0.0f), packet, valid, shadows, shadowValid);
                        }
                    }
                });
                for (int lane = 0; lane < 16; ++lane)
                    shadowRays += shadowValid[lane] != 0;
                occludedPacket(scene, nullptr, shadowValid, shadows);
            }
            for (int lane = 0; lane < 16; ++lane)
                hits += valid[lane] && packet.hits.geometryId[lane] != kNoGeometry;
        }
    }
    return shadowRays;
}

uint64_t traceTileStream(RTCScene scene, const Camera& camera, int x0, int y0, int x1,
                         int y1) {
    thread_local std::vector<RTCRayHit> rays;
    rays.clear();
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            RTCRayHit rayHit = embreeRayHit(camera.primaryRay(x + 0.5f, y + 0.5f));
            rays.push_back(rayHit);
        }
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect1M(scene, &context, rays.data(), unsigned(rays.size()),
                   sizeof(RTCRayHit));
    uint64_t hits = 0;
    for (const RTCRayHit& rayHit : rays)
        hits += rayHit.hit.geomID != RTC_INVALID_GEOMETRY_ID;
    return hits;
}

}  // namespace

uint64_t tracePrimaryRays(const EmbreeScene& scene, const Camera& camera,
                          TraceMethod method) {
    RTCScene rtcScene = scene.impl().scene;
    int width = camera.width(), height = camera.height();
    tbb::combinable<uint64_t> hits([] { return uint64_t(0); });
    forEachTileInParallel(width, height, [&](const Tile& t) {
        hits.local() += method == TraceMethod::Single
                            ? traceTileSingle(rtcScene, camera, t.x0, t.y0, t.x1, t.y1)
                        : method == TraceMethod::Packet16
                            ? traceTilePackets(rtcScene, camera, t.x0, t.y0, t.x1, t.y1)
                            : traceTileStream(rtcScene, camera, t.x0, t.y0, t.x1, t.y1);
    });
    return hits.combine(std::plus<>());
}

uint64_t tracePrimaryAndShadowRays(const EmbreeScene& scene, const Camera& camera,
                                   const std::vector<Light>& lights, uint64_t& hits) {
    RTCScene rtcScene = scene.impl().scene;
    tbb::combinable<uint64_t> primaryHits([] { return uint64_t(0); });
    tbb::combinable<uint64_t> shadowRays([] { return uint64_t(0); });
    forEachTileInParallel(camera.width(), camera.height(), [&](const Tile& t) {
        shadowRays.local() += traceTileShadows(rtcScene, camera, lights, t.x0, t.y0, t.x1,
                                               t.y1, primaryHits.local());
    });
    hits = primaryHits.combine(std::plus<>());
    return shadowRays.combine(std::plus<>());
}

double embreeDefaultBuildSeconds(const Scene& scene) {
    RTCDevice device = rtcNewDevice(embreeDeviceConfig(activeIsa()).c_str());
    if (!device) throw Error("Embree: cannot create a device");
    RTCScene rtcScene = rtcNewScene(device);
    // Embree reads vertex buffers with 16-byte loads: the last vertex needs padding.
    std::vector<std::vector<float>> paddedVertices;
    for (const TriangleMesh& mesh : scene.meshes) {
        std::vector<float>& vertices =
            paddedVertices.emplace_back(3 * mesh.positions.size() + 1);
        std::memcpy(vertices.data(), mesh.positions.data(),
                    mesh.positions.size() * sizeof(Vec3));
        RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                   vertices.data(), 0, sizeof(Vec3),
                                   mesh.positions.size());
        rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                   mesh.triangles.data(), 0, sizeof(glm::uvec3),
                                   mesh.triangles.size());
        rtcCommitGeometry(geometry);
        rtcAttachGeometry(rtcScene, geometry);
        rtcReleaseGeometry(geometry);
    }
    auto start = std::chrono::steady_clock::now();
    rtcCommitScene(rtcScene);
    double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    bool failed = rtcGetDeviceError(device) != RTC_ERROR_NONE;
    rtcReleaseScene(rtcScene);
    rtcReleaseDevice(device);
    if (failed) throw Error("Embree: the default build failed");
    return seconds;
}

}  // namespace illum
