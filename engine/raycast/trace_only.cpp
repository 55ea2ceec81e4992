#include "engine/raycast/trace_only.h"

#include <tbb/combinable.h>

#include <vector>

#include "engine/raycast/embree_scene_impl.h"
#include "engine/raycast/packet_surface.h"
#include "engine/render/tiles.h"

namespace illum {

namespace {

RTCRay embreeRay(const Ray& ray) {
    RTCRay r{};
    r.org_x = ray.origin.x;
    r.org_y = ray.origin.y;
    r.org_z = ray.origin.z;
    r.dir_x = ray.direction.x;
    r.dir_y = ray.direction.y;
    r.dir_z = ray.direction.z;
    r.tnear = 0.0f;
    r.tfar = ray.tMax;
    r.mask = ~0u;
    return r;
}

uint64_t traceTileSingle(RTCScene scene, const Camera& camera, int x0, int y0, int x1, int y1) {
    uint64_t hits = 0;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            RTCRayHit rayHit{};
            rayHit.ray = embreeRay(camera.primaryRay(x + 0.5f, y + 0.5f));
            rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            rtcIntersect1(scene, &context, &rayHit);
            hits += rayHit.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        }
    }
    return hits;
}

uint64_t traceTilePackets(RTCScene scene, const Camera& camera, int x0, int y0, int x1,
                          int y1) {
    uint64_t hits = 0;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (int py = y0; py < y1; py += 4) {
        for (int px = x0; px < x1; px += 4) {
            alignas(64) RTCRayHit16 packet;
            alignas(64) int valid[16];
            setPrimaryRays(camera, px, py, x1, y1, 0, 1, packet, valid);  // as the renderer
            rtcIntersect16(valid, scene, &context, &packet);
            for (int lane = 0; lane < 16; ++lane) {
                hits += valid[lane] && packet.hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID;
            }
        }
    }
    return hits;
}

uint64_t traceTileStream(RTCScene scene, const Camera& camera, int x0, int y0, int x1,
                         int y1) {
    thread_local std::vector<RTCRayHit> rays;
    rays.clear();
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            RTCRayHit rayHit{};
            rayHit.ray = embreeRay(camera.primaryRay(x + 0.5f, y + 0.5f));
            rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            rays.push_back(rayHit);
        }
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect1M(scene, &context, rays.data(), unsigned(rays.size()), sizeof(RTCRayHit));
    uint64_t hits = 0;
    for (const RTCRayHit& rayHit : rays) hits += rayHit.hit.geomID != RTC_INVALID_GEOMETRY_ID;
    return hits;
}

}  // namespace

uint64_t tracePrimaryRays(const EmbreeScene& scene, const Camera& camera, TraceMethod method) {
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

}  // namespace illum
