#pragma once
// Private to raycast/*.cpp: the Embree handles behind EmbreeScene.

#include <embree3/rtcore.h>

#include <limits>
#include <string>
#include <vector>

#include "engine/math/ray.h"
#include "engine/raycast/embree_scene.h"

namespace illum {

struct EmbreeScene::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    uint32_t sphereGeometryId = RTC_INVALID_GEOMETRY_ID;
    double buildSeconds = 0.0;
    double prepareSeconds = 0.0;
    std::vector<ShadingMesh> shadingMeshes;
    std::string firstError;  // written by Embree's error callback

    ~Impl() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
};

// Fills lane `lane` of a 16-wide packet with a ray for t in [0, inf), hit preset to
// none. Written component by component, straight into the packet's arrays: building a
// Ray and copying it costs a store-forwarding stall per lane.
inline void setPacketLane(RTCRayHit16& packet, int lane, const Vec3& origin,
                          const Vec3& direction) {
    packet.ray.org_x[lane] = origin.x;
    packet.ray.org_y[lane] = origin.y;
    packet.ray.org_z[lane] = origin.z;
    packet.ray.dir_x[lane] = direction.x;
    packet.ray.dir_y[lane] = direction.y;
    packet.ray.dir_z[lane] = direction.z;
    packet.ray.tnear[lane] = 0.0f;
    packet.ray.tfar[lane] = std::numeric_limits<float>::infinity();
    packet.ray.time[lane] = 0.0f;
    packet.ray.mask[lane] = ~0u;
    packet.ray.id[lane] = unsigned(lane);
    packet.ray.flags[lane] = 0;
    packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
}

inline Ray packetLaneRay(const RTCRayHit16& packet, int lane) {
    return Ray{Vec3(packet.ray.org_x[lane], packet.ray.org_y[lane], packet.ray.org_z[lane]),
               Vec3(packet.ray.dir_x[lane], packet.ray.dir_y[lane], packet.ray.dir_z[lane])};
}

}  // namespace illum
