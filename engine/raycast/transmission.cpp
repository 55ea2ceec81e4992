#include "engine/raycast/transmission.h"

#include <algorithm>
#include <vector>

#include "engine/core/compiled_features.h"
#include "engine/math/robust.h"
#include "engine/raycast/detail/embree_scene_impl.h"
#include "engine/raycast/detail/trace.h"
#include "engine/shading/fog.h"
#include "engine/shading/optics.h"

namespace illum {

MediumStack& MediumStack::operator=(const MediumStack& other) {
    std::copy(other.entries_, other.entries_ + other.size_, entries_);
    size_ = other.size_;
    extraordinary_ = other.extraordinary_;
    waveVector_ = other.waveVector_;
    return *this;
}

void MediumStack::enter(uint32_t objectId, float index,
                        const std::optional<UniaxialCrystal>& crystal) {
    if (size_ == kCapacity) {  // keep the innermost
        std::copy(entries_ + 1, entries_ + kCapacity, entries_);
        --size_;
    }
    entries_[size_++] =
        crystal ? Entry{objectId, index, crystal->nExtraordinary, crystal->opticAxis}
                : Entry{objectId, index, 0.0f, Vec3(0.0f)};
    extraordinary_ = false;
}

void MediumStack::leave(uint32_t objectId) {
    for (int i = size_ - 1; i >= 0; --i) {
        if (entries_[i].objectId == objectId) {
            std::copy(entries_ + i + 1, entries_ + size_, entries_ + i);
            --size_;
            extraordinary_ = false;
            return;
        }
    }
}

std::optional<UniaxialCrystal> MediumStack::crystal() const {
    if (!size_ || !(entries_[size_ - 1].nExtraordinary > 0.0f)) return std::nullopt;
    const Entry& top = entries_[size_ - 1];
    return UniaxialCrystal{top.opticAxis, top.index, top.nExtraordinary};
}

TransmissionContext makeTransmissionContext(const Scene& scene, const EmbreeScene& embree,
                                            const SurfaceContext& surface) {
    TransmissionContext context{
        &embree,   &surface,    scene.settings.transparency, scene.settings.maxDepth,
        scene.fog, &surface.sky};
    context.transparency = std::any_of(
        scene.materials.begin(), scene.materials.end(),
        [&](const Material& m) { return mayTransmit(m, scene.materialTextures); });
    context.mirrors =
        std::any_of(scene.materials.begin(), scene.materials.end(),
                    [](const Material& m) { return m.reflectance != Color(0.0f); });
    context.birefringence = std::any_of(
        scene.materials.begin(), scene.materials.end(),
        [](const Material& m) { return m.transparency > 0.0f && m.birefringent(); });
    context.fresnel = scene.settings.fresnel;
    context.adcBailout = scene.settings.adcBailout;
    if (context.anyWork()) {
        context.eyeMedia = mediaAroundEye(context, scene.camera.eye);
    }
    return context;
}

Color missColor(const TransmissionContext& context, const MediumStack& media,
                const Vec3& direction) {
    if (context.fog.enabled() && context.fog.background && media.inAir())
        return context.fog.color;
    return context.sky->varies() ? context.sky->seen(direction) : context.sky->background;
}

namespace {

struct HitFacts {
    const Material* material;
    uint32_t objectId;  // meshes: geometry id; spheres: mesh count + sphere index
    bool thin;          // a transparent thin sheet: no medium
    std::optional<UniaxialCrystal> crystal{};  // a birefringent material, as turned
};

std::optional<UniaxialCrystal> crystalOf(const Material& material,
                                         const Mat3& orientation) {
    if (!material.birefringent()) return std::nullopt;
    return UniaxialCrystal{sceneOpticAxis(material, orientation),
                           material.refractiveIndex, material.extraordinaryIndex};
}

// A strip light's tube: opaque, no mirror, no medium (it only emits: emitterEmission).
const Material kTubeSurface{.ambient = Color(0.0f), .diffuse = Color(0.0f)};

HitFacts hitFacts(const TransmissionContext& context, const SurfaceHit& hit) {
    const SurfaceContext& surface = *context.surface;
    const Scene& scene = *surface.scene;
    if (surface.isEmitter(hit.geometryId)) return {&kTubeSurface, hit.geometryId, true};
    if (hit.geometryId == surface.sphereGeometryId) {
        const AnalyticSphere& sphere = scene.spheres[hit.primitiveId];
        const Material& material = scene.materials[sphere.materialId];
        return {&material, uint32_t(scene.meshes.size()) + hit.primitiveId,
                isThinSheet(sphere, scene.materials),
                crystalOf(material, sphere.orientation)};
    }
    const ShadingMesh& mesh = surface.meshes[hit.geometryId];
    const TriangleRecord& record = mesh.records[hit.primitiveId];
    const Material& material = scene.materials[record.materialId];
    return {&material, hit.geometryId, record.thinSheet != 0,
            crystalOf(material, mesh.mesh->orientation)};
}

// N on the incoming side, as the surface is shaded: the interpolated normal for Phong
// meshes and spheres, the face normal for flat and Gouraud meshes.
Vec3 refractionNormal(const SurfaceHit& hit, const Ray& ray,
                      const SurfaceContext& surface) {
    ShadingPoint point;
    if (shadingPointAtHit(hit, ray, surface, point)) return point.normal;
    return facingNormal(hit, ray);
}

// Inlined, with transmitted(), into the K_t blend: called from two places, GCC kept them
// apart and a transparent scene ran 6-9% slower than without mirror code
// (bench/feature_cost.py).
[[gnu::always_inline]] inline Color traceRay(const TransmissionContext& context,
                                             const Ray& ray, const MediumStack& media,
                                             PathState path, PathCounters& counters) {
    std::optional<SurfaceHit> found =
        closestHit(context.embree->impl().seen(context.surface->textures), ray);
    if (!found) return missColor(context, media, ray.direction);
    const SurfaceHit& hit = *found;
    Color reflected = shadeSurface(hit, ray, *context.surface, counters, path.rayPath());
    return finishHit(context, ray, hit, reflected, media, path, counters);
}

// The interface a ray meets at a hit: the media on both sides and the normals.
struct Interface {
    Vec3 geometric;    // the face normal, unit, either side
    Vec3 normal;       // N on the incoming side, as shaded; unneeded: the face normal
    MediumStack next;  // the media past the surface, for a transmitted ray
    float nIncident = 1.0f, nRefracted = 1.0f;  // 1 and 1 for a thin sheet
};

// `shaded`: whether N is needed (refraction, mirror rays, Fresnel); else it is the face
// normal, and the shading point is not interpolated.
Interface interfaceAt(const TransmissionContext& context, const Ray& ray,
                      const SurfaceHit& hit, const HitFacts& facts,
                      const MediumStack& media, bool shaded) {
    Vec3 geometric = normalizeOr(hit.geometricNormal, -ray.direction);
    Interface side{geometric,
                   shaded ? refractionNormal(hit, ray, *context.surface) : geometric,
                   media};
    bool entering = glm::dot(side.geometric, ray.direction) < 0.0f;
    if (facts.thin) {
        // Nothing entered or left; two parallel interfaces of no thickness bend nothing.
    } else if (entering) {
        side.nIncident = media.refractiveIndex();
        side.nRefracted = facts.material->refractiveIndex;
        side.next.enter(facts.objectId, side.nRefracted, facts.crystal);
    } else {
        // An extraordinary wave leaves its crystal with its own index |k|.
        side.nIncident = media.extraordinary() && media.innermostIs(facts.objectId)
                             ? media.refractiveIndex()
                             : facts.material->refractiveIndex;
        side.next.leave(facts.objectId);
        side.nRefracted = side.next.refractiveIndex();
    }
    return side;
}

// The transmitted intensity I_trans at a transparent hit.
[[gnu::always_inline]] inline Color transmitted(const TransmissionContext& context,
                                                const Ray& ray, const SurfaceHit& hit,
                                                const HitFacts& facts,
                                                const Interface& side,
                                                const MediumStack& media, PathState path,
                                                PathCounters& counters) {
    MediumStack next = side.next;
    Vec3 direction = ray.direction;  // the basic model (§V.B-vi), and thin sheets
    if (!facts.thin && context.model == TransparencyModel::Refract) {
        Vec3 toIncident = -ray.direction;
        if (std::optional<Vec3> refracted =
                refract(toIncident, side.normal, side.nIncident, side.nRefracted)) {
            direction = *refracted;
        } else {  // total internal reflection: back into the same medium
            direction = glm::normalize(mirrorDirection(toIncident, side.normal));
            next = media;
            ++counters.totalInternalReflections;
        }
    }
    ++counters.secondaryRays;
    return traceRay(context,
                    spawnRay(ray.at(hit.t), side.geometric, direction, ray.origin), next,
                    path, counters);
}

// Where a ray goes on: a direction and the media it travels in.
struct Continuation {
    Vec3 direction;
    MediumStack media;
};

// A ray's reflection back into `media`, the medium it came through: R = 2 (N.L) N - L,
// or, for a crystal's extraordinary wave, the extraordinary wave that keeps the
// incident wave vector's part along the face (polarization is not followed: the
// ordinary wave the reflection also makes is left out).
Continuation reflectedWave(const Ray& ray, const Interface& side,
                           const MediumStack& media) {
    if (media.extraordinary()) {
        if (std::optional<UniaxialCrystal> crystal = media.crystal()) {
            if (std::optional<ExtraordinaryWave> wave =
                    extraordinaryWave(tangentialPart(media.waveVector(), side.normal),
                                      side.normal, *crystal)) {
                Continuation reflected{wave->direction, media};
                reflected.media.travelExtraordinary(wave->waveVector);
                return reflected;
            }
        }
    }
    return {glm::normalize(mirrorDirection(-ray.direction, side.normal)), media};
}

// What the mirror ray R = 2 (N.L) N - L sees (Lecture 07 §IV.C-iv, L = -direction),
// in the medium the ray came through. Where an interpolated normal would send R under
// the face, the face normal reflects it.
Color mirrored(const TransmissionContext& context, const Ray& ray, const SurfaceHit& hit,
               const Interface& side, const MediumStack& media, PathState path,
               PathCounters& counters) {
    ++counters.secondaryRays;
    ++counters.mirrorRays;
    if (media.extraordinary()) {  // inside a birefringent crystal
        Continuation reflected = reflectedWave(ray, side, media);
        return traceRay(
            context,
            spawnRay(ray.at(hit.t), side.geometric, reflected.direction, ray.origin),
            reflected.media, path, counters);
    }
    Vec3 toIncident = -ray.direction;
    Vec3 direction = glm::normalize(mirrorDirection(toIncident, side.normal));
    Vec3 facing =
        glm::dot(side.geometric, toIncident) < 0.0f ? -side.geometric : side.geometric;
    if (!(glm::dot(direction, facing) > 0.0f))
        direction = glm::normalize(mirrorDirection(toIncident, facing));
    return traceRay(context,
                    spawnRay(ray.at(hit.t), side.geometric, direction, ray.origin), media,
                    path, counters);
}

// Fresnel's split at the interface for `mode` (not Off), `cosine` = N.L.
FresnelSplit fresnelAt(FresnelMode mode, float cosine, const Interface& side) {
    return fresnelSplit(mode == FresnelMode::Exact, cosine, side.nIncident,
                        side.nRefracted);
}

float largest(const Color& c) { return std::max({c.r, c.g, c.b}); }

struct SecondaryRays;
Color throughCrystalFace(const SecondaryRays& rays, float factor);

// The rays a hit spawns, the transmitted and the mirror ray, each at most once, within
// the depth budget and render.adcBailout.
struct SecondaryRays {
    const TransmissionContext& context;
    const Ray& ray;
    const SurfaceHit& hit;
    const HitFacts& facts;
    const MediumStack& media;
    PathState path;
    PathCounters& counters;
    bool shadedNormal;  // see interfaceAt
    Interface side = interfaceAt(context, ray, hit, facts, media, shadedNormal);
    bool ends = path.depth >= context.maxDepth;  // as if the path left the scene

