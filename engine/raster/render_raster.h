#pragma once
// The raster path: a software scanline rasterizer (Lecture 07 §IX.B-iii) that shades
// with the same core as the ray-cast path, so that each checks the other.
//
// - View: scene.camera through Camera; a scene point projects to the film position whose
//   primary ray passes through it (FilmProjection in rasterizer.h).
// - Near plane: triangles are clipped to camera-space depth w >= 1e-5 x the scene's
//   radius around the eye (the largest |vertex - eye|, or |centre - eye| + radius of an
//   analytic sphere), giving up to 2 triangles; all behind it is dropped; no far plane.
// - Samples: spp samples on the regular n x m grid of samplesPerAxis(spp)
//   (render/sampling.h: 16 = 4 x 4, 8 = 4 x 2), at ((i + 0.5) / n, (j + 0.5) / m) in
//   each pixel, averaged; spp = 1 is the pixel centre. (The ray-cast path jitters within
//   the same strata.)
// - Fill rule: top-left, so triangles sharing an edge cover each sample once.
// - Visibility: a z-buffer of camera-space depth w (1 / (interpolated 1 / w), exact in
//   either Interpolation); equal depths go to the lower triangle id. Horizontal bands of
//   kTileSize pixel rows run in parallel, each rasterizing every triangle that overlaps
//   it: the same bytes at any thread count.
// - Shading by shading/surface_methods.h, which the ray-cast path calls per hit, with
//   normals turned to the side of the face the eye sees: flat shades the centroid with
//   the face normal; Gouraud interpolates the intensities shade() gives at the vertices;
//   fast Phong interpolates N, V and each light's L_i and attenuation from the vertices
//   into shadeWithLightVectors(); Phong interpolates the vertex normals and the position
//   and calls shade() with V = normalize(eye - position). Analytic spheres are
//   tessellated (tessellateSphere with RasterOptions::sphereSegments) and shaded as Phong
//   meshes.
// - Fog: per sample over d = |P - eye| of the visible surface (from the exact depth w),
//   I = f I + (1 - f) I_atmo; background rays give I_atmo when fog.background is set.
// - Shadows: none. A scene where any light casts shadows (render.shadows or the light's
//   castShadows) is refused with an Error: shadow maps would be a second shadow
//   algorithm with its own bias and resolution artifacts, and the raster path exists to
//   check the ray-cast path's shading, which it does with shadows off.
// - Transparency (K_t > 0): the basic blend only, whatever scene.settings.transparency
//   says, and without a depth limit (maxDepth). Opaque triangles first; then every
//   transparent triangle, back to front by its centroid's eye distance (ties: lower id
//   first), depth-tested against the opaque z-buffer and not writing it:
//   I = (1 - K_t) I_refl + K_t Tf I_behind. As the ray-cast path's media, the stretch
//   behind a face the ray leaves an object through (winding normal away from the eye) is
//   air and gets fog, the stretch behind a face it enters through is inside and gets
//   none. Where each pixel meets its surfaces in the order of their centroids' distance
//   (non-overlapping convex objects, finely tessellated, seen from outside) this is the
//   ray-cast "blend" model exactly, with or without fog; the few pixels where a large
//   face's centroid misorders it (a box's side against its back, e.g.) differ.
// - Ids (RenderOptions::ids), for the pixel centres whatever the spp, numbered as
//   RenderResult::primitiveIds says (as the ray-cast path): the triangles of
//   Scene::meshes in order (the triangle counts of the meshes before a triangle plus its
//   index in its mesh), then one id per analytic sphere, whichever of its tessellated
//   triangles is seen. The visible surface is the nearest, transparent or not; depth is
//   its eye distance along the pixel-centre ray (+inf, kNoPrimitive: none).
// - Stats: triangles counts the tessellated spheres' triangles too; primaryRays counts
//   the samples; buildSeconds is 0; non-finite pixels are counted and set to 0.

#include "engine/raster/rasterizer.h"
#include "engine/render/render.h"
#include "engine/scene/scene.h"

namespace illum {

struct RasterOptions {
    RenderOptions render;
    Interpolation interpolation = Interpolation::Perspective;
    int sphereSegments = 256;  // tessellateSphere segments for each analytic sphere
};

// Renders scene with scene.settings (shading method, spp, fog; transparency as the basic
// blend only) and scene.camera.
RenderResult renderRaster(const Scene& scene, const RasterOptions& options = {});

// Throws the Error renderRaster throws for a scene it does not draw (a light casting
// shadows, a strip light), without rendering anything.
void checkRasterScene(const Scene& scene);

}  // namespace illum
