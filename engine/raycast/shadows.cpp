#include "engine/raycast/detail/shadows.h"

#include <algorithm>
#include <limits>
#include <optional>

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

// The shadow ray from `point` to a light (its source, lights.h, and position), if it
// casts one: none where the light is attenuated to 0 or behind N.
template <bool Attenuated, typename Source>
std::optional<Ray> shadowRay(const Source& source, const std::optional<Vec3>& target,
                             const Vec3& point, const Vec3& geometricNormal,
                             const Vec3& normal, const Vec3& previousOrigin) {
    LightSample sample = sampleLight<Attenuated>(source, point.x, point.y, point.z);
    Vec3 toLight(sample.toLightX, sample.toLightY, sample.toLightZ);
    if (!(sample.attenuation > 0.0f) || !(glm::dot(normal, toLight) > 0.0f))
        return std::nullopt;
    Ray spawned = spawnRay(point, geometricNormal, toLight, previousOrigin);
    return towards(spawned.origin, toLight, target);
}

// L and f_rad f_ang for every lane of a packet at once: lights.h's sample in a loop the
// compiler vectorizes, as the lane core's.
struct LaneSamples {
    alignas(64) float toLightX[kShadingLanes], toLightY[kShadingLanes],
        toLightZ[kShadingLanes], attenuation[kShadingLanes];
};

