#pragma once
// Private to raycast/*.cpp: shadows, beyond the chapter (its §III leaves them out), off
// unless render.shadows or a light's castShadows asks for them. A shadow ray runs from
// the lit point towards the light (to its position, or without end for a directional
// light), starting off the surface through spawnRay. Opaque occluders block the light;
// transparent ones filter it by K_t Tf at each crossing, the ray going on straight (no
// refraction, so no caustics: the approximation POV-Ray makes too). A light behind the
// point's normal (N.L <= 0) or attenuated to 0 casts no ray: its term is 0 anyway. A
// light with a shape casts one ray per sample (lights.h's incidentLight), to the
// sample's point: soft shadows.

#include <embree3/rtcore.h>  // RTCScene

#include <cstdint>
#include <span>
#include <vector>

#include "engine/raycast/detail/packets.h"
#include "engine/raycast/surface.h"
#include "engine/shading/phong_lanes.h"

namespace illum {

struct HitGeometry;  // detail/trace.h

struct ShadowContext {
    // `lights`: the lighting environment's (SurfaceContext::lighting), in its order.
    ShadowContext(const Scene& scene, std::span<const Light> lights, RTCScene rtcScene,
                  const ShadingMesh* meshes, uint32_t sphereGeometryId);

    const Scene* scene;
    std::span<const Light> lights;
    RTCScene rtcScene;
    const ShadingMesh* meshes;
    uint32_t sphereGeometryId;
    const HitGeometry* geometry = nullptr;    // what crossings are recomputed from
    const TextureLookup* textures = nullptr;  // cut-outs, textured K_t (null: none)
    std::vector<uint8_t> casting;             // per light: castsShadows()
    bool any = false;                         // some light casts
    bool transparentOccluders = false;        // some material mayTransmit
};

// Per light sample, the RGB fraction of its light that reaches `point` (1: nothing in
// the way, or the light casts no shadow), into `out` (resized) in LightVisibility's
// order (phong.h). `normal`: N, unit, on the side being lit; `geometricNormal`: the
// face's, unit, either side; `previousOrigin`: where the ray that found the point
// started (spawnRay's epsilon). Counts its rays in `counters`.
void lightVisibility(const ShadowContext& context, const Vec3& point,
                     const Vec3& geometricNormal, const Vec3& normal,
                     const Vec3& previousOrigin, std::vector<Color>& out,
                     PathCounters& counters);

// The same for the active lanes of a primary packet's per-point hits, in
// LaneVisibility's order (phong_lanes.h): per one-sample light one rtcOccluded16, per
// sample index k of a light with a shape one, each lane's ray to its own k-th sample;
// or (with transparent occluders) each lane's ray followed through them.
void laneVisibility(const ShadowContext& context, const PrimaryPacket& packet,
                    const ShadingLanes& lanes, const int* active,
                    std::vector<ColorLanes>& out, PathCounters* laneCounters);

}  // namespace illum
