#include "engine/raycast/detail/shadows.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <type_traits>

#include "engine/core/vectorize.h"
#include "engine/math/robust.h"
#include "engine/raycast/detail/trace.h"
#include "engine/shading/lights.h"

namespace illum {

namespace {

// Crossings a shadow ray follows through transparent occluders before it gives up and
// keeps what it has: a bound on the work, not on the picture of any real scene.
constexpr int kMaxShadowCrossings = 64;

const Material& materialAt(const ShadowContext& context, const SurfaceHit& hit) {
    const Scene& scene = *context.scene;
    if (hit.geometryId == context.sphereGeometryId)
        return scene.materials[scene.spheres[hit.primitiveId].materialId];
    return scene
        .materials[context.meshes[hit.geometryId].records[hit.primitiveId].materialId];
}

// The ray from `origin` (already off the surface) towards the light: to its position,
// or without end.
Ray towards(const Vec3& origin, const Vec3& toLight, const std::optional<Vec3>& target) {
    Ray ray{origin, toLight};
    if (target) ray.tMax = glm::length(*target - origin);
    return ray;
}

// The shadow ray from `point` towards a light sample (lights.h), if it casts one: none
// where the sample is attenuated to 0 or behind N.
std::optional<Ray> shadowRay(const IncidentLight& incident, const Vec3& point,
                             const Vec3& geometricNormal, const Vec3& normal,
                             const Vec3& previousOrigin) {
    const LightSample& sample = incident.sample;
    Vec3 toLight(sample.toLightX, sample.toLightY, sample.toLightZ);
    if (!(sample.attenuation > 0.0f) || !(glm::dot(normal, toLight) > 0.0f))
        return std::nullopt;
    Ray spawned = spawnRay(point, geometricNormal, toLight, previousOrigin);
    return towards(spawned.origin, toLight, incident.end);
}

// L and f_rad f_ang for every lane of a packet at once: lights.h's sample in a loop the
// compiler vectorizes, as the lane core's.
struct LaneSamples {
    alignas(64) float toLightX[kShadingLanes], toLightY[kShadingLanes],
        toLightZ[kShadingLanes], attenuation[kShadingLanes];
};

template <bool Attenuated, typename Source>
ILLUM_VECTOR_BODY void sampleLanes(const Source& sourceIn,
                                   const ShadingLanes& __restrict lanes,
                                   LaneSamples& __restrict out) {
    const Source source = sourceIn;
    for (int i = 0; i < kShadingLanes; ++i) {
        LightSample s = sampleLight<Attenuated>(source, lanes.positionX[i],
                                                lanes.positionY[i], lanes.positionZ[i]);
        out.toLightX[i] = s.toLightX;
        out.toLightY[i] = s.toLightY;
        out.toLightZ[i] = s.toLightZ;
        out.attenuation[i] = s.attenuation;
    }
}

// Where shadow rays end: without end (a directional light), at one point (a point or
// spot light's position) or at each lane's own (its sample of a light with a shape). A
// type, not a select, so that the loop below vectorizes.
struct NoTarget {};
struct OneTarget {
    Vec3 position;
    Vec3 at(int) const { return position; }
};
struct LaneTargets {
    alignas(64) float x[kShadingLanes], y[kShadingLanes], z[kShadingLanes];
    Vec3 at(int lane) const { return Vec3(x[lane], y[lane], z[lane]); }
};

// Each lane's shadow ray towards one light, in one loop the compiler vectorizes: where
// the lane is active, lit (f > 0) and the light is in front of N, spawnRay's ray along
// L, ending at the target or without end, and valid[lane] -1; elsewhere valid[lane] 0.
// The same numbers as spawnRay() and towards() per lane.
template <typename Target>
ILLUM_VECTOR_BODY void setShadowRays(const PrimaryPacket& __restrict packet,
                                     const ShadingLanes& __restrict lanes,
                                     const LaneSamples& __restrict samples,
                                     const int* __restrict active, const Target& target,
                                     ShadowPacket& __restrict rays,
                                     int* __restrict valid) {
    const HitLanes& hits = packet.hits;
    for (int i = 0; i < kShadingLanes; ++i) {
        Vec3 toLight(samples.toLightX[i], samples.toLightY[i], samples.toLightZ[i]);
        Vec3 normal(lanes.normalX[i], lanes.normalY[i], lanes.normalZ[i]);
        bool cast = (active[i] != 0) & (samples.attenuation[i] > 0.0f) &
                    (glm::dot(normal, toLight) > 0.0f);
        Vec3 point(lanes.positionX[i], lanes.positionY[i], lanes.positionZ[i]);
        Vec3 toViewer(lanes.toViewerX[i], lanes.toViewerY[i], lanes.toViewerZ[i]);
        Vec3 geometric =
            normalizeOr(Vec3(hits.geometricNormalX[i], hits.geometricNormalY[i],
                             hits.geometricNormalZ[i]),
                        toViewer);
        Vec3 eye(packet.rays.originX[i], packet.rays.originY[i], packet.rays.originZ[i]);
        Vec3 origin = spawnRay(point, geometric, toLight, eye).origin;
        float tMax = std::numeric_limits<float>::infinity();
        if constexpr (!std::is_same_v<Target, NoTarget>)
            tMax = glm::length(target.at(i) - origin);
        setShadowLane(rays, i, origin, toLight, tMax);
        valid[i] = cast ? -1 : 0;
    }
}

// K_t where a shadow ray crosses `material`: its constant, or where a texture gives K_t
// (MaterialTextures::transmits: a K_t map, glTF BLEND's alpha) its value at the
// crossing, read with no footprint (the finest level, as cut-outs are).
float transparencyAt(const ShadowContext& context, const SurfaceHit& hit, const Ray& ray,
                     const Material& material) {
    const Scene& scene = *context.scene;
    if (!context.textures || !material.textured() ||
        !scene.materialTextures[material.textures].transmits())
        return material.transparency;
    SurfaceUv uv;
    if (hit.geometryId == context.sphereGeometryId) {
        const AnalyticSphere& sphere = scene.spheres[hit.primitiveId];
        Vec3 normal = normalizeOr(ray.at(hit.t) - sphere.center, -ray.direction);
        uv = sphereSurfaceUv(normal, sphere.orientation, sphere.radius);
    } else {
        const ShadingMesh& shading = context.meshes[hit.geometryId];
        uv = triangleUv(*shading.mesh, shading.records[hit.primitiveId].vertices, hit.u,
                        hit.v);
    }
    return texturedTransparency(material, scene.materialTextures[material.textures],
                                *context.textures, uv);
}

// What of the light gets through along `ray`: K_t Tf at each transparent crossing, 0 at
// an opaque one.
Color transmittance(const ShadowContext& context, Ray ray,
                    const std::optional<Vec3>& target) {
    Color weight(1.0f);
    for (int crossing = 0; crossing < kMaxShadowCrossings; ++crossing) {
        std::optional<SurfaceHit> hit = closestHit(
            SeenScenes{context.rtcScene, nullptr, context.geometry, context.textures},
            ray);
        if (!hit) return weight;
        const Material& material = materialAt(context, *hit);
        float kt = transparencyAt(context, *hit, ray, material);
        if (!(kt > 0.0f)) return Color(0.0f);
        weight *= kt * material.transmissionFilter;
        Vec3 at = ray.at(hit->t);
        Vec3 geometric = normalizeOr(hit->geometricNormal, -ray.direction);
        ray = towards(spawnRay(at, geometric, ray.direction, ray.origin).origin,
                      ray.direction, target);
    }
    return weight;
}

Color visibilityAlong(const ShadowContext& context, const Ray& ray,
                      const std::optional<Vec3>& target) {
    if (context.transparentOccluders) return transmittance(context, ray, target);
    return occluded(context.rtcScene, context.textures, ray) ? Color(0.0f) : Color(1.0f);
}

}  // namespace

ShadowContext::ShadowContext(const Scene& scene, std::span<const Light> lights,
                             RTCScene rtcScene, const ShadingMesh* meshes,
                             uint32_t sphereGeometryId)
    : scene(&scene),
      lights(lights),
      rtcScene(rtcScene),
      meshes(meshes),
      sphereGeometryId(sphereGeometryId) {
    for (const Light& light : lights) {
        casting.push_back(castsShadows(light, scene.settings.shadows) ? 1 : 0);
        any = any || casting.back();
    }
    transparentOccluders = std::any_of(
        scene.materials.begin(), scene.materials.end(),
        [&](const Material& m) { return mayTransmit(m, scene.materialTextures); });
}

void lightVisibility(const ShadowContext& context, const Vec3& point,
                     const Vec3& geometricNormal, const Vec3& normal,
                     const Vec3& previousOrigin, std::vector<Color>& out,
                     PathCounters& counters) {
    out.clear();
    for (size_t i = 0; i < context.lights.size(); ++i) {
        const Light& light = context.lights[i];
        int count = lightSampleCount(light, point);
        if (!context.casting[i]) {
            out.insert(out.end(), size_t(count), Color(1.0f));
            continue;
        }
        forEachSample(light, count, point, [&](int, const IncidentLight& incident) {
            std::optional<Ray> ray =
                shadowRay(incident, point, geometricNormal, normal, previousOrigin);
            out.push_back(ray ? visibilityAlong(context, *ray, incident.end)
                              : Color(1.0f));
            if (ray) ++counters.shadowRays;
        });
    }
}

namespace {

// Traces the valid lanes of `rays` into `seen`: one rtcOccluded16, or with transparent
// occluders each lane's ray followed through them (to target.at(lane), if any).
template <typename Target>
void traceShadowLanes(const ShadowContext& context, ShadowPacket& rays, int* valid,
                      const Target& target, ColorLanes& seen,
                      PathCounters* laneCounters) {
    bool anyRay = false;
    for (int lane = 0; lane < kShadingLanes; ++lane) {
        if (!valid[lane]) continue;
        if (!context.transparentOccluders) {
            anyRay = true;
            continue;
        }
        // Through transparent occluders, one crossing at a time.
        std::optional<Vec3> end;
        if constexpr (!std::is_same_v<Target, NoTarget>) end = target.at(lane);
        Color weight = transmittance(context, shadowLaneRay(rays, lane), end);
        seen.r[lane] = weight.r;
        seen.g[lane] = weight.g;
        seen.b[lane] = weight.b;
        ++laneCounters[lane].shadowRays;
        valid[lane] = 0;
    }
    if (!anyRay) return;
    occludedPacket(context.rtcScene, context.textures, valid, rays);
    for (int lane = 0; lane < kShadingLanes; ++lane) {
        if (!valid[lane]) continue;
        ++laneCounters[lane].shadowRays;
        float through = occludedLane(rays, lane) ? 0.0f : 1.0f;
        seen.r[lane] = seen.g[lane] = seen.b[lane] = through;
    }
}

void fillOnes(ColorLanes& seen) {
    std::fill(seen.r, seen.r + kShadingLanes, 1.0f);
    std::fill(seen.g, seen.g + kShadingLanes, 1.0f);
    std::fill(seen.b, seen.b + kShadingLanes, 1.0f);
}

}  // namespace

namespace {

// A one-sample light's shadow rays for every lane: its L and f by the vectorized
// sampleLanes, one rtcOccluded16.
template <bool Attenuated, typename Source>
void oneSampleVisibility(const ShadowContext& context, const Source& source,
                         const PrimaryPacket& packet, const ShadingLanes& lanes,
                         const int* active, ColorLanes& seen,
                         PathCounters* laneCounters) {
    ShadowPacket shadows;
    alignas(64) int valid[kShadingLanes];
    LaneSamples samples;
    vectorized<&sampleLanes<Attenuated, Source>>(source, lanes, samples);
    if (std::optional<Vec3> end = shadowEnd(source)) {
        OneTarget at{*end};
        vectorized<&setShadowRays<OneTarget>>(packet, lanes, samples, active, at, shadows,
                                              valid);
        traceShadowLanes(context, shadows, valid, at, seen, laneCounters);
    } else {
        vectorized<&setShadowRays<NoTarget>>(packet, lanes, samples, active, NoTarget{},
                                             shadows, valid);
        traceShadowLanes(context, shadows, valid, NoTarget{}, seen, laneCounters);
    }
}

// A light with a shape's sample k for every lane that takes one (counts), each lane's
// ray to its own sample: one rtcOccluded16. `from`: each lane's atPoint.
template <typename Source, typename AtPoint>
void sampleVisibility(const ShadowContext& context, const Source& source,
                      const AtPoint (&from)[kShadingLanes], int k,
                      const int (&counts)[kShadingLanes], const PrimaryPacket& packet,
                      const ShadingLanes& lanes, const int* active, ColorLanes& seen,
                      PathCounters* laneCounters) {
    LaneTargets targets;
    LaneSamples samples;
    alignas(64) int sampled[kShadingLanes];
    for (int i = 0; i < kShadingLanes; ++i) {
        Vec3 point(lanes.positionX[i], lanes.positionY[i], lanes.positionZ[i]);
        sampled[i] = active[i] != 0 && k < counts[i];
        IncidentLight incident{{0.0f, 1.0f, 0.0f, 0.0f}, Color(0.0f), std::nullopt};
        if (sampled[i]) incident = incidentLight<true>(source, from[i], k, counts[i]);
        Vec3 at = incident.end.value_or(point + Vec3(0.0f, 1.0f, 0.0f));
        targets.x[i] = at.x;
        targets.y[i] = at.y;
        targets.z[i] = at.z;
        samples.toLightX[i] = incident.sample.toLightX;
        samples.toLightY[i] = incident.sample.toLightY;
        samples.toLightZ[i] = incident.sample.toLightZ;
        samples.attenuation[i] = incident.sample.attenuation;
    }
    ShadowPacket shadows;
    alignas(64) int valid[kShadingLanes];
    if constexpr (kEndlessSamples<Source>) {  // directions: rays without end
        vectorized<&setShadowRays<NoTarget>>(packet, lanes, samples, sampled, NoTarget{},
                                             shadows, valid);
        traceShadowLanes(context, shadows, valid, NoTarget{}, seen, laneCounters);
    } else {
        vectorized<&setShadowRays<LaneTargets>>(packet, lanes, samples, sampled, targets,
                                                shadows, valid);
        traceShadowLanes(context, shadows, valid, targets, seen, laneCounters);
    }
}

}  // namespace

void laneVisibility(const ShadowContext& context, const PrimaryPacket& packet,
                    const ShadingLanes& lanes, const int* active,
                    std::vector<ColorLanes>& out, PathCounters* laneCounters) {
    out.clear();
    for (size_t i = 0; i < context.lights.size(); ++i) {
        const Light& light = context.lights[i];
        int counts[kShadingLanes];
        int most = laneSampleCounts(light, lanes, counts);
        size_t block = out.size();
        out.resize(block + size_t(most));
        for (size_t k = 0; k < size_t(most); ++k) fillOnes(out[block + k]);
        if (!context.casting[i]) continue;
        forEachSource(light, [&](const auto& source, auto attenuated) {
            using Source = std::decay_t<decltype(source)>;
            if constexpr (Source::kOneSample) {
                oneSampleVisibility<decltype(attenuated)::value>(
                    context, source, packet, lanes, active, out[block], laneCounters);
            } else {
                decltype(atPoint(source, Vec3())) from[kShadingLanes];
                for (int lane = 0; lane < kShadingLanes; ++lane)
                    from[lane] =
                        atPoint(source, Vec3(lanes.positionX[lane], lanes.positionY[lane],
                                             lanes.positionZ[lane]));
                for (int k = 0; k < most; ++k) {
                    sampleVisibility(context, source, from, k, counts, packet, lanes,
                                     active, out[block + size_t(k)], laneCounters);
                }
            }
        });
    }
}

}  // namespace illum