    // A ray whose weight in the pixel would fall below render.adcBailout is not traced
    // either (POV-Ray's adc_bailout); 0, the default, traces every one.
    bool cutOff(float factor) const {
        bool below = path.weight * factor < context.adcBailout;
        if (below && !ends) ++counters.bailouts;
        return ends || below;
    }

    // Whether the transmitted ray meets a birefringent crystal's face: it enters one
    // (or returns into one from an object inside it), or it is an extraordinary wave.
    bool atCrystalFace() const {
        return context.birefringence && !facts.thin &&
               context.model == TransparencyModel::Refract &&
               (media.extraordinary() || side.next.crystal());
    }

    // What a ray along `next` sees, `factor` its weight relative to this ray's.
    Color follow(const Continuation& next, float factor) const {
        if (cutOff(factor)) return missColor(context, media, next.direction);
        ++counters.secondaryRays;
        return traceRay(
            context, spawnRay(ray.at(hit.t), side.geometric, next.direction, ray.origin),
            next.media, path.next(factor, hit.t), counters);
    }

    // What the transmitted ray sees; `factor`: its weight relative to this ray's.
    Color throughSurface(float factor) const {
        if (atCrystalFace()) return throughCrystalFace(*this, factor);
        if (cutOff(factor)) return missColor(context, media, ray.direction);
        return transmitted(context, ray, hit, facts, side, media,
                           path.next(factor, hit.t), counters);
    }

