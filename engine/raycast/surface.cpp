#include "engine/raycast/surface.h"

#include <cmath>
#include <vector>

namespace illum {

namespace {

// Flat, Gouraud and fast Phong (§IX): the method's corner values, weighted with the hit's
// barycentrics. Per thread, reused from hit to hit: no allocation per pixel.
Color shadeTriangleFromVertices(const ShadingMesh& shading, const SurfaceHit& hit,
                                const Vec3& faceNormal, const SurfaceContext& context) {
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
    Color flat = shadeCorners(context.shading, triangle, context.lighting, context.eye,
                              corners.data());
    if (context.shading == ShadingMode::Flat) return flat;
    float weights[3] = {1.0f - hit.u - hit.v, hit.u, hit.v};
    interpolateCorners(corners.data(), count, weights, interpolated.data());
    return shadeInterpolated(context.shading, interpolated.data(), faceNormal,
                             *triangle.material, context.lighting);
}

}  // namespace

SurfaceContext makeSurfaceContext(const Scene& scene,
                                  const std::vector<ShadingMesh>& meshes,
                                  uint32_t sphereGeometryId) {
    return SurfaceContext{
        &scene,           meshes.data(),   lightingOf(scene), scene.settings.shading,
        scene.camera.eye, sphereGeometryId};
}

Color shadeSurface(const SurfaceHit& hit, const Ray& ray, const SurfaceContext& context) {
    ShadingPoint point;
    if (shadingPointAtHit(hit, ray, context, point))
        return shade(point, context.lighting);
    return shadeTriangleFromVertices(context.meshes[hit.geometryId], hit,
                                     facingNormal(hit, ray), context);
}

}  // namespace illum
