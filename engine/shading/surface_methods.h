#pragma once
// Lecture 07 §IX, written once for both renderers: what flat, Gouraud, fast Phong and
// Phong compute at a triangle's corners, and the intensity at a point from those corner
// values interpolated with the point's weights (barycentrics in the ray-cast path, the
// scan converter's edge and span steps in the raster path). The K_t blend of §V.B-vi is
// here too. No ray-cast or raster types.

#include <cstddef>
#include <functional>
#include <limits>
#include <span>
#include <vector>

#include "engine/math/types.h"
#include "engine/scene/material.h"
#include "engine/scene/scene.h"
#include "engine/shading/phong.h"

namespace illum {

// The scene's lights, I_a and specular override, as both renderers shade with them.
LightingEnvironment lightingOf(const Scene& scene);

// v / |v|, or `fallback` where v has no usable length.
inline Vec3 normalizeOr(const Vec3& v, const Vec3& fallback) {
    float length = glm::length(v);
    // > 0 and finite (NaN fails both), chosen per component: it vectorizes.
    bool usable = (length > 0.0f) & (length <= std::numeric_limits<float>::max());
    Vec3 unit = v / length;
    return Vec3(usable ? unit.x : fallback.x, usable ? unit.y : fallback.y,
                usable ? unit.z : fallback.z);
}

// A triangle as the surface methods see it.
struct TriangleCorners {
    Vec3 position[3];
    Vec3 normal[3];   // vertex normals as stored (on either side of the face)
    Vec3 faceNormal;  // unit, on the side the viewer sees
    const Material* material;
    // Gouraud's material at each vertex where it is textured (texture/surface_terms.h);
    // null: `material`.
    const Material* cornerMaterial[3] = {nullptr, nullptr, nullptr};
};

// Floats per corner that `mode` carries to the points inside: flat none (one intensity
// for the face), Gouraud I, fast Phong N and V then L_i and f_i per one-sample light
// (`lights`: LightingEnvironment::lightVectorCount), Phong N and the position. Inline:
// the raster path asks per pixel.
inline size_t cornerValueCount(ShadingMode mode, size_t lights) {
    switch (mode) {
        case ShadingMode::Flat:
            return 0;
        case ShadingMode::Gouraud:
            return 3;
        case ShadingMode::FastPhong:
            return 6 + kLightVectorFloats * lights;
        case ShadingMode::Phong:
            return 6;
    }
    return 0;
}

// Shadows: writes each light sample's visibility at `point` (N = `normal`, unit, on the
// lit side) to `out`, in LightVisibility's order (phong.h). Unset: everything visible.
using VisibilityAt =
    std::function<void(const Vec3& point, const Vec3& normal, std::vector<Color>& out)>;

// What the method computes at the corners, written to `values`: cornerValueCount floats
// per corner, corner c at values + c * stride (stride 0: the count itself); `eye` is
// where V points to. Flat shades the centroid with the face normal and returns that
// intensity (nothing written); the others return 0. `visibility`, if set, is asked
// where flat and Gouraud evaluate the lights.
Color shadeCorners(ShadingMode mode, const TriangleCorners& triangle,
                   const LightingEnvironment& lighting, const Vec3& eye, float* values,
                   size_t stride = 0, const VisibilityAt& visibility = {});

// `count` floats of the three corners' `values`, weighted (w0 v0 + w1 v1 + w2 v2).
void interpolateCorners(const float* values, size_t count, const float (&weights)[3],
                        float* out);

// Lecture 07 §IX.C-ii: fast Phong at the point `at`, from its interpolated corner
// values (N, V, then L_i and f_i per one-sample light); lights with a shape are sampled
// at `at` (shadeWithLightVectors).
Color shadeFastPhong(const float* interpolated, const Vec3& faceNormal,
                     const PointOnSurface& at, const Material& material,
                     const LightingEnvironment& lighting,
                     LightVisibility visibility = {});

// Gouraud and fast Phong at a point, from its interpolated corner values. Inline: both
// renderers call it per pixel (per hit), and Gouraud's intensity is the values.
// `visibility`: fast Phong's per light sample at the point (Gouraud's is in its
// corners).
inline Color shadeInterpolated(ShadingMode mode, const float* interpolated,
                               const Vec3& faceNormal, const PointOnSurface& at,
                               const Material& material,
                               const LightingEnvironment& lighting,
                               LightVisibility visibility = {}) {
    if (mode == ShadingMode::Gouraud)
        return Color(interpolated[0], interpolated[1], interpolated[2]);
    return shadeFastPhong(interpolated, faceNormal, at, material, lighting, visibility);
}

// Lecture 07 §IX.C: Phong at a point: the interpolated normal, normalized and turned to
// the face's side (the face normal where it vanishes), and the model shaded there.
// Inline: the ray-cast path calls it per hit.
inline ShadingPoint phongPoint(const Vec3& interpolatedNormal, const Vec3& faceNormal,
                               const Vec3& position, const Vec3& toViewer,
                               const Material& material) {
    Vec3 normal = normalizeOr(interpolatedNormal, faceNormal);
    if (glm::dot(normal, faceNormal) < 0.0f) normal = -normal;  // turned with the face
    return ShadingPoint{position, normal, toViewer, &material};
}

// Lecture 07 §V.B-vi: I = (1 - K_t) I_refl + K_t Tf I_trans, I_trans tinted by the
// material's transmission filter Tf.
inline Color blendTransmitted(const Material& material, const Color& reflected,
                              const Color& transmitted) {
    float kt = material.transparency;
    return (1.0f - kt) * reflected + kt * material.transmissionFilter * transmitted;
}

}  // namespace illum
