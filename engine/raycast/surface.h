#pragma once
// Turning a ray's hit into an intensity: the surface rendering methods of Lecture 07 §IX
// (shading/surface_methods.h) applied to a hit triangle with its barycentrics, or to an
// analytic sphere. No Embree types.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/core/overloaded.h"
#include "engine/math/ray.h"
#include "engine/raycast/triangle_records.h"
#include "engine/render/render.h"
#include "engine/scene/camera.h"
#include "engine/scene/environment_map.h"
#include "engine/scene/scene.h"
#include "engine/shading/phong.h"
#include "engine/shading/surface_methods.h"
#include "engine/texture/surface_terms.h"

namespace illum {

struct SurfaceHit {
    uint32_t geometryId;
    uint32_t primitiveId;
    float u, v;            // barycentrics of vertices 1 and 2 (Embree's convention)
    float t;               // distance along the unit-direction ray
    Vec3 geometricNormal;  // unnormalized, either side (Embree's Ng)
};

struct ShadowContext;  // raycast/detail/shadows.h

// Where a ray is on its path from the eye, for its texture footprint
// (texture/surface_terms.h): a primary ray gets its sample's ray differentials (its
// cell of the pixel, sampleFilm); a secondary ray (mirror, refraction, straight on) the
// cone rule at the whole path's length, `travelled` before its origin plus its own
// segment.
struct RayPath {
    bool secondary = false;
    float travelled = 0.0f;
};

// Everything per render that shading a hit reads.
struct SurfaceContext {
    const Scene* scene;
    const ShadingMesh* meshes;  // by geometry id, from EmbreeScene::shadingMeshes()
    uint32_t meshCount;         // geometry ids below it are meshes
    LightingEnvironment lighting;
    SkyView sky;  // what rays that meet nothing see, from lighting's lights
    ShadingMode shading;
    Vec3 eye;
    uint32_t sphereGeometryId;               // geometry id of Scene::spheres
    const ShadowContext* shadows = nullptr;  // none: every light fully visible
    // Floats per corner: cornerValueCount(shading, lighting.lightVectorCount()).
    size_t cornerValues = 0;
    // What camera rays see of light k of visibleLightsOf (a strip's tube, a quad's face)
    // is geometry firstEmitterGeometryId + k (EmbreeScene), emitters[k]; all ids from
    // here up are emitters, so 0xffffffff (none) matches no valid hit.
    uint32_t firstEmitterGeometryId = 0xffffffffu;
    std::vector<const Light*> emitters;
    // The textures' lookup, set only when some material is textured (rendersTextures):
    // null, every texture test fails at once and nothing else runs.
    const TextureLookup* textures = nullptr;
    // The camera's film vectors, for primary rays' differentials (primarySpread), and
    // the pixel's spread angle for secondary rays (secondarySpread).
    Vec3 filmForward{0.0f, 0.0f, -1.0f}, filmRight{0.0f}, filmDown{0.0f};
    float pixelAngle = 0.0f;

