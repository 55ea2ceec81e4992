#include "engine/shading/phong_lanes.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include "engine/core/vectorize.h"
#include "engine/math/fast_pow.h"
#include "engine/shading/attenuation.h"


namespace illum {

void ShadingLanes::set(int lane, const ShadingPoint& point,
                       const LightingEnvironment& environment) {
    const Material& m = *point.material;
    positionX[lane] = point.position.x;
    positionY[lane] = point.position.y;
    positionZ[lane] = point.position.z;
    normalX[lane] = point.normal.x;
    normalY[lane] = point.normal.y;
    normalZ[lane] = point.normal.z;
    toViewerX[lane] = point.toViewer.x;
    toViewerY[lane] = point.toViewer.y;
    toViewerZ[lane] = point.toViewer.z;
    ambientR[lane] = m.ambient.r * environment.ambientIntensity.r + m.emission.r;
    ambientG[lane] = m.ambient.g * environment.ambientIntensity.g + m.emission.g;
    ambientB[lane] = m.ambient.b * environment.ambientIntensity.b + m.emission.b;
    diffuseR[lane] = m.diffuse.r;
    diffuseG[lane] = m.diffuse.g;
    diffuseB[lane] = m.diffuse.b;
    specularR[lane] = m.specular.r;
    specularG[lane] = m.specular.g;
    specularB[lane] = m.specular.b;
    shininess[lane] = m.shininess;
    SpecularForm form = environment.overrideSpecular ? environment.specular : m.specularForm;
    halfway[lane] = form == SpecularForm::Halfway;
}

MaterialTable::MaterialTable(const std::vector<Material>& materials,
                             const LightingEnvironment& environment) {
    std::vector<Material> placeholder(materials.empty() ? 1 : 0);  // id 0 always exists
    for (const Material& m : materials.empty() ? placeholder : materials) {
        Color ambient = m.ambient * environment.ambientIntensity + m.emission;
        ambientR.push_back(ambient.r);
        ambientG.push_back(ambient.g);
        ambientB.push_back(ambient.b);
        diffuseR.push_back(m.diffuse.r);
        diffuseG.push_back(m.diffuse.g);
        diffuseB.push_back(m.diffuse.b);
        specularR.push_back(m.specular.r);
        specularG.push_back(m.specular.g);
        specularB.push_back(m.specular.b);
        shininess.push_back(m.shininess);
        SpecularForm form =
            environment.overrideSpecular ? environment.specular : m.specularForm;
        halfway.push_back(form == SpecularForm::Halfway);
    }
}

ILLUM_VECTOR_CLONES void ShadingLanes::setMaterials(const MaterialTable& table,
                                                    const uint32_t* materialIds) {
    for (int i = 0; i < kShadingLanes; ++i) {
        uint32_t id = materialIds[i];
        ambientR[i] = table.ambientR[id];
        ambientG[i] = table.ambientG[id];
        ambientB[i] = table.ambientB[id];
        diffuseR[i] = table.diffuseR[id];
        diffuseG[i] = table.diffuseG[id];
        diffuseB[i] = table.diffuseB[id];
        specularR[i] = table.specularR[id];
        specularG[i] = table.specularG[id];
        specularB[i] = table.specularB[id];
        shininess[i] = table.shininess[id];
        halfway[i] = table.halfway[id];
    }
}

void ShadingLanes::clear(int lane) {
    positionX[lane] = positionY[lane] = positionZ[lane] = 0.0f;
    normalX[lane] = normalY[lane] = normalZ[lane] = 0.0f;  // N.L = 0: unlit
    toViewerX[lane] = toViewerY[lane] = 0.0f;
    toViewerZ[lane] = 1.0f;
    ambientR[lane] = ambientG[lane] = ambientB[lane] = 0.0f;
    diffuseR[lane] = diffuseG[lane] = diffuseB[lane] = 0.0f;
    specularR[lane] = specularG[lane] = specularB[lane] = 0.0f;
    shininess[lane] = 1.0f;
    halfway[lane] = 0;
}

namespace {

// The light-independent part of one lane's light: where the light is and how strong.
struct LightSample {
    float toLightX, toLightY, toLightZ;  // unit
    float attenuation;                   // f_rad * f_ang; 0 when unlit
};

// A point or spot light's position and attenuation, for the loops below.
struct PositionedLight {
    Vec3 position;
    Attenuation attenuation;
};

// `Attenuated` false: f_rad is 1 without arithmetic (a0 = 1, a1 = a2 = 0), and the
// direction is the same as with it, so the two give the same bytes.
template <bool Attenuated>
inline LightSample sampleLight(const PositionedLight& light, const ShadingLanes& s, int i) {
    float x = light.position.x - s.positionX[i];
    float y = light.position.y - s.positionY[i];
    float z = light.position.z - s.positionZ[i];
    // |offset|^2 in double: it neither overflows (a light 1e20 away: 1e40 > FLT_MAX) nor
    // underflows for any float offset, and, unlike scaling by the largest component
    // (lightOffset() in attenuation.h, the scalar path's way), it keeps the loop
    // vectorized. A light on the surface (offset 0) gives L = 0: N.L = 0, unlit.
    double distanceSquared = double(x) * x + double(y) * y + double(z) * z;
    double length = std::sqrt(distanceSquared);
    double inverse = 1.0 / std::max(length, 1e-300);
    float radial = 1.0f;
    if constexpr (Attenuated) {
        float distance = float(std::min(length, 3.4028234663852886e38));
        // §II.D. Unclamped here (radialAttenuation()'s clamp stops GCC vectorizing this
        // loop): f_rad overflows only for a0 ~ 0 with the light on the surface.
        const Attenuation& a = light.attenuation;
        radial = 1.0f / (a.a0 + distance * (a.a1 + distance * a.a2));
    }
    return {float(x * inverse), float(y * inverse), float(z * inverse), radial};
}

struct Directional {
    Vec3 direction;
};

template <bool>
inline LightSample sampleLight(const Directional& light, const ShadingLanes&, int) {
    return {-light.direction.x, -light.direction.y, -light.direction.z, 1.0f};
}

struct Spot {
    PositionedLight positioned;
    Vec3 axis;
    float cosCutoff, angularExponent;
};

template <bool Attenuated>
inline LightSample sampleLight(const Spot& light, const ShadingLanes& s, int i) {
    LightSample sample = sampleLight<Attenuated>(light.positioned, s, i);
    // §II.F with V_obj = -toLight, the direction from the light to the point.
    float cosAlpha = -(sample.toLightX * light.axis.x + sample.toLightY * light.axis.y +
                       sample.toLightZ * light.axis.z);
    // (V_obj . V_light)^a_e; a_e = 0 gives 1 even where the cosine is 0.
    float angular = powUnit(std::clamp(cosAlpha, 0.0f, 1.0f), light.angularExponent);
    angular = std::max(angular, light.angularExponent == 0.0f ? 1.0f : 0.0f);
    // A product with 0 or 1, not a select: with f_rad = 1 constant, GCC does not
    // vectorize `cone ? angular : 0`.
    float inside = cosAlpha >= light.cosCutoff ? 1.0f : 0.0f;
    sample.attenuation *= angular * inside;
    return sample;
}

// __restrict and the local copy of the light tell the compiler that `out` overlaps
// neither input, so that the loop vectorizes.
template <typename LightType, bool Attenuated>
ILLUM_VECTOR_CLONES void addLight(const LightType& lightIn, const Color& intensity,
                                  const ShadingLanes& __restrict s, ColorLanes& __restrict out) {
    const LightType light = lightIn;
    const Color lightIntensity = intensity;
    for (int i = 0; i < kShadingLanes; ++i) {
        LightSample l = sampleLight<Attenuated>(light, s, i);
        float nx = s.normalX[i], ny = s.normalY[i], nz = s.normalZ[i];
        float vx = s.toViewerX[i], vy = s.toViewerY[i], vz = s.toViewerZ[i];
        float cosIncidence = nx * l.toLightX + ny * l.toLightY + nz * l.toLightZ;  // N.L
        // Phong: V.R with R = 2 (N.L) N - L (§IV.C-iv).
        float twoCos = 2.0f * cosIncidence;
        float viewDotMirror = vx * (twoCos * nx - l.toLightX) +
                              vy * (twoCos * ny - l.toLightY) +
                              vz * (twoCos * nz - l.toLightZ);
        // Halfway: N.H with H = (L + V) / |L + V|.
        float hx = l.toLightX + vx, hy = l.toLightY + vy, hz = l.toLightZ + vz;
        float halfLength = std::sqrt(hx * hx + hy * hy + hz * hz);
        float normalDotHalf = halfLength > 0.0f
                                  ? (nx * hx + ny * hy + nz * hz) / halfLength
                                  : 0.0f;
        float cosine = s.halfway[i] ? normalDotHalf : viewDotMirror;
        float specular = cosine > 0.0f ? powUnit(std::min(cosine, 1.0f), s.shininess[i])
                                       : 0.0f;
        bool lit = cosIncidence > 0.0f && l.attenuation > 0.0f;
        float scale = lit ? l.attenuation : 0.0f;
        float diffuse = lit ? cosIncidence : 0.0f;
        out.r[i] += scale * lightIntensity.r * (s.diffuseR[i] * diffuse + s.specularR[i] * specular);
        out.g[i] += scale * lightIntensity.g * (s.diffuseG[i] * diffuse + s.specularG[i] * specular);
        out.b[i] += scale * lightIntensity.b * (s.diffuseB[i] * diffuse + s.specularB[i] * specular);
    }
}

// A point or spot light's loop: without the attenuation arithmetic where the light has
// none, or where the path is compiled without it.
template <uint32_t Features, typename LightType>
void addPositionedLight(const LightType& light, const Attenuation& attenuation,
                        const Color& intensity, const ShadingLanes& s, ColorLanes& out) {
    if (compiledWith(Features, kRadialAttenuation) && !attenuation.isNone()) {
        addLight<LightType, true>(light, intensity, s, out);
    } else {
        addLight<LightType, false>(light, intensity, s, out);
    }
}

}  // namespace

template <uint32_t Features>
void shadeLanes(const ShadingLanes& lanes, const LightingEnvironment& environment,
                ColorLanes& intensity) {
    for (int i = 0; i < kShadingLanes; ++i) {
        intensity.r[i] = lanes.ambientR[i];  // k_a I_a + I_emiss, folded in by set()
        intensity.g[i] = lanes.ambientG[i];
        intensity.b[i] = lanes.ambientB[i];
    }
    for (const Light& light : environment.lights) {
        if (const auto* point = std::get_if<PointLight>(&light)) {
            addPositionedLight<Features>(PositionedLight{point->position, point->attenuation},
                                         point->attenuation, point->intensity, lanes, intensity);
        } else if (const auto* spot = std::get_if<SpotLight>(&light)) {
            PositionedLight positioned{spot->position, spot->attenuation};
            if constexpr (compiledWith(Features, kSpotCones)) {
                addPositionedLight<Features>(
                    Spot{positioned, spot->axis, spot->cosCutoff, spot->angularExponent},
                    spot->attenuation, spot->intensity, lanes, intensity);
            } else {  // the cone left out: lit as a point light
                addPositionedLight<Features>(positioned, spot->attenuation, spot->intensity,
                                             lanes, intensity);
            }
        } else {
            const auto& directional = std::get<DirectionalLight>(light);
            addLight<Directional, false>(Directional{directional.direction},
                                         directional.intensity, lanes, intensity);
        }
    }
}

template void shadeLanes<0>(const ShadingLanes&, const LightingEnvironment&, ColorLanes&);
template void shadeLanes<kSpotCones>(const ShadingLanes&, const LightingEnvironment&,
                                     ColorLanes&);
template void shadeLanes<kRadialAttenuation>(const ShadingLanes&, const LightingEnvironment&,
                                             ColorLanes&);
template void shadeLanes<kLightModelFeatures>(const ShadingLanes&, const LightingEnvironment&,
                                              ColorLanes&);

}  // namespace illum
