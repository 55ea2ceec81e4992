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

// One light's term at a point with `material`, added to `intensity`.
void addTerm(const Material& material, bool halfway, const Vec3& normal,
             const Vec3& toViewer, const LightSample& sample, const Color& arriving,
             Color& intensity) {
    addLightTerm(normal.x, normal.y, normal.z, toViewer.x, toViewer.y, toViewer.z, sample,
                 material.diffuse.r, material.diffuse.g, material.diffuse.b,
                 material.specular.r, material.specular.g, material.specular.b,
                 material.shininess, halfway, arriving.r, arriving.g, arriving.b,
                 intensity.r, intensity.g, intensity.b);
}

Color arriving(const LightingEnvironment& environment, LightVisibility visibility,
               size_t i) {
    Color intensity = lightIntensity(environment.lights[i]);
    return visibility.empty() ? intensity : intensity * visibility[i];
}

}  // namespace

Color shade(const ShadingPoint& point, const LightingEnvironment& environment,
            LightVisibility visibility) {
    const Material& material = *point.material;
    bool halfway = environment.formOf(material) == SpecularForm::Halfway;
    Color intensity = material.ambient * environment.ambientIntensity + material.emission;
    for (size_t i = 0; i < environment.lights.size(); ++i) {
        LightSample sample = sampleLight(environment.lights[i], point.position);
        addTerm(material, halfway, point.normal, point.toViewer, sample,
                arriving(environment, visibility, i), intensity);
    }
    return intensity;
}

void lightVectorsAt(const LightingEnvironment& environment, const Vec3& position,
                    std::span<LightVectors> out) {
    for (size_t i = 0; i < environment.lights.size() && i < out.size(); ++i) {
        LightSample sample = sampleLight(environment.lights[i], position);
        out[i] = LightVectors{Vec3(sample.toLightX, sample.toLightY, sample.toLightZ),
                              sample.attenuation};
    }
}

Color shadeWithLightVectors(const Material& material,
                            const LightingEnvironment& environment, const Vec3& normal,
                            const Vec3& toViewer, std::span<const LightVectors> lights,
                            LightVisibility visibility) {
    bool halfway = environment.formOf(material) == SpecularForm::Halfway;
    Color intensity = material.ambient * environment.ambientIntensity + material.emission;
    for (size_t i = 0; i < environment.lights.size() && i < lights.size(); ++i) {
        float length = glm::length(lights[i].toLight);
        if (!(length > 0.0f)) continue;
        Vec3 toLight = lights[i].toLight / length;
        LightSample sample{toLight.x, toLight.y, toLight.z, lights[i].attenuation};
        addTerm(material, halfway, normal, toViewer, sample,
                arriving(environment, visibility, i), intensity);
    }
    return intensity;
}

}  // namespace illum
