#include "engine/raycast/surface.h"

#include <cmath>

namespace illum {

namespace {

// v / |v|, or `fallback` where v has no usable length.
Vec3 normalizeOr(const Vec3& v, const Vec3& fallback) {
    float length = glm::length(v);
    return length > 0.0f && std::isfinite(length) ? v / length : fallback;
}

Color shadeVertexPoint(const Vec3& position, const Vec3& normal, const Material& material,
                       const SurfaceContext& context) {
    ShadingPoint point{position, normal, normalizeOr(context.eye - position, normal),
                       &material};
    return shade(point, context.lighting);
}

Color shadeTriangle(const TriangleMesh& mesh, const SurfaceHit& hit, const Ray& ray,
                    const SurfaceContext& context) {
    const glm::uvec3& triangle = mesh.triangles[hit.primitiveId];
    const Material& material = context.scene->materials[mesh.materialIds[hit.primitiveId]];
    Vec3 faceNormal = normalizeOr(hit.geometricNormal, -ray.direction);
    float side = glm::dot(faceNormal, ray.direction) > 0.0f ? -1.0f : 1.0f;
    float w0 = 1.0f - hit.u - hit.v;

    switch (context.shading) {
        case ShadingMode::Flat: {
            Vec3 centroid = (mesh.positions[triangle[0]] + mesh.positions[triangle[1]] +
                             mesh.positions[triangle[2]]) / 3.0f;
            return shadeVertexPoint(centroid, side * faceNormal, material, context);
        }
        case ShadingMode::Gouraud: {
            Color intensity(0.0f);
            for (int corner = 0; corner < 3; ++corner) {
                float weight = corner == 0 ? w0 : corner == 1 ? hit.u : hit.v;
                uint32_t vertex = triangle[corner];
                intensity += weight * shadeVertexPoint(mesh.positions[vertex],
                                                       side * mesh.normals[vertex],
                                                       material, context);
            }
            return intensity;
        }
        case ShadingMode::Phong:
            break;
    }
    Vec3 interpolated = w0 * mesh.normals[triangle[0]] + hit.u * mesh.normals[triangle[1]] +
                        hit.v * mesh.normals[triangle[2]];
    ShadingPoint point{ray.at(hit.t), side * normalizeOr(interpolated, faceNormal),
                       -ray.direction, &material};
    return shade(point, context.lighting);
}

Color shadeSphere(const AnalyticSphere& sphere, const SurfaceHit& hit, const Ray& ray,
                  const SurfaceContext& context) {
    Vec3 position = ray.at(hit.t);
    Vec3 normal = normalizeOr(position - sphere.center, -ray.direction);
    if (glm::dot(normal, ray.direction) > 0.0f) normal = -normal;  // seen from inside
    ShadingPoint point{position, normal, -ray.direction,
                       &context.scene->materials[sphere.materialId]};
    return shade(point, context.lighting);
}

}  // namespace

SurfaceContext makeSurfaceContext(const Scene& scene, uint32_t sphereGeometryId) {
    LightingEnvironment lighting{scene.lights, scene.ambientIntensity,
                                 scene.settings.overrideSpecular, scene.settings.specular};
    return SurfaceContext{&scene, lighting, scene.settings.shading, scene.camera.eye,
                          sphereGeometryId};
}

Color shadeSurface(const SurfaceHit& hit, const Ray& ray, const SurfaceContext& context) {
    if (hit.geometryId == context.sphereGeometryId) {
        return shadeSphere(context.scene->spheres[hit.primitiveId], hit, ray, context);
    }
    return shadeTriangle(context.scene->meshes[hit.geometryId], hit, ray, context);
}

}  // namespace illum
