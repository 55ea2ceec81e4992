#pragma once
// Private to raycast/*.cpp: the one seam between Ray / SurfaceHit and Embree's structs.
// A ray or a packet is filled here, traced here, and its hit turned into a SurfaceHit
// here; no other file writes an RTCRay's fields or reads an RTCHit's.

#include <embree3/rtcore.h>

#include <limits>
#include <optional>

#include "engine/math/ray.h"
#include "engine/raycast/surface.h"

namespace illum {

// `ray` as Embree's, tnear 0 (spawnRay has moved the origin off the surface), no hit.
inline RTCRayHit embreeRayHit(const Ray& ray) {
    RTCRayHit rayHit{};
    rayHit.ray.org_x = ray.origin.x;
    rayHit.ray.org_y = ray.origin.y;
    rayHit.ray.org_z = ray.origin.z;
    rayHit.ray.dir_x = ray.direction.x;
    rayHit.ray.dir_y = ray.direction.y;
    rayHit.ray.dir_z = ray.direction.z;
    rayHit.ray.tnear = 0.0f;
    rayHit.ray.tfar = ray.tMax;
    rayHit.ray.mask = ~0u;
    rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    return rayHit;
}

inline SurfaceHit surfaceHit(const RTCRayHit& rayHit) {
    return SurfaceHit{
        rayHit.hit.geomID, rayHit.hit.primID,
        rayHit.hit.u,      rayHit.hit.v,
        rayHit.ray.tfar,   Vec3(rayHit.hit.Ng_x, rayHit.hit.Ng_y, rayHit.hit.Ng_z)};
}

// The closest hit along `ray`, if any (one ray at a time: secondary rays).
inline std::optional<SurfaceHit> closestHit(RTCScene scene, const Ray& ray) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rayHit = embreeRayHit(ray);
    rtcIntersect1(scene, &context, &rayHit);
    if (rayHit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    return surfaceHit(rayHit);
}

// What camera, mirror and glass rays see: the surfaces, then strip lights' tubes (null
// without strips), kept apart so that shadow rays, which trace `surfaces` only, never
// meet a tube. Their geometry ids do not overlap (EmbreeScene).
struct SeenScenes {
    RTCScene surfaces;
    RTCScene tubes;
};

inline std::optional<SurfaceHit> closestHit(const SeenScenes& scenes, const Ray& ray) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rayHit = embreeRayHit(ray);
    rtcIntersect1(scenes.surfaces, &context, &rayHit);
    if (scenes.tubes) rtcIntersect1(scenes.tubes, &context, &rayHit);  // only nearer
    if (rayHit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    return surfaceHit(rayHit);
}

// Whether anything lies along `ray` before its tMax (a shadow ray; any hit, not the
// closest).
inline bool occluded(RTCScene scene, const Ray& ray) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay embreeRay = embreeRayHit(ray).ray;
    rtcOccluded1(scene, &context, &embreeRay);
    return embreeRay.tfar < 0.0f;  // Embree sets -inf on a hit
}

// Lane `lane` of a shadow packet: the ray from `origin` along `direction` to `tMax`
// (tnear 0: spawnRay has moved the origin off the surface). Plain stores, so that a loop
// over the lanes vectorizes.
inline void setShadowLane(RTCRay16& packet, int lane, const Vec3& origin,
                          const Vec3& direction, float tMax) {
    packet.org_x[lane] = origin.x;
    packet.org_y[lane] = origin.y;
    packet.org_z[lane] = origin.z;
    packet.dir_x[lane] = direction.x;
    packet.dir_y[lane] = direction.y;
    packet.dir_z[lane] = direction.z;
    packet.tnear[lane] = 0.0f;
    packet.tfar[lane] = tMax;
    packet.time[lane] = 0.0f;
    packet.mask[lane] = ~0u;
    packet.id[lane] = 0;
    packet.flags[lane] = 0;
}

// For packets of coherent rays: primary rays through neighbouring pixels, or their
// shadow rays towards one light.
inline RTCIntersectContext coherentContext() {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    return context;
}

// Embree traces a 16-ray packet natively only with its AVX-512 kernels. On a device
// fixed to avx2 or sse4.2 (core/isa.h) rtcIntersect16 and rtcOccluded16 hand it to its
// ray-stream code, which ignores `valid` and takes a lane as active where tnear <= tfar
// (rtcIntersectNp(3)): it would trace the invalid lanes too (pixels outside the image,
// points that cast no shadow ray) and write their hits. So invalid lanes get
// tnear > tfar, on every device alike; no one reads an invalid lane's ray or hit.
inline void deactivateInvalidLanes(const int* __restrict valid, float* __restrict tnear,
                                   float* __restrict tfar) {
    constexpr float kInfinity = std::numeric_limits<float>::infinity();
    for (int i = 0; i < 16; ++i) {
        tnear[i] = valid[i] ? tnear[i] : kInfinity;
        tfar[i] = valid[i] ? tfar[i] : -kInfinity;
    }
}

// Traces a shadow packet; afterwards occludedLane(packet, lane) says which lanes hit.
inline void occludedPacket(RTCScene scene, const int* valid, RTCRay16& packet) {
    RTCIntersectContext context = coherentContext();
    deactivateInvalidLanes(valid, packet.tnear, packet.tfar);
    rtcOccluded16(valid, scene, &context, &packet);
}

inline bool occludedLane(const RTCRay16& packet, int lane) {
    return packet.tfar[lane] < 0.0f;
}

// A packet of primary rays through neighbouring pixels: the surfaces, then any tube
// nearer than their hits.
inline void intersectPacket(const SeenScenes& scenes, const int* valid,
                            RTCRayHit16& packet) {
    RTCIntersectContext context = coherentContext();
    deactivateInvalidLanes(valid, packet.ray.tnear, packet.ray.tfar);
    rtcIntersect16(valid, scenes.surfaces, &context, &packet);
    if (scenes.tubes) rtcIntersect16(valid, scenes.tubes, &context, &packet);
}

inline SurfaceHit surfaceHit(const RTCRayHit16& packet, int lane) {
    return SurfaceHit{
        packet.hit.geomID[lane],
        packet.hit.primID[lane],
        packet.hit.u[lane],
        packet.hit.v[lane],
        packet.ray.tfar[lane],
        Vec3(packet.hit.Ng_x[lane], packet.hit.Ng_y[lane], packet.hit.Ng_z[lane])};
}

inline Ray packetLaneRay(const RTCRayHit16& packet, int lane) {
    return Ray{
        Vec3(packet.ray.org_x[lane], packet.ray.org_y[lane], packet.ray.org_z[lane]),
        Vec3(packet.ray.dir_x[lane], packet.ray.dir_y[lane], packet.ray.dir_z[lane])};
}

// Lane `lane` of a shadow packet as a Ray, with its tfar.
inline Ray shadowLaneRay(const RTCRay16& packet, int lane) {
    Ray ray{Vec3(packet.org_x[lane], packet.org_y[lane], packet.org_z[lane]),
            Vec3(packet.dir_x[lane], packet.dir_y[lane], packet.dir_z[lane])};
    ray.tMax = packet.tfar[lane];
    return ray;
}

}  // namespace illum
