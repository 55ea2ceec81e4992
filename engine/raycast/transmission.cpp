#include "engine/raycast/transmission.h"

#include <algorithm>
#include <vector>

#include "engine/math/robust.h"
#include "engine/raycast/detail/embree_scene_impl.h"
#include "engine/raycast/detail/trace.h"
#include "engine/shading/fog.h"
#include "engine/shading/optics.h"

namespace illum {

void MediumStack::enter(uint32_t objectId, float index) {
    if (size_ == kCapacity) {  // keep the innermost
        std::copy(entries_ + 1, entries_ + kCapacity, entries_);
        --size_;
    }
    entries_[size_++] = Entry{objectId, index};
}

void MediumStack::leave(uint32_t objectId) {
    for (int i = size_ - 1; i >= 0; --i) {
        if (entries_[i].objectId == objectId) {
            std::copy(entries_ + i + 1, entries_ + size_, entries_ + i);
            --size_;
            return;
        }
    }
}

TransmissionContext makeTransmissionContext(const Scene& scene, const EmbreeScene& embree,
                                            const SurfaceContext& surface) {
    TransmissionContext context{&embree,
                                &surface,
                                scene.settings.transparency,
                                scene.settings.maxDepth,
                                scene.fog,
                                scene.background,
                                false,
                                MediumStack{}};
    context.transparency =
        std::any_of(scene.materials.begin(), scene.materials.end(),
                    [](const Material& m) { return m.transparency > 0.0f; });
    if (context.anyWork()) {
        context.eyeMedia = mediaAroundEye(context, scene.camera.eye);
    }
    return context;
}

Color missColor(const TransmissionContext& context, const MediumStack& media) {
    if (context.fog.enabled() && context.fog.background && media.inAir())
        return context.fog.color;
    return context.background;
}

namespace {

struct HitFacts {
    const Material* material;
    uint32_t objectId;  // meshes: geometry id; spheres: mesh count + sphere index
    bool thin;          // a transparent thin sheet: no medium
};

HitFacts hitFacts(const TransmissionContext& context, const SurfaceHit& hit) {
    const SurfaceContext& surface = *context.surface;
    const Scene& scene = *surface.scene;
    if (hit.geometryId == surface.sphereGeometryId) {
        const AnalyticSphere& sphere = scene.spheres[hit.primitiveId];
        return {&scene.materials[sphere.materialId],
                uint32_t(scene.meshes.size()) + hit.primitiveId,
                isThinSheet(sphere, scene.materials)};
    }
    const TriangleRecord& record =
        surface.meshes[hit.geometryId].records[hit.primitiveId];
    return {&scene.materials[record.materialId], hit.geometryId, record.thinSheet != 0};
}

// N on the incoming side, as the surface is shaded: the interpolated normal for Phong
// meshes and spheres, the face normal for flat and Gouraud meshes.
Vec3 refractionNormal(const SurfaceHit& hit, const Ray& ray,
                      const SurfaceContext& surface) {
    ShadingPoint point;
    if (shadingPointAtHit(hit, ray, surface, point)) return point.normal;
    return facingNormal(hit, ray);
}

template <uint32_t Features>
Color traceRay(const TransmissionContext& context, const Ray& ray,
               const MediumStack& media, int depth, PathCounters& counters) {
    std::optional<SurfaceHit> found = closestHit(context.embree->impl().scene, ray);
    if (!found) return missColor(context, media);
    const SurfaceHit& hit = *found;
    Color reflected = shadeSurface(hit, ray, *context.surface);
    return finishHit<Features>(context, ray, hit, reflected, media, depth, counters);
}

// The transmitted intensity I_trans at a transparent hit.
template <uint32_t Features>
Color transmitted(const TransmissionContext& context, const Ray& ray,
                  const SurfaceHit& hit, const HitFacts& facts, const MediumStack& media,
                  int depth, PathCounters& counters) {
    Vec3 geometric = normalizeOr(hit.geometricNormal, -ray.direction);
    bool entering = glm::dot(geometric, ray.direction) < 0.0f;
    MediumStack next = media;
    float nIncident = 1.0f, nRefracted = 1.0f;  // set below unless a thin sheet
    Vec3 direction = ray.direction;  // the basic model (§V.B-vi), and thin sheets
    if (facts.thin) {
        // Nothing entered or left; two parallel interfaces of no thickness bend nothing.
    } else if (entering) {
        nIncident = media.refractiveIndex();
        nRefracted = facts.material->refractiveIndex;
        next.enter(facts.objectId, nRefracted);
    } else {
        nIncident = facts.material->refractiveIndex;
        next.leave(facts.objectId);
        nRefracted = next.refractiveIndex();
    }
    if (!facts.thin && context.model == TransparencyModel::Refract) {
        Vec3 toIncident = -ray.direction;
        Vec3 normal = refractionNormal(hit, ray, *context.surface);
        if (std::optional<Vec3> refracted =
                refract(toIncident, normal, nIncident, nRefracted)) {
            direction = *refracted;
        } else {  // total internal reflection: back into the same medium
            direction = glm::normalize(mirrorDirection(toIncident, normal));
            next = media;
            ++counters.totalInternalReflections;
        }
    }
    ++counters.secondaryRays;
    return traceRay<Features>(context,
                              spawnRay(ray.at(hit.t), geometric, direction, ray.origin),
                              next, depth + 1, counters);
}

}  // namespace

MediumStack mediaAroundEye(const TransmissionContext& context, const Vec3& eye) {
    // An oblique direction, unlikely to graze an axis-aligned face.
    Ray ray{eye, glm::normalize(Vec3(0.5773f, 0.6213f, 0.5299f))};
    std::vector<uint32_t> seen, containing;  // objects met; those first met leaving
    std::vector<float> indices;
    for (int crossing = 0; crossing < 1024; ++crossing) {
        std::optional<SurfaceHit> found = closestHit(context.embree->impl().scene, ray);
        if (!found) break;
        const SurfaceHit& hit = *found;
        HitFacts facts = hitFacts(context, hit);
        Vec3 geometric = normalizeOr(hit.geometricNormal, -ray.direction);
        if (!facts.thin &&
            std::find(seen.begin(), seen.end(), facts.objectId) == seen.end()) {
            seen.push_back(facts.objectId);
            bool leaving = glm::dot(geometric, ray.direction) > 0.0f;
            if (leaving && facts.material->transparency > 0.0f) {
                containing.push_back(facts.objectId);
                indices.push_back(facts.material->refractiveIndex);
            }
        }
        ray = spawnRay(ray.at(hit.t), geometric, ray.direction, ray.origin);
    }
    MediumStack media;  // outermost first: the last left is the outermost
    for (size_t i = containing.size(); i-- > 0;) media.enter(containing[i], indices[i]);
    return media;
}

template <uint32_t Features>
Color finishHit(const TransmissionContext& context, const Ray& ray, const SurfaceHit& hit,
                const Color& reflected, const MediumStack& media, int depth,
                PathCounters& counters) {
    Color intensity = reflected;
    if (compiledWith(Features, kTransmission) && context.transparency) {
        HitFacts facts = hitFacts(context, hit);
        float kt = facts.material->transparency;  // K_t
        if (kt > 0.0f) {
            Color through;
            if (depth >= context.maxDepth) {  // the path ends: as if it left the scene
                ++counters.depthCutoffs;
                through = missColor(context, media);
            } else {
                through = transmitted<Features>(context, ray, hit, facts, media, depth,
                                                counters);
            }
            intensity = blendTransmitted(*facts.material, reflected, through);  // §V.B-vi
        }
    }
    if (compiledWith(Features, kFog) && context.fog.enabled() && media.inAir()) {
        // Lecture 07 §VI: I = f I_obj + (1 - f) I_atmo over this segment.
        intensity =
            applyFog(intensity, fogFactor(context.fog.density, hit.t), context.fog.color);
    }
    return intensity;
}

template Color finishHit<0>(const TransmissionContext&, const Ray&, const SurfaceHit&,
                            const Color&, const MediumStack&, int, PathCounters&);
template Color finishHit<kFog>(const TransmissionContext&, const Ray&, const SurfaceHit&,
                               const Color&, const MediumStack&, int, PathCounters&);
template Color finishHit<kTransmission>(const TransmissionContext&, const Ray&,
                                        const SurfaceHit&, const Color&,
                                        const MediumStack&, int, PathCounters&);
template Color finishHit<kTransmissionModelFeatures>(const TransmissionContext&,
                                                     const Ray&, const SurfaceHit&,
                                                     const Color&, const MediumStack&,
                                                     int, PathCounters&);

}  // namespace illum
