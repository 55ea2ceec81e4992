#pragma once
// Turning a ray's hit into an intensity: the surface rendering methods of Lecture 07 §IX
// applied to a hit triangle, or an analytic sphere. No Embree types.

#include <cstdint>
#include <vector>

#include "engine/math/ray.h"
#include "engine/scene/scene.h"
#include "engine/shading/phong.h"

namespace illum {

struct SurfaceHit {
    uint32_t geometryId;
    uint32_t primitiveId;
    float u, v;  // barycentrics of vertices 1 and 2 (Embree's convention)
    float t;     // distance along the unit-direction ray
    Vec3 geometricNormal;  // unnormalized, either side (Embree's Ng)
};

// Everything per render that shading a hit reads.
struct SurfaceContext {
    const Scene* scene;
    LightingEnvironment lighting;
    ShadingMode shading;
    Vec3 eye;
    uint32_t sphereGeometryId;  // geometry id of Scene::spheres
};

SurfaceContext makeSurfaceContext(const Scene& scene, uint32_t sphereGeometryId);

// Meshes: flat shades the centroid with the face normal; Gouraud interpolates the
// intensities shaded at the three vertices; Phong shades the hit with the interpolated
// normal. Normals are turned to the side of the face that the ray arrives from.
// Analytic spheres are always shaded per hit with their exact normal.
Color shadeSurface(const SurfaceHit& hit, const Ray& ray, const SurfaceContext& context);

}  // namespace illum