template <bool Attenuated, typename Source>
ILLUM_VECTOR_CLONES void sampleLanes(const Source& sourceIn,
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

// Each lane's shadow ray towards one light, in one loop the compiler vectorizes: where
// the lane is active, lit (f > 0) and the light is in front of N, spawnRay's ray along
// L, ending at `target`, the light's position (`ToTarget`; a select would keep the loop
// from vectorizing) or without end, and valid[lane] -1; elsewhere valid[lane] 0. The
// same numbers as spawnRay() and towards() per lane.
template <bool ToTarget>
ILLUM_VECTOR_CLONES void setShadowRays(const RTCRayHit16& __restrict packet,
                                       const ShadingLanes& __restrict lanes,
                                       const LaneSamples& __restrict samples,
                                       const int* __restrict active, Vec3 target,
                                       RTCRay16& __restrict rays, int* __restrict valid) {
    for (int i = 0; i < kShadingLanes; ++i) {
        Vec3 toLight(samples.toLightX[i], samples.toLightY[i], samples.toLightZ[i]);
        Vec3 normal(lanes.normalX[i], lanes.normalY[i], lanes.normalZ[i]);
        bool cast = (active[i] != 0) & (samples.attenuation[i] > 0.0f) &
                    (glm::dot(normal, toLight) > 0.0f);
        Vec3 point(lanes.positionX[i], lanes.positionY[i], lanes.positionZ[i]);
        Vec3 toViewer(lanes.toViewerX[i], lanes.toViewerY[i], lanes.toViewerZ[i]);
        Vec3 geometric = normalizeOr(
            Vec3(packet.hit.Ng_x[i], packet.hit.Ng_y[i], packet.hit.Ng_z[i]), toViewer);
        Vec3 eye(packet.ray.org_x[i], packet.ray.org_y[i], packet.ray.org_z[i]);
        Vec3 origin = spawnRay(point, geometric, toLight, eye).origin;
        float tMax = std::numeric_limits<float>::infinity();
        if constexpr (ToTarget) tMax = glm::length(target - origin);
        setShadowLane(rays, i, origin, toLight, tMax);
        valid[i] = cast ? -1 : 0;
    }
}

// What of the light gets through along `ray`: K_t Tf at each transparent crossing, 0 at
// an opaque one.
Color transmittance(const ShadowContext& context, Ray ray,
                    const std::optional<Vec3>& target) {
    Color weight(1.0f);
    for (int crossing = 0; crossing < kMaxShadowCrossings; ++crossing) {
        std::optional<SurfaceHit> hit = closestHit(context.rtcScene, ray, kOccluderMask);
        if (!hit) return weight;
        const Material& material = materialAt(context, *hit);
        if (!(material.transparency > 0.0f)) return Color(0.0f);
        weight *= material.transparency * material.transmissionFilter;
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
    return occluded(context.rtcScene, ray) ? Color(0.0f) : Color(1.0f);
}

}  // namespace

ShadowContext::ShadowContext(const Scene& scene, RTCScene rtcScene,
                             const ShadingMesh* meshes, uint32_t sphereGeometryId)
    : scene(&scene),
      rtcScene(rtcScene),
      meshes(meshes),
      sphereGeometryId(sphereGeometryId) {
    for (const Light& light : scene.lights) {
        casting.push_back(castsShadows(light, scene.settings.shadows) ? 1 : 0);
        any = any || casting.back();
    }
    transparentOccluders =
        std::any_of(scene.materials.begin(), scene.materials.end(),
                    [](const Material& m) { return m.transparency > 0.0f; });
}

void lightVisibility(const ShadowContext& context, const Vec3& point,
                     const Vec3& geometricNormal, const Vec3& normal,
                     const Vec3& previousOrigin, std::span<Color> out,
                     PathCounters& counters) {
    const std::vector<Light>& lights = context.scene->lights;
    for (size_t i = 0; i < lights.size() && i < out.size(); ++i) {
        out[i] = Color(1.0f);
        if (!context.casting[i]) continue;
        std::optional<Vec3> target = lightPosition(lights[i]);
        std::optional<Ray> ray;
        forEachSource(lights[i], [&](const auto& source, auto attenuated) {
            ray = shadowRay<decltype(attenuated)::value>(
                source, target, point, geometricNormal, normal, previousOrigin);
        });
        if (!ray) continue;
        out[i] = visibilityAlong(context, *ray, target);
        ++counters.shadowRays;
    }
}

void laneVisibility(const ShadowContext& context, const RTCRayHit16& packet,
                    const ShadingLanes& lanes, const int* active,
                    std::span<ColorLanes> out, PathCounters* laneCounters) {
    const std::vector<Light>& lights = context.scene->lights;
    for (size_t i = 0; i < lights.size() && i < out.size(); ++i) {
        ColorLanes& seen = out[i];
        std::fill(seen.r, seen.r + kShadingLanes, 1.0f);
        std::fill(seen.g, seen.g + kShadingLanes, 1.0f);
        std::fill(seen.b, seen.b + kShadingLanes, 1.0f);
        if (!context.casting[i]) continue;
        std::optional<Vec3> target = lightPosition(lights[i]);
        alignas(64) RTCRay16 shadows;
        alignas(64) int valid[kShadingLanes];
        LaneSamples samples;
        forEachSource(lights[i], [&](const auto& source, auto attenuated) {
            sampleLanes<decltype(attenuated)::value>(source, lanes, samples);
        });
        if (target) {
            setShadowRays<true>(packet, lanes, samples, active, *target, shadows, valid);
        } else {
            setShadowRays<false>(packet, lanes, samples, active, Vec3(0.0f), shadows,
                                 valid);
        }
        bool anyRay = false;
        for (int lane = 0; lane < kShadingLanes; ++lane) {
            if (!valid[lane]) continue;
            if (!context.transparentOccluders) {
                anyRay = true;
                continue;
            }
            // Through transparent occluders, one crossing at a time.
            Color weight = transmittance(context, shadowLaneRay(shadows, lane), target);
            seen.r[lane] = weight.r;
            seen.g[lane] = weight.g;
            seen.b[lane] = weight.b;
            ++laneCounters[lane].shadowRays;
            valid[lane] = 0;
        }
        if (!anyRay) continue;
        occludedPacket(context.rtcScene, valid, shadows);
        for (int lane = 0; lane < kShadingLanes; ++lane) {
            if (!valid[lane]) continue;
            ++laneCounters[lane].shadowRays;
            float through = occludedLane(shadows, lane) ? 0.0f : 1.0f;
            seen.r[lane] = seen.g[lane] = seen.b[lane] = through;
        }
    }
}

}  // namespace illum
