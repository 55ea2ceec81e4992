#include "engine/raycast/surface.h"

#include <cmath>
#include <vector>

#include "engine/raycast/detail/shadows.h"

namespace illum {

namespace {

Vec3 vec3Of(const float* values) { return Vec3(values[0], values[1], values[2]); }

// Flat, Gouraud and fast Phong (§IX): the method's corner values, weighted with the hit's
// barycentrics. Per thread, reused from hit to hit: no allocation per pixel.
Color shadeTriangleFromVertices(const ShadingMesh& shading, const SurfaceHit& hit,
                                const Ray& ray, const Vec3& faceNormal,
                                const SurfaceContext& context, PathCounters& counters) {
    const TriangleMesh& mesh = *shading.mesh;
    const TriangleRecord& record = shading.records[hit.primitiveId];
    TriangleCorners triangle{
        {}, {}, faceNormal, &context.scene->materials[record.materialId]};
    for (int c = 0; c < 3; ++c) {
        triangle.position[c] = mesh.positions[record.vertices[c]];
        triangle.normal[c] = record.normals[c];
    }
    size_t count = cornerValueCount(context.shading, context.lighting.lights.size());
    thread_local std::vector<float> corners, interpolated;
    corners.resize(3 * count);
    interpolated.resize(count);
    VisibilityAt visibility;  // flat and Gouraud: where they evaluate the lights
    if (context.shadows) {
        visibility = [&](const Vec3& point, const Vec3& normal, std::span<Color> lights,
                         std::vector<Color>& strips) {
            lightVisibility(*context.shadows, point, faceNormal, normal, ray.origin,
                            lights, counters);
            strips.clear();
            if (context.shadows->anyStrip) {
                stripVisibility(*context.shadows, point, faceNormal, normal, ray.origin,
                                strips, counters);
            }
        };
    }
    Color flat = shadeCorners(context.shading, triangle, context.lighting, context.eye,
                              corners.data(), 0, visibility);
    if (context.shading == ShadingMode::Flat) return flat;
    float weights[3] = {1.0f - hit.u - hit.v, hit.u, hit.v};
    interpolateCorners(corners.data(), count, weights, interpolated.data());
    LightVisibility atHit;  // fast Phong evaluates the lights at the hit
    if (context.shadows && context.shading == ShadingMode::FastPhong) {
        thread_local std::vector<Color> seen;
        seen.resize(context.lighting.lights.size());
        Vec3 normal = normalizeOr(vec3Of(interpolated.data()), faceNormal);
        lightVisibility(*context.shadows, ray.at(hit.t), faceNormal, normal, ray.origin,
                        seen, counters);
        atHit = seen;
    }
    Color shaded = shadeInterpolated(context.shading, interpolated.data(), faceNormal,
                                     *triangle.material, context.lighting, atHit);
    if (context.shading == ShadingMode::FastPhong && !context.lighting.strips.empty()) {
        // Strips have no vertex vectors to interpolate: their samples at the hit itself.
        ShadingPoint point{ray.at(hit.t),
                           normalizeOr(vec3Of(interpolated.data()), faceNormal),
                           -ray.direction, triangle.material};
        thread_local std::vector<Color> stripSeen;
        StripVisibility seen;
        if (context.shadows && context.shadows->anyStrip) {
            stripVisibility(*context.shadows, point.position, faceNormal, point.normal,
                            ray.origin, stripSeen, counters);
            seen = stripSeen;
        }
        addStripTerms(point, context.lighting, seen, shaded);
    }
    return shaded;
}

}  // namespace

SurfaceContext makeSurfaceContext(const Scene& scene,
                                  const std::vector<ShadingMesh>& meshes,
                                  uint32_t sphereGeometryId,
                                  uint32_t firstStripGeometryId) {
    SurfaceContext context{&scene,
                           meshes.data(),
                           uint32_t(meshes.size()),
                           lightingOf(scene),
                           scene.settings.shading,
                           scene.camera.eye,
                           sphereGeometryId};
    context.firstStripGeometryId = firstStripGeometryId;
    return context;
}

Color shadeSurface(const SurfaceHit& hit, const Ray& ray, const SurfaceContext& context,
                   PathCounters& counters) {
    if (context.isStripTube(hit.geometryId)) return tubeEmission(context, hit);
    ShadingPoint point;
    if (shadingPointAtHit(hit, ray, context, point)) {
        for (const StripLight& strip : context.lighting.strips)
            counters.stripSamples += uint32_t(stripSampleCount(strip, point.position));
        if (!context.shadows) return shade(point, context.lighting);
        thread_local std::vector<Color> seen, stripSeen;  // per light, per strip sample
        seen.resize(context.lighting.lights.size());
        Vec3 faceNormal = facingNormal(hit, ray);
        lightVisibility(*context.shadows, point.position, faceNormal, point.normal,
                        ray.origin, seen, counters);
        if (!context.shadows->anyStrip) return shade(point, context.lighting, seen);
        stripVisibility(*context.shadows, point.position, faceNormal, point.normal,
                        ray.origin, stripSeen, counters);
        return shade(point, context.lighting, seen, stripSeen);
    }
    return shadeTriangleFromVertices(context.meshes[hit.geometryId], hit, ray,
                                     facingNormal(hit, ray), context, counters);
}

}  // namespace illum
