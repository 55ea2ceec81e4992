#pragma once
// Private to raycast/*.cpp: illum's own 16-ray packets, structure of arrays, 64-byte
// aligned. trace.h traces them (intersectPacket, occludedPacket) through Embree's
// RTCRayHit16 / RTCRay16, which only it fills and reads; every other file fills and
// reads these. No Embree types.

#include <cstdint>

#include "engine/math/ray.h"
#include "engine/raycast/surface.h"

namespace illum {

constexpr int kPacketLanes = 16;

// The geometry id of no geometry: a lane's hit after a miss, and an id a scene without
// spheres or strips gives them (trace.h: Embree's RTC_INVALID_GEOMETRY_ID).
constexpr uint32_t kNoGeometry = 0xffffffffu;

// One ray per lane: from origin along the unit direction, as far as tMax (tMin 0: the
// origin is on the film or, through spawnRay, already off the surface).
struct alignas(64) RayLanes {
    float originX[kPacketLanes], originY[kPacketLanes], originZ[kPacketLanes];
    float directionX[kPacketLanes], directionY[kPacketLanes], directionZ[kPacketLanes];
    float tMax[kPacketLanes];
};

// What each lane's ray hit, as SurfaceHit: geometryId kNoGeometry where nothing (the
// other fields then undefined); u, v the barycentrics of vertices 1 and 2 (a tube's u
// along its chord); t along the ray; the face normal, unnormalized, either side.
struct alignas(64) HitLanes {
    uint32_t geometryId[kPacketLanes], primitiveId[kPacketLanes];
    float u[kPacketLanes], v[kPacketLanes], t[kPacketLanes];
    float geometricNormalX[kPacketLanes], geometricNormalY[kPacketLanes],
        geometricNormalZ[kPacketLanes];
};

// Primary rays through a 4x4 pixel block (setPrimaryRays) and, after intersectPacket,
// what they hit.
struct PrimaryPacket {
    RayLanes rays;
    HitLanes hits;
};

// Shadow rays; after occludedPacket, occluded[lane] is 1 where something lies along the
// lane's ray before its tMax, else 0.
struct ShadowPacket {
    RayLanes rays;
    alignas(64) int occluded[kPacketLanes];
};

// Lane `lane` of `rays`. Plain stores, so that a loop over the lanes vectorizes.
inline void setRayLane(RayLanes& rays, int lane, const Vec3& origin,
                       const Vec3& direction, float tMax) {
    rays.originX[lane] = origin.x;
    rays.originY[lane] = origin.y;
    rays.originZ[lane] = origin.z;
    rays.directionX[lane] = direction.x;
    rays.directionY[lane] = direction.y;
    rays.directionZ[lane] = direction.z;
    rays.tMax[lane] = tMax;
}

inline Ray rayLane(const RayLanes& rays, int lane) {
    Ray ray{Vec3(rays.originX[lane], rays.originY[lane], rays.originZ[lane]),
            Vec3(rays.directionX[lane], rays.directionY[lane], rays.directionZ[lane])};
    ray.tMax = rays.tMax[lane];
    return ray;
}

// A primary packet's lane `lane`: its ray (without end, as a primary ray has) and its
// hit, if any.
inline Ray packetLaneRay(const PrimaryPacket& packet, int lane) {
    return Ray{Vec3(packet.rays.originX[lane], packet.rays.originY[lane],
                    packet.rays.originZ[lane]),
               Vec3(packet.rays.directionX[lane], packet.rays.directionY[lane],
                    packet.rays.directionZ[lane])};
}

inline SurfaceHit surfaceHit(const HitLanes& hits, int lane) {
    return SurfaceHit{hits.geometryId[lane],
                      hits.primitiveId[lane],
                      hits.u[lane],
                      hits.v[lane],
                      hits.t[lane],
                      Vec3(hits.geometricNormalX[lane], hits.geometricNormalY[lane],
                           hits.geometricNormalZ[lane])};
}

inline void setHitLane(HitLanes& hits, int lane, const SurfaceHit& hit) {
    hits.geometryId[lane] = hit.geometryId;
    hits.primitiveId[lane] = hit.primitiveId;
    hits.u[lane] = hit.u;
    hits.v[lane] = hit.v;
    hits.t[lane] = hit.t;
    hits.geometricNormalX[lane] = hit.geometricNormal.x;
    hits.geometricNormalY[lane] = hit.geometricNormal.y;
    hits.geometricNormalZ[lane] = hit.geometricNormal.z;
}

// A shadow packet's lane `lane` as a Ray, with its tMax.
inline Ray shadowLaneRay(const ShadowPacket& packet, int lane) {
    return rayLane(packet.rays, lane);
}

inline void setShadowLane(ShadowPacket& packet, int lane, const Vec3& origin,
                          const Vec3& direction, float tMax) {
    setRayLane(packet.rays, lane, origin, direction, tMax);
}

inline bool occludedLane(const ShadowPacket& packet, int lane) {
    return packet.occluded[lane] != 0;
}

}  // namespace illum
