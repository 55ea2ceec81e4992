#include "engine/shading/phong.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <variant>

#include "engine/shading/attenuation.h"

namespace illum {

float specularFactor(SpecularForm form, const Vec3& normal, const Vec3& toLight,
                     const Vec3& toViewer, float shininess) {
    if (glm::dot(normal, toLight) <= 0.0f) return 0.0f;
    float cosine;
    if (form == SpecularForm::Phong) {
        cosine = glm::dot(toViewer, reflect(toLight, normal));  // V.R
    } else {
        Vec3 sum = toLight + toViewer;
        float length = glm::length(sum);
        if (!(length > 0.0f)) return 0.0f;  // L = -V: no halfway direction
        cosine = glm::dot(normal, sum / length);  // N.H
    }
    if (cosine <= 0.0f) return 0.0f;
    return std::pow(std::min(cosine, 1.0f), shininess);
}

namespace {

// Direction to the light (unit), and f_rad * f_ang for the point; false if unlit.
struct Incidence {
    Vec3 toLight;
    float attenuation;
};

Incidence incidence(const PointLight& light, const Vec3& position) {
    Vec3 offset = light.position - position;
    float distance = glm::length(offset);
    if (!(distance > 0.0f)) return {Vec3(0.0f), 0.0f};  // light on the surface: no direction
    return {offset / distance, radialAttenuation(light.attenuation, distance)};
}

Incidence incidence(const DirectionalLight& light, const Vec3&) {
    return {-light.direction, 1.0f};
}

Incidence incidence(const SpotLight& light, const Vec3& position) {
    Vec3 offset = light.position - position;
    float distance = glm::length(offset);
    if (!(distance > 0.0f)) return {Vec3(0.0f), 0.0f};
    Vec3 toLight = offset / distance;
    float angular = angularAttenuation(light, -toLight);  // V_obj: light to point
    if (angular == 0.0f) return {toLight, 0.0f};
    return {toLight, angular * radialAttenuation(light.attenuation, distance)};
}

}  // namespace

Color shade(const ShadingPoint& point, const LightingEnvironment& environment) {
    const Material& material = *point.material;
    SpecularForm form =
        environment.overrideSpecular ? environment.specular : material.specularForm;
    bool hasSpecular = material.specular != Color(0.0f);

    Color intensity = material.ambient * environment.ambientIntensity + material.emission;
    for (const Light& light : environment.lights) {
        auto [toLight, attenuation, lightIntensity] = std::visit(
            [&](const auto& l) {
                Incidence in = incidence(l, point.position);
                return std::tuple{in.toLight, in.attenuation, l.intensity};
            },
            light);
        float cosIncidence = glm::dot(point.normal, toLight);  // N.L
        if (attenuation == 0.0f || cosIncidence <= 0.0f) continue;
        Color reflected = material.diffuse * cosIncidence;
        if (hasSpecular) {
            reflected += material.specular * specularFactor(form, point.normal, toLight,
                                                            point.toViewer,
                                                            material.shininess);
        }
        intensity += attenuation * lightIntensity * reflected;
    }
    return intensity;
}

}  // namespace illum
