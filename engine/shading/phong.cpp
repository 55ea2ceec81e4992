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

// What arrives of a light sample: its intensity times visibility[index], if any.
Color arriving(const Color& intensity, LightVisibility visibility, size_t index) {
    return visibility.empty() ? intensity : intensity * visibility[index];
}

// Every sample of `light` at the point, from visibility[seen] on; advances `seen`.
void addSamples(const Light& light, const Material& material, bool halfway,
                const Vec3& position, const Vec3& normal, const Vec3& toViewer,
                LightVisibility visibility, size_t& seen, Color& intensity) {
    forEachSample(light, lightSampleCount(light, position), position,
                  [&](int, const IncidentLight& incident) {
                      addTerm(material, halfway, normal, toViewer, incident.sample,
                              arriving(incident.intensity, visibility, seen), intensity);
                      ++seen;
                  });
}

}  // namespace

Color shade(const ShadingPoint& point, const LightingEnvironment& environment,
            LightVisibility visibility) {
    const Material& material = *point.material;
    bool halfway = environment.formOf(material) == SpecularForm::Halfway;
    Color intensity = material.ambient * environment.ambientIntensity + material.emission;
    size_t seen = 0;
    for (const Light& light : environment.lights) {
        addSamples(light, material, halfway, point.position, point.normal, point.toViewer,
                   visibility, seen, intensity);
    }
    return intensity;
}

void lightVectorsAt(const LightingEnvironment& environment, const Vec3& position,
                    float* out) {
    for (const Light& light : environment.lights) {
        if (!hasOneSample(light)) continue;
        LightSample sample = incidentLight(light, 0, 1, position).sample;
        out[0] = sample.toLightX;
        out[1] = sample.toLightY;
        out[2] = sample.toLightZ;
        out[3] = sample.attenuation;
        out += kLightVectorFloats;
    }
}

Color shadeWithLightVectors(const Material& material,
                            const LightingEnvironment& environment, const Vec3& normal,
                            const Vec3& toViewer, const float* lightVectors,
                            const PointOnSurface& at, LightVisibility visibility) {
    bool halfway = environment.formOf(material) == SpecularForm::Halfway;
    Color intensity = material.ambient * environment.ambientIntensity + material.emission;
    size_t seen = 0;
    for (const Light& light : environment.lights) {
        if (!hasOneSample(light)) {
            addSamples(light, material, halfway, at.position, normal, at.toViewer,
                       visibility, seen, intensity);
            continue;
        }
        const float* vector = lightVectors;
        lightVectors += kLightVectorFloats;
        size_t index = seen++;
        Vec3 interpolated(vector[0], vector[1], vector[2]);
        float length = glm::length(interpolated);
        if (!(length > 0.0f)) continue;
        Vec3 toLight = interpolated / length;
        LightSample sample{toLight.x, toLight.y, toLight.z, vector[3]};
        addTerm(material, halfway, normal, toViewer, sample,
                arriving(oneSampleIntensity(light), visibility, index), intensity);
    }
    return intensity;
}

}  // namespace illum
