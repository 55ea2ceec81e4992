#include "engine/shading/phong_lanes.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <type_traits>

#include "engine/core/compiled_features.h"
#include "engine/core/vectorize.h"
#include "engine/math/fast_pow.h"

namespace illum {

void ShadingLanes::set(int lane, const ShadingPoint& point,
                       const LightingEnvironment& environment) {
    positionX[lane] = point.position.x;
    positionY[lane] = point.position.y;
    positionZ[lane] = point.position.z;
    normalX[lane] = point.normal.x;
    normalY[lane] = point.normal.y;
    normalZ[lane] = point.normal.z;
    toViewerX[lane] = point.toViewer.x;
    toViewerY[lane] = point.toViewer.y;
    toViewerZ[lane] = point.toViewer.z;
    const Material& m = *point.material;
    setMaterial(lane, m, m.ambient, m.diffuse, m.specular, m.shininess, m.emission,
                environment);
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
        halfway.push_back(usesHalfway(m, environment));
    }
}

namespace {

ILLUM_VECTOR_BODY void setMaterialsLoop(ShadingLanes& lanes, const MaterialTable& table,
                                        const uint32_t* materialIds) {
    bool oneMaterial = true;
    for (int i = 1; i < kShadingLanes; ++i)
        oneMaterial &= materialIds[i] == materialIds[0];
    if (oneMaterial) {  // most packets: each coefficient broadcast, 11 loads in all
        uint32_t id = materialIds[0];
        const float ar = table.ambientR[id], ag = table.ambientG[id],
                    ab = table.ambientB[id], dr = table.diffuseR[id],
                    dg = table.diffuseG[id], db = table.diffuseB[id],
                    sr = table.specularR[id], sg = table.specularG[id],
                    sb = table.specularB[id], n = table.shininess[id];
        const int h = table.halfway[id];
        for (int i = 0; i < kShadingLanes; ++i) {
            lanes.ambientR[i] = ar;
            lanes.ambientG[i] = ag;
            lanes.ambientB[i] = ab;
            lanes.diffuseR[i] = dr;
            lanes.diffuseG[i] = dg;
            lanes.diffuseB[i] = db;
            lanes.specularR[i] = sr;
            lanes.specularG[i] = sg;
            lanes.specularB[i] = sb;
            lanes.shininess[i] = n;
            lanes.halfway[i] = h;
        }
        return;
    }
    for (int i = 0; i < kShadingLanes; ++i) {
        uint32_t id = materialIds[i];
        lanes.ambientR[i] = table.ambientR[id];
        lanes.ambientG[i] = table.ambientG[id];
        lanes.ambientB[i] = table.ambientB[id];
        lanes.diffuseR[i] = table.diffuseR[id];
        lanes.diffuseG[i] = table.diffuseG[id];
        lanes.diffuseB[i] = table.diffuseB[id];
        lanes.specularR[i] = table.specularR[id];
        lanes.specularG[i] = table.specularG[id];
        lanes.specularB[i] = table.specularB[id];
        lanes.shininess[i] = table.shininess[id];
        lanes.halfway[i] = table.halfway[id];
    }
}

}  // namespace

namespace {

// `mine` where `in`, else `kept`, chosen by their bits: GCC vectorizes this, where it
// turns `in ? mine : kept` stored back in kept's place into a store it does not.
inline float chosen(bool in, float mine, float kept) {
    const uint32_t mask = 0u - uint32_t(in);
    return std::bit_cast<float>((std::bit_cast<uint32_t>(mine) & mask) |
                                (std::bit_cast<uint32_t>(kept) & ~mask));
}

ILLUM_VECTOR_BODY void setCoefficientLoop(ShadingLanes& lanes, const int* active,
                                          const float (&ambient)[3][kShadingLanes],
                                          const float (&diffuse)[3][kShadingLanes],
                                          const float (&specular)[3][kShadingLanes],
                                          const float* shininess,
                                          const float (&emission)[3][kShadingLanes],
                                          const Color& ambientIntensity, int halfway) {
    for (int i = 0; i < kShadingLanes; ++i) {
        const bool in = active[i] != 0;
        auto pick = [&](float mine, float kept) { return chosen(in, mine, kept); };
        lanes.ambientR[i] =
            pick(ambientTerm(ambient[0][i], ambientIntensity.r, emission[0][i]),
                 lanes.ambientR[i]);
        lanes.ambientG[i] =
            pick(ambientTerm(ambient[1][i], ambientIntensity.g, emission[1][i]),
                 lanes.ambientG[i]);
        lanes.ambientB[i] =
            pick(ambientTerm(ambient[2][i], ambientIntensity.b, emission[2][i]),
                 lanes.ambientB[i]);
        lanes.diffuseR[i] = pick(diffuse[0][i], lanes.diffuseR[i]);
        lanes.diffuseG[i] = pick(diffuse[1][i], lanes.diffuseG[i]);
        lanes.diffuseB[i] = pick(diffuse[2][i], lanes.diffuseB[i]);
        lanes.specularR[i] = pick(specular[0][i], lanes.specularR[i]);
        lanes.specularG[i] = pick(specular[1][i], lanes.specularG[i]);
        lanes.specularB[i] = pick(specular[2][i], lanes.specularB[i]);
        lanes.shininess[i] = pick(shininess[i], lanes.shininess[i]);
        const int mask = -int(in);
        lanes.halfway[i] = (halfway & mask) | (lanes.halfway[i] & ~mask);
    }
}

}  // namespace

