#include "engine/shading/phong.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <variant>

#include "engine/shading/attenuation.h"

namespace illum {

float specularFactor(SpecularForm form, const Vec3& normal, const Vec3& toLight,
                     const Vec3& toViewer, float shininess) {
    if (!(glm::dot(normal, toLight) > 0.0f)) return 0.0f;  // also NaN
    float cosine;
    if (form == SpecularForm::Phong) {
        cosine = glm::dot(toViewer, reflect(toLight, normal));  // V.R
    } else {
        Vec3 sum = toLight + toViewer;
        float length = glm::length(sum);
        if (!(length > 0.0f)) return 0.0f;  // L = -V: no halfway direction
        cosine = glm::dot(normal, sum / length);  // N.H
    }
    if (!(cosine > 0.0f)) return 0.0f;
    return std::pow(std::min(cosine, 1.0f), shininess);
}

namespace {

// Direction to the light (unit), and f_rad * f_ang for the point; false if unlit.
struct Incidence {
    Vec3 toLight;
    float attenuation;
};

Incidence incidence(const PointLight& light, const Vec3& position) {
    // Scale-safe |offset| (attenuation.h): a light 1e20 away is still found above.
    LightOffset offset = lightOffset(light.position - position);
    if (!offset.present) return {Vec3(0.0f), 0.0f};  // light on the surface: no direction
    return {offset.direction, radialAttenuation(light.attenuation, offset.distance)};
}

Incidence incidence(const DirectionalLight& light, const Vec3&) {
    return {-light.direction, 1.0f};
}

Incidence incidence(const SpotLight& light, const Vec3& position) {
    LightOffset offset = lightOffset(light.position - position);  // scale-safe
    if (!offset.present) return {Vec3(0.0f), 0.0f};
    Vec3 toLight = offset.direction;
    float angular = angularAttenuation(light, -toLight);  // V_obj: light to point
    if (angular == 0.0f) return {toLight, 0.0f};
    return {toLight, angular * radialAttenuation(light.attenuation, offset.distance)};
}

Incidence incidenceOf(const Light& light, const Vec3& position) {
    return std::visit([&](const auto& l) { return incidence(l, position); }, light);
}

Color intensityOf(const Light& light) {
    return std::visit([](const auto& l) { return l.intensity; }, light);
}

// One light's term, f I [k_d (N.L) + k_s spec^n_s], 0 where N.L <= 0 (§IV.B-C).
Color lightTerm(const Material& material, SpecularForm form, const Vec3& normal,
                const Vec3& toViewer, const Vec3& toLight, float attenuation,
                const Color& lightIntensity) {
    float cosIncidence = glm::dot(normal, toLight);  // N.L
    // Written !(> 0) so that a NaN N.L (a NaN vertex normal in a mesh built in code,
    // shaded at the vertex by Gouraud) is unlit like a zero normal, not a NaN pixel.
    if (attenuation == 0.0f || !(cosIncidence > 0.0f)) return Color(0.0f);
    Color reflected = material.diffuse * cosIncidence;
    if (material.specular != Color(0.0f)) {
        reflected += material.specular *
                     specularFactor(form, normal, toLight, toViewer, material.shininess);
    }
    return attenuation * lightIntensity * reflected;
}

SpecularForm formOf(const Material& material, const LightingEnvironment& environment) {
    return environment.overrideSpecular ? environment.specular : material.specularForm;
}

}  // namespace

Color shade(const ShadingPoint& point, const LightingEnvironment& environment) {
    const Material& material = *point.material;
    SpecularForm form = formOf(material, environment);
    Color intensity = material.ambient * environment.ambientIntensity + material.emission;
    for (const Light& light : environment.lights) {
        Incidence in = incidenceOf(light, point.position);
        intensity += lightTerm(material, form, point.normal, point.toViewer, in.toLight,
                               in.attenuation, intensityOf(light));
    }
    return intensity;
}

void lightVectorsAt(const LightingEnvironment& environment, const Vec3& position,
                    std::span<LightVectors> out) {
    for (size_t i = 0; i < environment.lights.size() && i < out.size(); ++i) {
        Incidence in = incidenceOf(environment.lights[i], position);
        out[i] = LightVectors{in.toLight, in.attenuation};
    }
}

Color shadeWithLightVectors(const Material& material, const LightingEnvironment& environment,
                            const Vec3& normal, const Vec3& toViewer,
                            std::span<const LightVectors> lights) {
    SpecularForm form = formOf(material, environment);
    Color intensity = material.ambient * environment.ambientIntensity + material.emission;
    for (size_t i = 0; i < environment.lights.size() && i < lights.size(); ++i) {
        float length = glm::length(lights[i].toLight);
        if (!(length > 0.0f)) continue;
        intensity += lightTerm(material, form, normal, toViewer, lights[i].toLight / length,
                               lights[i].attenuation, intensityOf(environment.lights[i]));
    }
    return intensity;
}

}  // namespace illum
