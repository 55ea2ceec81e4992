#pragma once
// Primary rays traced with no shading, for measuring what Embree alone costs on the
// same rays and tiles as renderRaycast (bench/ compares the two).

#include <cstdint>
#include <vector>

#include "engine/raycast/embree_scene.h"
#include "engine/scene/camera.h"
#include "engine/scene/light.h"

namespace illum {

enum class TraceMethod {
    Single,    // rtcIntersect1, one ray at a time
    Packet16,  // rtcIntersect16 over 4x4 pixel blocks
    Stream,    // rtcIntersect1M over each 16x16 tile, coherent
};

// Traces one ray through each pixel centre in 16x16 tiles under tbb::parallel_for and
// returns how many hit (so the work cannot be optimized away). Call inside the task
// arena whose thread count is to be measured.
uint64_t tracePrimaryRays(const EmbreeScene& scene, const Camera& camera,
                          TraceMethod method);

// The rays a shaded render with shadows traces, without the shading: primary packets as
// tracePrimaryRays, then from each hit one rtcOccluded16 packet per light towards it
// (lanes whose face looks away from the light cast none, as in the renderer). Returns
// the shadow rays traced; `hits` gets the primary hits.
uint64_t tracePrimaryAndShadowRays(const EmbreeScene& scene, const Camera& camera,
                                   const std::vector<Light>& lights, uint64_t& hits);

// Embree's default build of the scene's meshes, as its tutorials make it: a new device
// and scene with default flags and quality, the meshes' own arrays shared as buffers in
// their own order. Returns the seconds rtcCommitScene takes, for comparing with
// EmbreeScene::buildSeconds().
double embreeDefaultBuildSeconds(const Scene& scene);

}  // namespace illum