void ShadingLanes::setMaterials(uint16_t lanes, const Material& material,
                                const float (&ambient)[3][kShadingLanes],
                                const float (&diffuse)[3][kShadingLanes],
                                const float (&specular)[3][kShadingLanes],
                                const float* shininess,
                                const float (&emission)[3][kShadingLanes],
                                const LightingEnvironment& environment) {
    alignas(64) int active[kShadingLanes];  // the mask as ints: the loop vectorizes
    for (int i = 0; i < kShadingLanes; ++i) active[i] = lanes >> i & 1;
    vectorized<&setCoefficientLoop>(*this, active, ambient, diffuse, specular, shininess,
                                    emission, environment.ambientIntensity,
                                    int(usesHalfway(material, environment)));
}

void ShadingLanes::setMaterials(const MaterialTable& table, const uint32_t* materialIds) {
    vectorized<&setMaterialsLoop>(*this, table, materialIds);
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

// One light over every lane: lights.h's sample and phong.h's addLightTerm, inlined into
// one loop the compiler vectorizes. __restrict and the local copies tell it that `out`
// overlaps no input. `Visible`: the light's arrival weighed per lane by `visibility`
// (else 1, without the multiplies).
template <typename Source, bool Attenuated, bool Visible>
ILLUM_VECTOR_BODY void addLight(const Source& sourceIn, const Color& intensity,
                                const ColorLanes* __restrict visibility,
                                const ShadingLanes& __restrict s,
                                ColorLanes& __restrict out) {
    const Source source = sourceIn;
    const Color lightIntensity = intensity;
    for (int i = 0; i < kShadingLanes; ++i) {
        LightSample l = sampleLight<Attenuated>(source, s.positionX[i], s.positionY[i],
                                                s.positionZ[i]);
        float arrivingR = lightIntensity.r, arrivingG = lightIntensity.g,
              arrivingB = lightIntensity.b;
        if constexpr (Visible) {
            arrivingR *= visibility->r[i];
            arrivingG *= visibility->g[i];
            arrivingB *= visibility->b[i];
        }
        addLightTerm(s.normalX[i], s.normalY[i], s.normalZ[i], s.toViewerX[i],
                     s.toViewerY[i], s.toViewerZ[i], l, s.diffuseR[i], s.diffuseG[i],
                     s.diffuseB[i], s.specularR[i], s.specularG[i], s.specularB[i],
                     s.shininess[i], s.halfway[i] != 0, arrivingR, arrivingG, arrivingB,
                     out.r[i], out.g[i], out.b[i]);
    }
}

template <typename Source, bool Attenuated>
void addLightVisible(const Source& source, const Color& intensity,
                     const ColorLanes* visibility, const ShadingLanes& s,
                     ColorLanes& out) {
    if (visibility) {
        vectorized<&addLight<Source, Attenuated, true>>(source, intensity, visibility, s,
                                                        out);
    } else {
        vectorized<&addLight<Source, Attenuated, false>>(source, intensity, nullptr, s,
                                                         out);
    }
}

// Sample k of a light with a shape at every lane: L and f_rad f_ang, and the intensity
// it brings with its visibility folded in (0 in a lane that takes fewer samples).
struct SampleLanes {
    alignas(64) float toLightX[kShadingLanes], toLightY[kShadingLanes],
        toLightZ[kShadingLanes], attenuation[kShadingLanes];
    ColorLanes arriving;
};

// One sample per lane, shaded as a one-sample light's (addLight): vectorized.
ILLUM_VECTOR_BODY void addLightSamples(const SampleLanes& __restrict samples,
                                       const ShadingLanes& __restrict s,
                                       ColorLanes& __restrict out) {
    for (int i = 0; i < kShadingLanes; ++i) {
        LightSample l{samples.toLightX[i], samples.toLightY[i], samples.toLightZ[i],
                      samples.attenuation[i]};
        addLightTerm(s.normalX[i], s.normalY[i], s.normalZ[i], s.toViewerX[i],
                     s.toViewerY[i], s.toViewerZ[i], l, s.diffuseR[i], s.diffuseG[i],
                     s.diffuseB[i], s.specularR[i], s.specularG[i], s.specularB[i],
                     s.shininess[i], s.halfway[i] != 0, samples.arriving.r[i],
                     samples.arriving.g[i], samples.arriving.b[i], out.r[i], out.g[i],
                     out.b[i]);
    }
}

// A light with a shape over every lane: sample k of each lane's own count (counts),
// from the light's block of visibility (null: fully visible). Each lane's per-point work
// (atPoint) is done once; for each k the lanes are sampled one at a time, then shaded
// in one vectorized loop.
template <typename Source>
void addSampledLight(const Source& source, const int (&counts)[kShadingLanes], int most,
                     const ColorLanes* visibility, const ShadingLanes& lanes,
                     ColorLanes& intensity) {
    decltype(atPoint(source, Vec3())) at[kShadingLanes];
    for (int i = 0; i < kShadingLanes; ++i)
        at[i] = atPoint(source,
                        Vec3(lanes.positionX[i], lanes.positionY[i], lanes.positionZ[i]));
    SampleLanes samples;
    for (int k = 0; k < most; ++k) {
        for (int i = 0; i < kShadingLanes; ++i) {
            IncidentLight incident{{0.0f, 1.0f, 0.0f, 0.0f}, Color(0.0f), std::nullopt};
            if (k < counts[i]) {
                incident = incidentLight<true>(source, at[i], k, counts[i]);
                if (visibility) {
                    const ColorLanes& seen = visibility[k];
                    incident.intensity *= Color(seen.r[i], seen.g[i], seen.b[i]);
                }
            }
            samples.toLightX[i] = incident.sample.toLightX;
            samples.toLightY[i] = incident.sample.toLightY;
            samples.toLightZ[i] = incident.sample.toLightZ;
            samples.attenuation[i] = incident.sample.attenuation;
            samples.arriving.r[i] = incident.intensity.r;
            samples.arriving.g[i] = incident.intensity.g;
            samples.arriving.b[i] = incident.intensity.b;
        }
        vectorized<&addLightSamples>(samples, lanes, intensity);
    }
}

}  // namespace

