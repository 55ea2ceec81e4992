#pragma once
// The shading core: Lecture 07 §IV, with the notes' slips corrected: ambient is
// k_a I_a (not k_d I_a), the halfway term is (N.H)^n_s with H = (L + V) / |L + V|.
// Plain functions of plain values, called by the ray-cast and raster paths alike. The
// scalar shade() here and shadeLanes() (phong_lanes.h) share lights.h for each light and
// addLightTerm() below for what it adds, so they compute the same numbers.

#include <algorithm>
#include <memory>
#include <span>
#include <vector>

#include "engine/math/fast_pow.h"
#include "engine/math/types.h"
#include "engine/scene/light.h"
#include "engine/scene/material.h"
#include "engine/shading/lights.h"
#include "engine/shading/shading_point.h"

namespace illum {

// Scene-wide inputs to shade(): the lights and I_a, and an optional specular override.
struct LightingEnvironment {
    std::span<const Light> lights;  // in the order they are summed (lightingOf)
    Color ambientIntensity{0.0f};   // I_a
    bool overrideSpecular = false;  // use `specular` instead of each material's form
    SpecularForm specular = SpecularForm::Phong;
    // What `lights` points into where lightingOf ordered them, shared by every copy.
    std::shared_ptr<const std::vector<Light>> ordered;

    SpecularForm formOf(const Material& material) const {
        return overrideSpecular ? specular : material.specularForm;
    }
    // The lights with one sample per point (hasOneSample): fast Phong's interpolated
    // light vectors are theirs.
    size_t lightVectorCount() const {
        return size_t(std::count_if(lights.begin(), lights.end(),
                                    [](const Light& l) { return hasOneSample(l); }));
    }
};

// Lecture 07 §IV.B: Lambert's cosine, N.L where positive, else 0.
inline float lambert(const Vec3& normal, const Vec3& toLight) {
    return std::max(glm::dot(normal, toLight), 0.0f);
}

// Lecture 07 §IV.C: the cosine of the specular term, V.R with R = 2 (N.L) N - L (Phong),
// or N.H with H = (L + V) / |L + V| (halfway; 0 where L = -V). Unit N, L, V.
[[gnu::always_inline]] inline float specularCosine(bool halfway, float nx, float ny,
                                                   float nz, float lx, float ly, float lz,
                                                   float vx, float vy, float vz) {
    if (halfway) {
        float hx = lx + vx, hy = ly + vy, hz = lz + vz;
        float halfLength = std::sqrt(hx * hx + hy * hy + hz * hz);
        return halfLength > 0.0f ? (nx * hx + ny * hy + nz * hz) / halfLength : 0.0f;
    }
    float twoCos = 2.0f * (nx * lx + ny * ly + nz * lz);
    return vx * (twoCos * nx - lx) + vy * (twoCos * ny - ly) + vz * (twoCos * nz - lz);
}

// Lecture 07 §IV.B-C, one light: adds f V I_i [k_d (N.L) + k_s cos^n_s] to (r, g, b),
// nothing where N.L <= 0 (a NaN N.L too: unlit) or f = 0. `arriving` is I_i times the
// light's visibility at the point (1 today: the chapter has no shadows), the one place a
// light's arrival is scaled. `withSpecular` false (only where k_s = 0) leaves out the
// specular cosine and its pow, which would add exactly 0. Plain floats, so that the
// lane core's loops inline it.
[[gnu::always_inline]] inline void addLightTerm(
    float nx, float ny, float nz, float vx, float vy, float vz, const LightSample& l,
    float kdR, float kdG, float kdB, float ksR, float ksG, float ksB, float shininess,
    bool halfway, float arrivingR, float arrivingG, float arrivingB, float& r, float& g,
    float& b, bool withSpecular = true) {
    float cosIncidence = nx * l.toLightX + ny * l.toLightY + nz * l.toLightZ;  // N.L
    float specular = 0.0f;
    if (withSpecular) {
        float cosine = specularCosine(halfway, nx, ny, nz, l.toLightX, l.toLightY,
                                      l.toLightZ, vx, vy, vz);
        specular = cosine > 0.0f ? powUnit(std::min(cosine, 1.0f), shininess) : 0.0f;
    }
    bool lit = cosIncidence > 0.0f && l.attenuation > 0.0f;
    float scale = lit ? l.attenuation : 0.0f;
    float diffuse = lit ? cosIncidence : 0.0f;
    r += scale * arrivingR * (kdR * diffuse + ksR * specular);
    g += scale * arrivingG * (kdG * diffuse + ksG * specular);
    b += scale * arrivingB * (kdB * diffuse + ksB * specular);
}

// Lecture 07 §IV.C: the specular factor, (V.R)^n_s (Phong) or (N.H)^n_s (halfway); 0
// where N.L <= 0 or the cosine is <= 0. As addLightTerm computes it.
float specularFactor(SpecularForm form, const Vec3& normal, const Vec3& toLight,
                     const Vec3& toViewer, float shininess);

// Per light sample at a point, the weight its arrival is multiplied by: an RGB
// visibility (shadows). In LightingEnvironment::lights order, each light's
// lightSampleCount(light, point) samples in order (one for a one-sample light). Empty:
// every light fully visible.
using LightVisibility = std::span<const Color>;

// Lecture 07 §IV.F with colour (§IV.G):
// I = k_a I_a + I_emiss + sum_i f_rad,i f_ang,i I_i [k_d (N.L_i) + k_s spec_i^n_s],
// where a light with a shape is the sum of its samples (lights.h's incidentLight).
Color shade(const ShadingPoint& point, const LightingEnvironment& environment,
            LightVisibility visibility = {});

// Fast Phong (Lecture 07 §IX.C-ii): what is computed at each vertex, per light, and
// interpolated across the triangle instead of being recomputed per pixel: L_i (unit at
// the vertex, renormalized after interpolating) then f_rad,i f_ang,i, as plain floats so
// that they are interpolated with the other corner values and read where they lie.
inline constexpr size_t kLightVectorFloats = 4;

// L_i and f_rad,i f_ang,i at `position` for every one-sample light, in
// environment.lights order: kLightVectorFloats floats per light at `out`.
void lightVectorsAt(const LightingEnvironment& environment, const Vec3& position,
                    float* out);

// The model of shade() from given vectors: N and V unit, `lightVectors` holding each
// one-sample light's interpolated L_i (renormalized here) and attenuation, laid out as
// lightVectorsAt() writes them. H_i = (L_i + V) / |L_i + V| and R_i follow from them,
// so interpolating L_i, V and N is interpolating H_i too. A light with a shape has no
// vector to interpolate (its samples' places depend on the point): it is sampled as
// Phong samples it, at the point itself (`at`), with N and the point's own V.
struct PointOnSurface {
    Vec3 position;
    Vec3 toViewer;  // V there, unit
};
Color shadeWithLightVectors(const Material& material,
                            const LightingEnvironment& environment, const Vec3& normal,
                            const Vec3& toViewer, const float* lightVectors,
                            const PointOnSurface& at, LightVisibility visibility = {});

}  // namespace illum
