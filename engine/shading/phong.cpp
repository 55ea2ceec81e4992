#include "engine/shading/phong.h"

#include <cmath>

namespace illum {

float specularFactor(SpecularForm form, const Vec3& normal, const Vec3& toLight,
                     const Vec3& toViewer, float shininess) {
    if (!(glm::dot(normal, toLight) > 0.0f)) return 0.0f;  // also NaN
    float cosine = specularCosine(form == SpecularForm::Halfway, normal.x, normal.y,
                                  normal.z, toLight.x, toLight.y, toLight.z, toViewer.x,
                                  toViewer.y, toViewer.z);
    return cosine > 0.0f ? powUnit(std::min(cosine, 1.0f), shininess) : 0.0f;
}

namespace {

// I_i times light i's visibility at the point.
Color arrivingIntensity(const LightingEnvironment& environment,
                        LightVisibility visibility, size_t i) {
    Color intensity = lightIntensity(environment.lights[i]);
    return visibility.empty() ? intensity : intensity * visibility[i];
}

// A light's term at a point with `material`, added to `intensity`; `arriving` is what
// arrives of it (I_i times its visibility). An unlit light adds exactly 0 in
// addLightTerm, so the scalar core skips it (and its pow) here.
[[gnu::always_inline]] inline void addTerm(const Material& material, bool halfway,
                                           const Vec3& normal, const Vec3& toViewer,
                                           const LightSample& sample,
                                           const Color& arriving, Color& intensity) {
    float cosIncidence = normal.x * sample.toLightX + normal.y * sample.toLightY +
                         normal.z * sample.toLightZ;
    if (!(cosIncidence > 0.0f && sample.attenuation > 0.0f)) return;
    addLightTerm(normal.x, normal.y, normal.z, toViewer.x, toViewer.y, toViewer.z, sample,
                 material.diffuse.r, material.diffuse.g, material.diffuse.b,
                 material.specular.r, material.specular.g, material.specular.b,
                 material.shininess, halfway, arriving.r, arriving.g, arriving.b,
                 intensity.r, intensity.g, intensity.b, material.specular != Color(0.0f));
}

}  // namespace

void addStripTerms(const ShadingPoint& point, const LightingEnvironment& environment,
                   StripVisibility visibility, Color& intensity) {
    const Material& material = *point.material;
    bool halfway = environment.formOf(material) == SpecularForm::Halfway;
    const Vec3& p = point.position;
    size_t seen = 0;
    for (const StripLight& strip : environment.strips) {
        int count = stripSampleCount(strip, p);
        for (int k = 0; k < count; ++k, ++seen) {
            StripSample s = stripSample(strip, k, count, p);
            LightSample sample =
                sampleFrom<true>(s.position, strip.attenuation, p.x, p.y, p.z);
            Color arriving = visibility.empty() ? s.weight : s.weight * visibility[seen];
            addTerm(material, halfway, point.normal, point.toViewer, sample, arriving,
                    intensity);
        }
    }
}

Color shade(const ShadingPoint& point, const LightingEnvironment& environment,
            LightVisibility visibility, StripVisibility stripVisibility) {
    const Material& material = *point.material;
    bool halfway = environment.formOf(material) == SpecularForm::Halfway;
    Color intensity = material.ambient * environment.ambientIntensity + material.emission;
    for (size_t i = 0; i < environment.lights.size(); ++i) {
        LightSample sample = sampleLight(environment.lights[i], point.position);
        addTerm(material, halfway, point.normal, point.toViewer, sample,
                arrivingIntensity(environment, visibility, i), intensity);
    }
    if (!environment.strips.empty())
        addStripTerms(point, environment, stripVisibility, intensity);
    return intensity;
}

void lightVectorsAt(const LightingEnvironment& environment, const Vec3& position,
                    float* out) {
    for (size_t i = 0; i < environment.lights.size(); ++i) {
        LightSample sample = sampleLight(environment.lights[i], position);
        float* light = out + kLightVectorFloats * i;
        light[0] = sample.toLightX;
        light[1] = sample.toLightY;
        light[2] = sample.toLightZ;
        light[3] = sample.attenuation;
    }
}

Color shadeWithLightVectors(const Material& material,
                            const LightingEnvironment& environment, const Vec3& normal,
                            const Vec3& toViewer, const float* lightVectors,
                            LightVisibility visibility) {
    bool halfway = environment.formOf(material) == SpecularForm::Halfway;
    Color intensity = material.ambient * environment.ambientIntensity + material.emission;
    for (size_t i = 0; i < environment.lights.size(); ++i) {
        const float* light = lightVectors + kLightVectorFloats * i;
        Vec3 interpolated(light[0], light[1], light[2]);
        float length = glm::length(interpolated);
        if (!(length > 0.0f)) continue;
        Vec3 toLight = interpolated / length;
        LightSample sample{toLight.x, toLight.y, toLight.z, light[3]};
        addTerm(material, halfway, normal, toViewer, sample,
                arrivingIntensity(environment, visibility, i), intensity);
    }
    return intensity;
}

}  // namespace illum
