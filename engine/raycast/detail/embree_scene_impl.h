#pragma once
// Private to raycast/*.cpp: the Embree handles behind EmbreeScene.

#include <embree3/rtcore.h>

#include <atomic>
#include <string>
#include <vector>

#include "engine/math/ray.h"
#include "engine/raycast/detail/trace.h"
#include "engine/raycast/embree_scene.h"

namespace illum {

struct EmbreeScene::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;  // meshes and spheres: what every ray, shadows too, meets
    RTCScene tubes = nullptr;  // strip lights' tubes, if any: seen, never in a shadow
    uint32_t sphereGeometryId = RTC_INVALID_GEOMETRY_ID;
    uint32_t firstStripGeometryId = RTC_INVALID_GEOMETRY_ID;
    double buildSeconds = 0.0;
    double prepareSeconds = 0.0;
    std::vector<ShadingMesh> shadingMeshes;
    std::string firstError;  // written by Embree's error callback
    // Bytes Embree holds now and at most (its memory monitor callback, any thread).
    std::atomic<int64_t> embreeBytes{0}, peakEmbreeBytes{0};

    SeenScenes seen() const { return {scene, tubes}; }

    ~Impl() {
        if (tubes) rtcReleaseScene(tubes);
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
};

}  // namespace illum