    // What the mirror ray sees; `totallyReflected`: counted as total internal reflection.
    Color inMirror(float factor, bool totallyReflected) const {
        if (cutOff(factor)) return missColor(context, media, ray.direction);
        if (totallyReflected) ++counters.totalInternalReflections;
        return mirrored(context, ray, hit, side, media, path.next(factor, hit.t),
                        counters);
    }
};

// Beyond the chapter (§V.B-iv-a's aside): the transmitted ray at a birefringent
// crystal's face. Into the crystal it splits into the ordinary wave (Snell's law with
// n_o) and the extraordinary wave (extraordinaryWave), each with half the weight, as
// unpolarized light does; polarization is not followed past the split. An extraordinary
// wave leaving the crystal refracts by its wave vector, not its ray. A wave without a
// transmitted partner is totally reflected back.
[[gnu::noinline]] Color throughCrystalFace(const SecondaryRays& rays, float factor) {
    const Interface& side = rays.side;
    const MediumStack& media = rays.media;
    PathCounters& counters = rays.counters;
    // The incident wave vector k_i, |k_i| = n_i: along the ray unless extraordinary.
    Vec3 incident =
        media.extraordinary() ? media.waveVector() : side.nIncident * rays.ray.direction;
    Vec3 waveNormal = glm::normalize(incident);
    auto reflected = [&] {
        ++counters.totalInternalReflections;
        return reflectedWave(rays.ray, side, media);
    };
    auto ordinary = [&] {
        std::optional<Vec3> refracted =
            refract(-waveNormal, side.normal, side.nIncident, side.nRefracted);
        return refracted ? Continuation{*refracted, side.next} : reflected();
    };
    std::optional<UniaxialCrystal> ahead = side.next.crystal();
    if (!ahead) return rays.follow(ordinary(), factor);  // out into an isotropic medium
    auto extraordinary = [&] {
        std::optional<ExtraordinaryWave> wave = extraordinaryWave(
            tangentialPart(incident, side.normal), -side.normal, *ahead);
        if (!wave) return reflected();
        Continuation inside{wave->direction, side.next};
        inside.media.travelExtraordinary(wave->waveVector);
        return inside;
    };
    return 0.5f * (rays.follow(ordinary(), 0.5f * factor) +
                   rays.follow(extraordinary(), 0.5f * factor));
}

// Beyond the chapter: mirror reflection I += k_r I_mirror (with Fresnel, Schlick's curve
// from F0 = k_r), and a transparent surface's K_t split by Fresnel. Apart from the
// chapter's K_t blend and not inlined, so that a scene without mirrors or Fresnel runs
// the code a path compiled without them runs.
[[gnu::noinline]] Color withMirrorRay(const SecondaryRays& rays, const Material& material,
                                      float kt, bool mirror, FresnelMode fresnel,
                                      const Color& local) {
    const Ray& ray = rays.ray;
    const Interface& side = rays.side;
    float cosine = std::max(glm::dot(side.normal, -ray.direction), 0.0f);
    if (kt > 0.0f && fresnel != FresnelMode::Off) {
        // I = (1 - K_t) I_local + K_t [F I_mirror + (1 - F) Tf I_trans]; total internal
        // reflection is F = 1.
        FresnelSplit split = rays.facts.thin ? FresnelSplit{0.0f, double(cosine), false}
                                             : fresnelAt(fresnel, cosine, side);
        float f = split.reflectance;
        Color inner(0.0f);
        if (f > 0.0f) inner += f * rays.inMirror(kt * f, split.totalInternalReflection);
        if (f < 1.0f) {
            Color filter = (1.0f - f) * material.transmissionFilter;
            inner += filter * rays.throughSurface(kt * largest(filter));
        }
        return (1.0f - kt) * local + kt * inner;
    }
    Color intensity = local;
    if (kt > 0.0f) {
        intensity = blendTransmitted(
            material, local,
            rays.throughSurface(kt * largest(material.transmissionFilter)));
    }
    if (mirror) {
        Color weight = material.reflectance;
        if (fresnel != FresnelMode::Off) {
            weight = Color(schlick(weight.r, cosine), schlick(weight.g, cosine),
                           schlick(weight.b, cosine));
        }
        intensity += weight * rays.inMirror(largest(weight), false);
    }
    return intensity;
}

// The K_t blend and the mirror reflection at a hit (Lecture 07 §V.B-vi, and k_r and
// Fresnel beyond it): the surface's own shading `local` with what the transmitted and
// mirror rays see.
Color withSecondaryRays(const TransmissionContext& context, const Ray& ray,
                        const SurfaceHit& hit, const Color& local,
                        const MediumStack& media, PathState path,
                        PathCounters& counters) {
    HitFacts facts = hitFacts(context, hit);
    std::optional<Material> textured;  // K_t and the rest at the hit, where textured
    if (context.surface->textures && facts.material->textured()) {
        facts.material = &texturedMaterial(
            *facts.material, *context.surface->scene, context.surface->textures,
            surfaceUvAt(hit, ray, *context.surface, path.rayPath()), textured.emplace());
    }
    const Material& material = *facts.material;
    float kt = compiledWith(kTransmission) ? material.transparency : 0.0f;  // K_t
    bool mirror = compiledWith(kMirrorReflection) && material.reflectance != Color(0.0f);
    FresnelMode fresnel = compiledWith(kMirrorReflection)
                              ? context.fresnel.value_or(material.fresnel)
                              : FresnelMode::Off;
    if (!(kt > 0.0f || mirror)) return local;
    bool refracts = context.model == TransparencyModel::Refract && !facts.thin;
    bool shadedNormal = mirror || fresnel != FresnelMode::Off || (kt > 0.0f && refracts);
    SecondaryRays rays{context, ray, hit, facts, media, path, counters, shadedNormal};
    if (rays.ends) ++counters.depthCutoffs;
    if (mirror || fresnel != FresnelMode::Off)
        return withMirrorRay(rays, material, kt, mirror, fresnel, local);
    // The chapter's K_t blend (§V.B-vi).
    float factor = kt * largest(material.transmissionFilter);
    return blendTransmitted(material, local, rays.throughSurface(factor));
}

}  // namespace

MediumStack mediaAroundEye(const TransmissionContext& context, const Vec3& eye) {
    // An oblique direction, unlikely to graze an axis-aligned face.
    Ray ray{eye, glm::normalize(Vec3(0.5773f, 0.6213f, 0.5299f))};
    std::vector<uint32_t> seen, containing;  // objects met; those first met leaving
    std::vector<float> indices;
    for (int crossing = 0; crossing < 1024; ++crossing) {
        std::optional<SurfaceHit> found =
            closestHit(context.embree->impl().surfaces(context.surface->textures), ray);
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

Color finishHit(const TransmissionContext& context, const Ray& ray, const SurfaceHit& hit,
                const Color& reflected, const MediumStack& media, PathState path,
                PathCounters& counters) {
    Color intensity = reflected;
    if ((compiledWith(kTransmission) && context.transparency) ||
        (compiledWith(kMirrorReflection) && context.mirrors))
        intensity =
            withSecondaryRays(context, ray, hit, reflected, media, path, counters);
    if (compiledWith(kFog) && context.fog.enabled() && media.inAir()) {
        // Lecture 07 §VI: I = f I_obj + (1 - f) I_atmo over this segment.
        intensity =
            applyFog(intensity, fogFactor(context.fog.density, hit.t), context.fog.color);
    }
    return intensity;
}

}  // namespace illum
