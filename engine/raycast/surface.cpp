#include "engine/raycast/surface.h"

#include <cmath>
#include <vector>

namespace illum {

namespace {

Color shadeVertexPoint(const Vec3& position, const Vec3& normal, const Material& material,
                       const SurfaceContext& context) {
    ShadingPoint point{position, normal, normalizeOr(context.eye - position, normal),
                       &material};
    return shade(point, context.lighting);
}

// Lecture 07 §IX.C-ii: N, V and each light's L_i and attenuation computed at the three
// vertices and interpolated with the hit's barycentrics.
Color shadeFastPhong(const TriangleMesh& mesh, const TriangleRecord& record,
                     const float* weights, const Vec3& faceNormal, const Material& material,
                     const SurfaceContext& context) {
    size_t lightCount = context.lighting.lights.size();
    // Per thread, reused from hit to hit: no allocation per pixel.
    thread_local std::vector<LightVectors> corner, interpolated;
    corner.resize(lightCount);
    interpolated.assign(lightCount, LightVectors{});
    Vec3 normal(0.0f), toViewer(0.0f);
    for (int c = 0; c < 3; ++c) {
        const Vec3& position = mesh.positions[record.vertices[c]];
        Vec3 n = record.normals[c];
        normal += weights[c] * (glm::dot(n, faceNormal) < 0.0f ? -n : n);
        toViewer += weights[c] * normalizeOr(context.eye - position, faceNormal);
        lightVectorsAt(context.lighting, position, corner);
        for (size_t i = 0; i < lightCount; ++i) {
            interpolated[i].toLight += weights[c] * corner[i].toLight;
            interpolated[i].attenuation += weights[c] * corner[i].attenuation;
        }
    }
    return shadeWithLightVectors(material, context.lighting, normalizeOr(normal, faceNormal),
                                 normalizeOr(toViewer, faceNormal), interpolated);
}

// Flat, Gouraud and fast Phong: from what is computed at the centroid or the vertices.
Color shadeTriangleFromVertices(const ShadingMesh& shading, const SurfaceHit& hit,
                                const Vec3& faceNormal, const SurfaceContext& context) {
    const TriangleMesh& mesh = *shading.mesh;
    const TriangleRecord& record = shading.records[hit.primitiveId];
    const glm::uvec3& triangle = record.vertices;
    const Material& material = context.scene->materials[record.materialId];
    if (context.shading == ShadingMode::Flat) {
        Vec3 centroid = (mesh.positions[triangle[0]] + mesh.positions[triangle[1]] +
                         mesh.positions[triangle[2]]) / 3.0f;
        return shadeVertexPoint(centroid, faceNormal, material, context);
    }
    float weights[3] = {1.0f - hit.u - hit.v, hit.u, hit.v};
    if (context.shading == ShadingMode::FastPhong) {
        return shadeFastPhong(mesh, record, weights, faceNormal, material, context);
    }
    Color intensity(0.0f);
    for (int corner = 0; corner < 3; ++corner) {
        const Vec3& normal = record.normals[corner];
        float side = glm::dot(normal, faceNormal) < 0.0f ? -1.0f : 1.0f;
        intensity += weights[corner] * shadeVertexPoint(mesh.positions[triangle[corner]],
                                                        side * normal, material, context);
    }
    return intensity;
}

}  // namespace

SurfaceContext makeSurfaceContext(const Scene& scene, const std::vector<ShadingMesh>& meshes,
                                  uint32_t sphereGeometryId) {
    LightingEnvironment lighting{scene.lights, scene.ambientIntensity,
                                 scene.settings.overrideSpecular, scene.settings.specular};
    return SurfaceContext{&scene, meshes.data(), lighting, scene.settings.shading,
                          scene.camera.eye, sphereGeometryId};
}

Color shadeSurface(const SurfaceHit& hit, const Ray& ray, const SurfaceContext& context) {
    ShadingPoint point;
    if (shadingPointAtHit(hit, ray, context, point)) return shade(point, context.lighting);
    return shadeTriangleFromVertices(context.meshes[hit.geometryId], hit,
                                     facingNormal(hit, ray), context);
}

}  // namespace illum