    bool isEmitter(uint32_t geometryId) const {
        return geometryId >= firstEmitterGeometryId;
    }
};

SurfaceContext makeSurfaceContext(const Scene& scene,
                                  const std::vector<ShadingMesh>& meshes,
                                  uint32_t sphereGeometryId,
                                  uint32_t firstEmitterGeometryId = 0xffffffffu);

// Sets the context's lookup (when the scene has a textured material) and the camera's
// film vectors its footprints need; makes the environment images' maps
// (texture/environment_bake.h) through `textures`, for the lights and the sky.
void setSurfaceTextures(SurfaceContext& context, const TextureLookup* textures,
                        const Camera& camera);

// The texture coordinates at a mesh or sphere hit and their footprint: the triangle's
// vertices' uvSets at the hit's barycentrics, or sphereUv; the change per pixel from the
// ray's footprint (RayPath) through the triangle's UV Jacobian.
SurfaceUv surfaceUvAt(const SurfaceHit& hit, const Ray& ray,
                      const SurfaceContext& context, RayPath path = {});

// What a light's visible geometry shows where `hit`, of a ray along `direction`, meets
// it, lit by nothing; fog, mirrors and glass treat it as any opaque surface. A strip's
// tube: emission in the strip's colour there, I(s) / (the largest component of I along
// the strip). A quad's, a disc's or a sphere's surface, on its emitting side: the
// radiance that matches its light, pi I (N_e . w)^(a_e - 1) (pi I for a Lambertian
// emitter, docs/area-lights.md), w towards the eye; black behind.
inline Color emitterEmission(const SurfaceContext& context, const SurfaceHit& hit,
                             const Vec3& direction) {
    const Light& light =
        *context.emitters[hit.geometryId - context.firstEmitterGeometryId];
    auto face = [&](const auto& emitter, const Vec3& emitterNormal, bool twoSided) {
        Vec3 normal = normalizeOr(emitterNormal, -direction);
        float cosine = -glm::dot(normal, direction);
        if (twoSided) cosine = std::fabs(cosine);
        if (!(cosine > 0.0f)) return Color(0.0f);
        constexpr float kPi = 3.14159265358979f;
        float shape = emitter.exponent == 1.0f
                          ? 1.0f
                          : std::pow(std::max(cosine, 1e-6f), emitter.exponent - 1.0f);
        return kPi * shape * emitter.intensity;
    };
    auto tube = [&](const StripLight& strip) {
        float peak = strip.path->peakIntensity();
        if (!(peak > 0.0f)) return Color(0.0f);
        return strip.path->intensityOnChord(hit.primitiveId,
                                            std::clamp(hit.u, 0.0f, 1.0f)) /
               peak;
    };
    return std::visit(  // one-sample and mesh lights are not in visibleLightsOf
        Overloaded{
            [](const PointLight&) { return Color(0.0f); },
            [](const DirectionalLight&) { return Color(0.0f); },
            [](const SpotLight&) { return Color(0.0f); },
            [&](const StripLight& strip) { return tube(strip); },
            [&](const QuadLight& quad) {
                return face(quad, glm::cross(quad.edge1, quad.edge2), quad.twoSided);
            },
            [&](const DiscLight& disc) { return face(disc, disc.normal, disc.twoSided); },
            [&](const SphereLight& sphere) {  // Ng: the outward radius
                return face(sphere, hit.geometricNormal, false);
            },
            [](const MeshLight&) { return Color(0.0f); },  // its object's emission
            [](const EnvironmentLight&) { return Color(0.0f); }},  // the background
        light);
}

// The face normal turned towards where the ray comes from.
inline Vec3 facingNormal(const SurfaceHit& hit, const Ray& ray) {
    Vec3 faceNormal = normalizeOr(hit.geometricNormal, -ray.direction);
    return glm::dot(faceNormal, ray.direction) > 0.0f ? -faceNormal : faceNormal;
}

// Hits shaded at the hit point itself (Phong meshes, analytic spheres): fills `point`
// and returns true. Flat, Gouraud and fast-Phong meshes return false: shadeSurface shades
// those. Inline: the caller's freshly written hit and ray then stay in registers.
inline bool shadingPointAtHit(const SurfaceHit& hit, const Ray& ray,
                              const SurfaceContext& context, ShadingPoint& point) {
    const Scene& scene = *context.scene;
    point.position = ray.at(hit.t);
    point.toViewer = -ray.direction;
    if (hit.geometryId == context.sphereGeometryId) {
        const AnalyticSphere& sphere = scene.spheres[hit.primitiveId];
        Vec3 normal = normalizeOr(point.position - sphere.center, -ray.direction);
        point.normal =
            glm::dot(normal, ray.direction) > 0.0f ? -normal : normal;  // inside
        point.material = &scene.materials[sphere.materialId];
        return true;
    }
    if (context.shading != ShadingMode::Phong) return false;
    const TriangleRecord& record =
        context.meshes[hit.geometryId].records[hit.primitiveId];
    Vec3 interpolated = (1.0f - hit.u - hit.v) * record.normals[0] +
                        hit.u * record.normals[1] + hit.v * record.normals[2];
    // The hit point itself, exact, for the interpolated position of §IX.C.
    point = phongPoint(interpolated, facingNormal(hit, ray), point.position,
                       point.toViewer, scene.materials[record.materialId]);
    return true;
}

// Meshes: flat shades the centroid with the face normal; Gouraud interpolates the
// intensities shaded at the three vertices; Phong shades the hit with the interpolated
// normal. Normals are turned to the side of the face that the ray arrives from.
// Analytic spheres are always shaded per hit with their exact normal. With shadows, each
// method tests the lights where it evaluates them: the centroid (flat), the vertices
// (Gouraud), the hit (fast Phong, Phong, spheres).
// Shadow rays it traces are counted in `counters`.
// Textured materials are shaded with their terms at the hit (flat: at the centroid;
// Gouraud: at the vertices), with the footprint of `path`.
Color shadeSurface(const SurfaceHit& hit, const Ray& ray, const SurfaceContext& context,
                   PathCounters& counters, RayPath path = {});

}  // namespace illum
