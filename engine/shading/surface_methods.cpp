#include "engine/shading/surface_methods.h"

#include <vector>

namespace illum {

namespace {

void setVec3(float* out, const Vec3& v) {
    out[0] = v.x;
    out[1] = v.y;
    out[2] = v.z;
}

Vec3 vec3At(const float* values, size_t k) {
    return Vec3(values[k], values[k + 1], values[k + 2]);
}

}  // namespace

LightingEnvironment lightingOf(const Scene& scene) {
    auto ordered =
        std::make_shared<const std::vector<Light>>(lightsInEvaluationOrder(scene.lights));
    return LightingEnvironment{*ordered, scene.ambientIntensity,
                               scene.settings.overrideSpecular, scene.settings.specular,
                               ordered};
}

Color shadeCorners(ShadingMode mode, const TriangleCorners& t,
                   const LightingEnvironment& lighting, const Vec3& eye, float* values,
                   size_t stride, const VisibilityAt& visibility) {
    thread_local std::vector<Color> seen;  // per light sample; reused: no allocation
    auto shadeVisible = [&](const ShadingPoint& point) {
        if (!visibility) return shade(point, lighting);
        visibility(point.position, point.normal, seen);
        return shade(point, lighting, seen);
    };
    const Vec3& face = t.faceNormal;
    if (mode == ShadingMode::Flat) {  // §IX.A: the centroid, with the face normal
        Vec3 centroid = (t.position[0] + t.position[1] + t.position[2]) / 3.0f;
        return shadeVisible(
            ShadingPoint{centroid, face, normalizeOr(eye - centroid, face), t.material});
    }
    if (stride == 0) stride = cornerValueCount(mode, lighting.lightVectorCount());
    for (int c = 0; c < 3; ++c) {
        float* out = values + size_t(c) * stride;
        const Vec3& p = t.position[c];
        Vec3 turned = glm::dot(t.normal[c], face) < 0.0f ? -t.normal[c] : t.normal[c];
        switch (mode) {
            case ShadingMode::Gouraud: {  // §IX.B: the intensity at each vertex
                const Material* material =
                    t.cornerMaterial[c] ? t.cornerMaterial[c] : t.material;
                ShadingPoint point{p, turned, normalizeOr(eye - p, turned), material};
                setVec3(out, shadeVisible(point));
                break;
            }
            case ShadingMode::FastPhong:  // §IX.C-ii: N, V and each light's L and f
                setVec3(out, turned);
                setVec3(out + 3, normalizeOr(eye - p, face));
                lightVectorsAt(lighting, p, out + 6);
                break;
            case ShadingMode::Phong:  // §IX.C: N (turned after interpolating) and P
                setVec3(out, t.normal[c]);
                setVec3(out + 3, p);
                break;
            case ShadingMode::Flat:
                break;
        }
    }
    return Color(0.0f);
}

void interpolateCorners(const float* values, size_t count, const float (&weights)[3],
                        float* out) {
    for (size_t k = 0; k < count; ++k) {
        out[k] = weights[0] * values[k] + weights[1] * values[count + k] +
                 weights[2] * values[2 * count + k];
    }
}

Color shadeFastPhong(const float* interpolated, const Vec3& faceNormal,
                     const PointOnSurface& at, const Material& material,
                     const LightingEnvironment& lighting, LightVisibility visibility) {
    return shadeWithLightVectors(material, lighting,
                                 normalizeOr(vec3At(interpolated, 0), faceNormal),
                                 normalizeOr(vec3At(interpolated, 3), faceNormal),
                                 interpolated + 6, at, visibility);
}

}  // namespace illum