void shadeLanes(const ShadingLanes& lanes, const LightingEnvironment& environment,
                ColorLanes& intensity, LaneVisibility visibility) {
    for (int i = 0; i < kShadingLanes; ++i) {
        intensity.r[i] = lanes.ambientR[i];  // k_a I_a + I_emiss, folded in by set()
        intensity.g[i] = lanes.ambientG[i];
        intensity.b[i] = lanes.ambientB[i];
    }
    size_t block = 0;  // the light's first entry of `visibility`
    for (const Light& light : environment.lights) {
        const ColorLanes* seen = visibility.empty() ? nullptr : &visibility[block];
        const Color arriving = oneSampleIntensity(light);  // I_i
        forEachSource<compiledWith(kRadialAttenuation)>(
            light, [&](const auto& source, auto attenuated) {
                using Source = std::decay_t<decltype(source)>;
                constexpr bool kAttenuated = decltype(attenuated)::value;
                if constexpr (!Source::kOneSample) {
                    int counts[kShadingLanes];
                    int most = laneSampleCounts(light, lanes, counts);
                    block += size_t(most);
                    // Left out in a bench-only build without strips
                    // (compiled_features.h).
                    if constexpr (compiledWith(kStripLights))
                        addSampledLight(source, counts, most, seen, lanes, intensity);
                } else if constexpr (std::is_same_v<Source, SpotSource> &&
                                     !compiledWith(kSpotCones)) {
                    // The cone left out (a bench-only build): lit as a point light.
                    ++block;
                    addLightVisible<PointSource, kAttenuated>(
                        PointSource{source.position, source.attenuation}, arriving, seen,
                        lanes, intensity);
                } else {
                    ++block;
                    addLightVisible<Source, kAttenuated>(source, arriving, seen, lanes,
                                                         intensity);
                }
            });
    }
}

int laneSampleCounts(const Light& light, const ShadingLanes& lanes,
                     int (&counts)[kShadingLanes]) {
    if (hasOneSample(light)) {
        std::fill(counts, counts + kShadingLanes, 1);
        return 1;
    }
    int most = 0;
    for (int i = 0; i < kShadingLanes; ++i) {
        counts[i] = lightSampleCount(
            light, Vec3(lanes.positionX[i], lanes.positionY[i], lanes.positionZ[i]));
        most = std::max(most, counts[i]);
    }
    return most;
}

}  // namespace illum
