#include "engine/raycast/surface.h"

#include <cmath>
#include <vector>

#include "engine/raycast/detail/shadows.h"
#include "engine/render/sampling.h"
#include "engine/texture/environment_bake.h"

namespace illum {

namespace {

// The samples of the lights with a shape at `point`, into counters (illum info).
void countLightSamples(const LightingEnvironment& lighting, const Vec3& point,
                       PathCounters& counters) {
    for (const Light& light : lighting.lights)
        if (!hasOneSample(light))
            counters.lightSamples += uint32_t(lightSampleCount(light, point));
}

Vec3 vec3Of(const float* values) { return Vec3(values[0], values[1], values[2]); }

// A textured material's terms where the method evaluates them: flat at the centroid,
// Gouraud at each vertex, fast Phong at the hit; all with the hit's footprint.
// Returns the hit's coordinates.
SurfaceUv textureCorners(const ShadingMesh& shading, const SurfaceHit& hit,
                         const Ray& ray, const SurfaceContext& context, RayPath path,
                         TriangleCorners& triangle) {
    thread_local Material atPoint, atCorner[3];
    const Scene& scene = *context.scene;
    const TriangleRecord& record = shading.records[hit.primitiveId];
    SurfaceUv uv = surfaceUvAt(hit, ray, context, path);
    auto at = [&](float b1, float b2) {
        SurfaceUv there = triangleUv(*shading.mesh, record.vertices, b1, b2);
        std::copy(uv.perPixelX, uv.perPixelX + kMaxUvSets, there.perPixelX);
        std::copy(uv.perPixelY, uv.perPixelY + kMaxUvSets, there.perPixelY);
        return there;
    };
    const Material& material = *triangle.material;
    switch (context.shading) {
        case ShadingMode::Flat:
            triangle.material = &texturedMaterial(material, scene, context.textures,
                                                  at(1.0f / 3.0f, 1.0f / 3.0f), atPoint);
            break;
        case ShadingMode::Gouraud:
            for (int c = 0; c < 3; ++c) {
                triangle.cornerMaterial[c] = &texturedMaterial(
                    material, scene, context.textures,
                    at(c == 1 ? 1.0f : 0.0f, c == 2 ? 1.0f : 0.0f), atCorner[c]);
            }
            break;
        default:
            triangle.material =
                &texturedMaterial(material, scene, context.textures, uv, atPoint);
    }
    return uv;
}

// Flat, Gouraud and fast Phong (§IX): the method's corner values, weighted with the hit's
// barycentrics. Per thread, reused from hit to hit: no allocation per pixel.
Color shadeTriangleFromVertices(const ShadingMesh& shading, const SurfaceHit& hit,
                                const Ray& ray, const Vec3& faceNormal,
                                const SurfaceContext& context, PathCounters& counters,
                                RayPath path) {
    const TriangleMesh& mesh = *shading.mesh;
    const TriangleRecord& record = shading.records[hit.primitiveId];
    TriangleCorners triangle{
        {}, {}, faceNormal, &context.scene->materials[record.materialId]};
    for (int c = 0; c < 3; ++c) {
        triangle.position[c] = mesh.positions[record.vertices[c]];
        triangle.normal[c] = record.normals[c];
    }
    const Material& base = *triangle.material;
    bool textured = context.textures && base.textured();
    SurfaceUv uv;
    if (textured) uv = textureCorners(shading, hit, ray, context, path, triangle);
    size_t count = context.cornerValues;
    thread_local std::vector<float> corners, interpolated;
    corners.resize(3 * count);
    interpolated.resize(count);
    VisibilityAt visibility;  // flat and Gouraud: where they evaluate the lights
    if (context.shadows) {
        visibility = [&](const Vec3& point, const Vec3& normal, std::vector<Color>& out) {
            lightVisibility(*context.shadows, point, faceNormal, normal, ray.origin, out,
                            counters);
        };
    }
    Color flat = shadeCorners(context.shading, triangle, context.lighting, context.eye,
                              corners.data(), count, visibility);
    if (context.shading == ShadingMode::Flat) return flat;
    float weights[3] = {1.0f - hit.u - hit.v, hit.u, hit.v};
    interpolateCorners(corners.data(), count, weights, interpolated.data());
    if (textured && context.shading == ShadingMode::FastPhong) {  // a normal map's N
        Vec3 normal = mappedNormal(base, *context.scene, context.textures, uv,
                                   normalizeOr(vec3Of(interpolated.data()), faceNormal));
        std::copy(&normal.x, &normal.x + 3, interpolated.data());
    }
    Vec3 hitPoint = ray.at(hit.t);
    LightVisibility atHit;  // fast Phong evaluates the lights at the hit
    if (context.shadows && context.shading == ShadingMode::FastPhong) {
        thread_local std::vector<Color> seen;
        Vec3 normal = normalizeOr(vec3Of(interpolated.data()), faceNormal);
        lightVisibility(*context.shadows, hitPoint, faceNormal, normal, ray.origin, seen,
                        counters);
        atHit = seen;
    }
    return shadeInterpolated(context.shading, interpolated.data(), faceNormal,
                             PointOnSurface{hitPoint, -ray.direction}, *triangle.material,
                             context.lighting, atHit);
}

}  // namespace

SurfaceContext makeSurfaceContext(const Scene& scene,
                                  const std::vector<ShadingMesh>& meshes,
                                  uint32_t sphereGeometryId,
                                  uint32_t firstEmitterGeometryId) {
    SurfaceContext context{&scene,
                           meshes.data(),
                           uint32_t(meshes.size()),
                           lightingOf(scene),
                           SkyView{scene.background, {}},
                           scene.settings.shading,
                           scene.camera.eye,
                           sphereGeometryId};
    context.cornerValues =
        cornerValueCount(context.shading, context.lighting.lightVectorCount());
    context.firstEmitterGeometryId = firstEmitterGeometryId;
    context.emitters = visibleLightsOf(scene.lights);
    return context;
}

void setSurfaceTextures(SurfaceContext& context, const TextureLookup* textures,
                        const Camera& camera) {
    context.textures = rendersTextures(*context.scene, textures) ? textures : nullptr;
    if (needsEnvironmentMaps(*context.lighting.ordered)) {
        LightingEnvironment& lighting = context.lighting;
        lighting.ordered = std::make_shared<const std::vector<Light>>(
            withEnvironmentMaps(*lighting.ordered, textures));
        lighting.lights = *lighting.ordered;
    }
    context.sky = skyView(context.lighting.lights, context.scene->background);
    SampleGrid grid = samplesPerAxis(context.scene->settings.samplesPerPixel);
    SampleFilm film =
        sampleFilm(camera.filmRight(), camera.filmDown(), grid.columns, grid.rows);
    context.filmRight = film.right;
    context.filmDown = film.down;
    // The viewing axis, scaled so that filmOrigin . filmForward = 1 (camera.h: the
    // film's vectors have no component along it).
    Vec3 forward = normalizeOr(glm::cross(camera.filmDown(), camera.filmRight()),
                               Vec3(0.0f, 0.0f, -1.0f));
    float along = glm::dot(camera.filmOrigin(), forward);
    if (along < 0.0f) forward = -forward, along = -along;
    context.filmForward = along > 0.0f ? forward / along : forward;
    // The cone rule's angle per sample: the cell's, its side the pixel's / sqrt(spp).
    context.pixelAngle = along > 0.0f ? glm::length(camera.filmRight()) / along /
                                            std::sqrt(float(grid.samples()))
                                      : 0.0f;
}

SurfaceUv surfaceUvAt(const SurfaceHit& hit, const Ray& ray,
                      const SurfaceContext& context, RayPath path) {
    PixelSpread spread = path.secondary
                             ? secondarySpread(ray.direction, context.pixelAngle)
                             : primarySpread(ray.direction, context.filmForward,
                                             context.filmRight, context.filmDown);
    float distance = path.travelled + hit.t;
    auto offsets = [&](const Vec3& normal, Vec3& dPdx, Vec3& dPdy) {
        dPdx = footprintOffset(spread.x, ray.direction, distance, normal);
        dPdy = footprintOffset(spread.y, ray.direction, distance, normal);
    };
    Vec3 dPdx, dPdy;
    if (hit.geometryId == context.sphereGeometryId) {
        const AnalyticSphere& sphere = context.scene->spheres[hit.primitiveId];
        Vec3 normal = normalizeOr(ray.at(hit.t) - sphere.center, -ray.direction);
        offsets(normal, dPdx, dPdy);
        return sphereSurfaceUv(normal, sphere.orientation, sphere.radius, dPdx, dPdy);
    }
    const ShadingMesh& shading = context.meshes[hit.geometryId];
    offsets(normalizeOr(hit.geometricNormal, -ray.direction), dPdx, dPdy);
    return triangleUv(*shading.mesh, shading.records[hit.primitiveId].vertices, hit.u,
                      hit.v, dPdx, dPdy);
}

Color shadeSurface(const SurfaceHit& hit, const Ray& ray, const SurfaceContext& context,
                   PathCounters& counters, RayPath path) {
    if (context.isEmitter(hit.geometryId))
        return emitterEmission(context, hit, ray.direction);
    ShadingPoint point;
    if (shadingPointAtHit(hit, ray, context, point)) {
        if (context.textures && point.material->textured()) {
            thread_local Material textured;
            SurfaceUv uv = surfaceUvAt(hit, ray, context, path);
            const Material& material = *point.material;
            point.normal = mappedNormal(material, *context.scene, context.textures, uv,
                                        point.normal);
            point.material = &texturedMaterial(material, *context.scene, context.textures,
                                               uv, textured);
        }
        countLightSamples(context.lighting, point.position, counters);
        if (!context.shadows) return shade(point, context.lighting);
        thread_local std::vector<Color> seen;  // per light sample
        lightVisibility(*context.shadows, point.position, facingNormal(hit, ray),
                        point.normal, ray.origin, seen, counters);
        return shade(point, context.lighting, seen);
    }
    return shadeTriangleFromVertices(context.meshes[hit.geometryId], hit, ray,
                                     facingNormal(hit, ray), context, counters, path);
}

}  // namespace illum
