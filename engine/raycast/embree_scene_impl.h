#pragma once
// Private to raycast/*.cpp: the Embree handles behind EmbreeScene.

#include <embree3/rtcore.h>

#include <string>

#include "engine/math/ray.h"
#include "engine/raycast/embree_scene.h"

namespace illum {

struct EmbreeScene::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    uint32_t sphereGeometryId = RTC_INVALID_GEOMETRY_ID;
    double buildSeconds = 0.0;
    std::string firstError;  // written by Embree's error callback

    ~Impl() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
};

// Fills lane `lane` of a 16-wide packet with `ray`, hit preset to none.
inline void setPacketLane(RTCRayHit16& packet, int lane, const Ray& ray) {
    packet.ray.org_x[lane] = ray.origin.x;
    packet.ray.org_y[lane] = ray.origin.y;
    packet.ray.org_z[lane] = ray.origin.z;
    packet.ray.dir_x[lane] = ray.direction.x;
    packet.ray.dir_y[lane] = ray.direction.y;
    packet.ray.dir_z[lane] = ray.direction.z;
    packet.ray.tnear[lane] = ray.tMin;
    packet.ray.tfar[lane] = ray.tMax;
    packet.ray.time[lane] = 0.0f;
    packet.ray.mask[lane] = ~0u;
    packet.ray.id[lane] = unsigned(lane);
    packet.ray.flags[lane] = 0;
    packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
}

}  // namespace illum
