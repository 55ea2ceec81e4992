#pragma once
// Private to raycast/*.cpp: the Embree handles behind EmbreeScene.

#include <embree3/rtcore.h>

#include <string>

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

}  // namespace illum
