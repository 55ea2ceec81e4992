#pragma once
// Private to raycast/*.cpp: shadows, beyond the chapter (its §III leaves them out), off
// unless render.shadows or a light's castShadows asks for them. A shadow ray runs from
// the lit point towards the light (to its position, or without end for a directional
// light), starting off the surface through spawnRay. Opaque occluders block the light;
// transparent ones filter it by K_t Tf at each crossing, the ray going on straight (no
// refraction, so no caustics: the approximation POV-Ray makes too). A light behind the
// point's normal (N.L <= 0) or attenuated to 0 casts no ray: its term is 0 anyway. A
// strip light casts one ray per sample, to the sample's point on its axis: soft shadows.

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
    ShadowContext(const Scene& scene, RTCScene rtcScene, const ShadingMesh* meshes,
                  uint32_t sphereGeometryId);

    const Scene* scene;
    RTCScene rtcScene;
    const ShadingMesh* meshes;
    uint32_t sphereGeometryId;
    const HitGeometry* geometry = nullptr;    // what crossings are recomputed from
    const TextureLookup* textures = nullptr;  // cut-outs, textured K_t (null: none)
    std::vector<uint8_t> casting;             // per light: castsShadows()
    std::vector<uint8_t> stripCasting;        // per strip light: castsShadows()
    bool any = false;                         // some light or strip casts
    bool anyStrip = false;                    // some strip casts
    bool transparentOccluders = false;        // some material mayTransmit
};

// Per light, the RGB fraction of its light that reaches `point` (1: nothing in the way,
// or the light casts no shadow) into out[i]. `normal`: N, unit, on the side being lit;
// `geometricNormal`: the face's, unit, either side; `previousOrigin`: where the ray
// that found the point started (spawnRay's epsilon). Counts its rays in `counters`.
void lightVisibility(const ShadowContext& context, const Vec3& point,
                     const Vec3& geometricNormal, const Vec3& normal,
                     const Vec3& previousOrigin, std::span<Color> out,
                     PathCounters& counters);

// The same for the active lanes of a primary packet's per-point hits: one rtcOccluded16
// per light, or (with transparent occluders) each lane's ray followed through them.
void laneVisibility(const ShadowContext& context, const PrimaryPacket& packet,
                    const ShadingLanes& lanes, const int* active,
                    std::span<ColorLanes> out, PathCounters* laneCounters);

// Per strip sample at `point` (StripVisibility's order), the fraction of it that
// reaches the point, into `out` (resized); 1 for strips that cast no shadow.
void stripVisibility(const ShadowContext& context, const Vec3& point,
                     const Vec3& geometricNormal, const Vec3& normal,
                     const Vec3& previousOrigin, std::vector<Color>& out,
                     PathCounters& counters);

// The same per lane (shadeLanes' strip layout, stripLaneSamples): one rtcOccluded16 per
// sample index k, each lane's ray to its own k-th sample.
void laneStripVisibility(const ShadowContext& context, const PrimaryPacket& packet,
                         const ShadingLanes& lanes, const int* active,
                         std::vector<ColorLanes>& out, PathCounters* laneCounters);

}  // namespace illum
