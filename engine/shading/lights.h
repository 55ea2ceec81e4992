#pragma once
// Lecture 07 §II: what each kind of light gives a surface point, in one place. Every
// light takes some number of samples at a point (lightSampleCount: 1 for point,
// directional and spot lights, more for a light with a shape), and its k-th sample
// (incidentLight) gives the unit direction L towards it, the attenuation f_rad f_ang,
// the intensity it carries and where its shadow ray ends (for a light with a shape,
// from what it works out once at the point, atPoint). The scalar core (phong.cpp),
// the lane core (phong_lanes.cpp) and the shadows (raycast/shadows.cpp) call the same
// inline functions, the lane core in loops the compiler vectorizes, so they have the
// same numerics by construction. A light kind added to the Light variant does not
// compile until forEachSource() below, and so every evaluation, handles it.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <optional>
#include <type_traits>
#include <variant>
#include <vector>

#include "engine/core/overloaded.h"
#include "engine/math/fast_pow.h"
#include "engine/math/robust.h"
#include "engine/math/sin_cos.h"
#include "engine/math/types.h"
#include "engine/scene/environment_map.h"
#include "engine/scene/light.h"
#include "engine/scene/mesh_lights.h"

namespace illum {

// The largest f_rad returned: 2^100 (about 1.27e30). Where 1 / (a0 + a1 d + a2 d^2) is
// larger (d -> 0 with a0 = 0, or a tiny a0) the true value can pass FLT_MAX, and an Inf
// f_rad would make an Inf (or, times a zero k, NaN) pixel. Clamped, the pixel is merely
// very bright, as it should look. docs/stability.md.
inline constexpr float kMaxRadialAttenuation = 0x1p100f;

// Lecture 07 §II.D: f_rad(d) = 1 / (a0 + a1 d + a2 d^2), d the light-to-point distance.
// Point and spot lights only; directional lights are not attenuated (f_rad = 1). Horner's
// form a0 + d (a1 + d a2) does not overflow d^2 when d a2 is small (d = 1e20 with
// a2 = 1e-30); a denominator that overflows gives 0, below FLT_MIN anyway. Branch-free,
// so that it vectorizes; a light without attenuation (a0 = 1, a1 = a2 = 0) gives 1.
[[gnu::always_inline]] inline float radialAttenuation(const Attenuation& a,
                                                      float distance) {
    float denominator = a.a0 + distance * (a.a1 + distance * a.a2);
    return 1.0f / std::max(denominator, 1.0f / kMaxRadialAttenuation);
}

// What a light gives one point: L, unit (0 where the light is on the point: unlit), and
// f_rad f_ang (0: unlit).
struct LightSample {
    float toLightX, toLightY, toLightZ;
    float attenuation;
};

// Lights prepared for evaluation, one struct per kind, with what the loops read (only
// that: a larger struct, copied into each loop, measurably slows them).
// kOneSample: one sample per point, the same arithmetic for every point, so that the
// lane core and the shadows evaluate it for 16 points in one vectorized loop; else the
// light has a shape, sampled at each point over it (incidentLight), one point at a time.
struct PointSource {
    Vec3 position;
    Attenuation attenuation;
    static constexpr bool kOneSample = PointLight::kOneSample;
};

struct DirectionalSource {
    Vec3 toLight;  // -direction: the way to the light
    static constexpr bool kOneSample = DirectionalLight::kOneSample;
};

struct SpotSource {
    Vec3 position;
    Attenuation attenuation;
    Vec3 axis;  // V_light, unit
    float cosCutoff, angularExponent;
    static constexpr bool kOneSample = SpotLight::kOneSample;
};

struct StripSource {
    const StripLight* strip;
    static constexpr bool kOneSample = StripLight::kOneSample;
};

struct QuadSource {
    const QuadLight* quad;
    Vec3 normal;  // edge1 x edge2, once per light
    float area;   // |normal|
    static constexpr bool kOneSample = QuadLight::kOneSample;
};

struct DiscSource {
    const DiscLight* disc;
    Vec3 tangent, bitangent;  // discAxes of its normal, once per light
    static constexpr bool kOneSample = DiscLight::kOneSample;
};

struct SphereSource {
    const SphereLight* sphere;
    static constexpr bool kOneSample = SphereLight::kOneSample;
};

struct MeshSource {
    const MeshLight* mesh;
    static constexpr bool kOneSample = MeshLight::kOneSample;
};

struct EnvironmentSource {
    const EnvironmentLight* sky;
    static constexpr bool kOneSample = EnvironmentLight::kOneSample;
    static constexpr bool kEndless = true;  // its samples are directions
};

// Whether a light with a shape's samples are directions, whose shadow rays have no end
// (an environment's: IncidentLight::end is none), rather than points.
template <typename Source>
inline constexpr bool kEndlessSamples = requires {
    Source::kEndless;
};

// The direction and distance to a light at `position` from (x, y, z), with f_rad
// (`Attenuated`; else 1 without arithmetic). The offset is first scaled by a power of
// two (exact) that brings its largest component into [1, 4), so that |offset|^2 neither
// overflows (a light 1e20 away: 1e40 > FLT_MAX) nor underflows for any float offset,
// all in float so that the loop keeps its full vector width. L = offset / |offset| by
// division: an axis-aligned offset gives exactly 1. A light on the point (offset 0)
// gives L = 0: unlit.
template <bool Attenuated>
[[gnu::always_inline]] inline LightSample sampleFrom(const Vec3& position,
                                                     const Attenuation& attenuation,
                                                     float x, float y, float z) {
    float dx = position.x - x, dy = position.y - y, dz = position.z - z;
    float largest = std::max(std::max(std::fabs(dx), std::fabs(dy)), std::fabs(dz));
    // largest's biased exponent e in [0, 255); scale = 2^(127 - e), kept a normal float.
    int32_t exponent = std::bit_cast<int32_t>(largest) >> 23;
    int32_t scaleExponent = std::clamp(254 - exponent, 1, 254);
    float scale = std::bit_cast<float>(scaleExponent << 23);
    float sx = dx * scale, sy = dy * scale, sz = dz * scale;
    float scaledLength = std::sqrt(sx * sx + sy * sy + sz * sz);
    float divisor = std::max(scaledLength, 1e-30f);
    float radial = 1.0f;
    if constexpr (Attenuated) {
        float unscale = std::bit_cast<float>((254 - scaleExponent) << 23);  // 1 / scale
        float length = std::min(scaledLength * unscale, 3.40282347e38f);
        radial = radialAttenuation(attenuation, length);
    }
    float present =
        scaledLength > 0.0f ? 1.0f : 0.0f;  // a product, as in the spot's cone
    return {sx / divisor, sy / divisor, sz / divisor, present * radial};
}

template <bool Attenuated>
[[gnu::always_inline]] inline LightSample sampleLight(const PointSource& light, float x,
                                                      float y, float z) {
    return sampleFrom<Attenuated>(light.position, light.attenuation, x, y, z);
}

template <bool>
[[gnu::always_inline]] inline LightSample sampleLight(const DirectionalSource& light,
                                                      float, float, float) {
    return {light.toLight.x, light.toLight.y, light.toLight.z, 1.0f};
}

// Lecture 07 §II.E-F: lit where V_obj . V_light = cos(alpha) >= cos(theta_e), V_obj = -L
// the direction from the light to the point; scaled by (V_obj . V_light)^a_e, which is 1
// for a_e = 0 even where the cosine is 0.
[[gnu::always_inline]] inline float angularAttenuation(const SpotSource& light,
                                                       float cosAlpha) {
    float angular = powUnit(std::clamp(cosAlpha, 0.0f, 1.0f), light.angularExponent);
    angular = std::max(angular, light.angularExponent == 0.0f ? 1.0f : 0.0f);
    // A product with 0 or 1, not a select: GCC does not vectorize `inside ? angular : 0`.
    float inside = cosAlpha >= light.cosCutoff ? 1.0f : 0.0f;
    return angular * inside;
}

template <bool Attenuated>
[[gnu::always_inline]] inline LightSample sampleLight(const SpotSource& light, float x,
                                                      float y, float z) {
    LightSample sample =
        sampleFrom<Attenuated>(light.position, light.attenuation, x, y, z);
    float cosAlpha = -(sample.toLightX * light.axis.x + sample.toLightY * light.axis.y +
                       sample.toLightZ * light.axis.z);
    sample.attenuation *= angularAttenuation(light, cosAlpha);
    return sample;
}

// f_ang for V_obj = `fromLight` (unit, from the light to the point).
inline float angularAttenuation(const SpotLight& spot, const Vec3& fromLight) {
    SpotSource source{spot.position, spot.attenuation, spot.axis, spot.cosCutoff,
                      spot.angularExponent};
    return angularAttenuation(source, glm::dot(fromLight, spot.axis));
}

// Calls visitor(source, attenuated) with the light's source and, as a
// std::bool_constant, whether it has radial attenuation to compute (a point or spot
// light with a0 = 1, a1 = a2 = 0 has none: the loops leave the arithmetic out, and give
// the same bytes; a light with a shape always computes it). `Radial` false leaves it
// out for every one-sample light (a bench-only build, compiled_features.h). One
// overload per kind, no generic case: a new kind is a compile error here.
template <bool Radial = true, typename Visitor>
void forEachSource(const Light& light, Visitor&& visitor) {
    auto positioned = [&](const auto& source, const Attenuation& attenuation) {
        if (Radial && !attenuation.isNone()) {
            visitor(source, std::true_type{});
        } else {
            visitor(source, std::false_type{});
        }
    };
    std::visit(
        Overloaded{
            [&](const PointLight& l) {
                positioned(PointSource{l.position, l.attenuation}, l.attenuation);
            },
            [&](const DirectionalLight& l) {
                visitor(DirectionalSource{-l.direction}, std::false_type{});
            },
            [&](const SpotLight& l) {
                positioned(SpotSource{l.position, l.attenuation, l.axis, l.cosCutoff,
                                      l.angularExponent},
                           l.attenuation);
            },
            [&](const StripLight& l) { visitor(StripSource{&l}, std::true_type{}); },
            [&](const QuadLight& l) {
                Vec3 normal = glm::cross(l.edge1, l.edge2);
                visitor(QuadSource{&l, normal, glm::length(normal)}, std::true_type{});
            },
            [&](const DiscLight& l) {
                DiscSource source{&l, {}, {}};
                discAxes(l.normal, source.tangent, source.bitangent);
                visitor(source, std::true_type{});
            },
            [&](const SphereLight& l) { visitor(SphereSource{&l}, std::true_type{}); },
            [&](const MeshLight& l) { visitor(MeshSource{&l}, std::true_type{}); },
            [&](const EnvironmentLight& l) {
                visitor(EnvironmentSource{&l}, std::true_type{});
            }},
        light);
}

// Beyond the chapter: a strip light (light.h) is integrated over its length, as the sum
// of `count` point sources, one per stratum of equal arc length. Sample k lies at arc
// length (k + u) l / count, with the offset u in [0, 1) hashed from the shading point's
// coordinates: deterministic at any thread count, and different from point to point, so
// that few samples give noise rather than bands. Each carries the intensity there times
// its stratum's length, I(s) l / count.
struct StripSample {
    Vec3 position;
    Color weight;
};

// A hash of the point's coordinates and k to [0, 1) (splitmix64's finalizer). The
// coordinates' lowest 8 mantissa bits are left out, so that a point moved by a few ulps
// (another CPU's rounding of the same hit) almost always keeps its offsets; 15 bits
// are still far finer than neighbouring pixels' points.
inline float stripOffset(const Vec3& point, uint32_t k) {
    auto bits = [](float f) {
        uint32_t u;
        std::memcpy(&u, &f, sizeof u);
        return uint64_t(u >> 8);
    };
    uint64_t h = bits(point.x) ^ (bits(point.y) << 21) ^ (bits(point.z) << 42) ^
                 (uint64_t(k) * 0x9E3779B97F4A7C15ull);
    h ^= h >> 30;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 27;
    h *= 0x94D049BB133111EBull;
    h ^= h >> 31;
    return float(h >> 40) * 0x1p-24f;  // 24 bits: below 1
}

inline StripSample stripSample(const StripLight& strip, int k, int count,
                               const Vec3& point) {
    const StripPath& path = *strip.path;
    double stratum = path.length() / double(count);
    StripPoint at =
        path.at((double(k) + double(stripOffset(point, uint32_t(k)))) * stratum);
    return {at.position, at.intensity * float(stratum)};
}

// "auto": the angle one stratum of the strip may subtend from the point for a relative
// error of at most about `errorTarget`, Delta(e) = 0.02 (e / 0.01)^(2/3) radians. The
// worst error falls as Delta^1.5 (0.095, 0.033, 0.012, 0.0034 at Delta = 0.16, 0.08,
// 0.04, 0.02 over points 0.01 to 30 from a straight strip, beside it and past its
// ends); the constant leaves a margin of 1.5 in Delta for the floor of
// bench/bench_strips.cpp. tests/shading/strip_light_test.cpp checks the targets.
inline double stripStratumAngle(float errorTarget) {
    return 0.02 * std::cbrt(std::pow(double(errorTarget) / 0.01, 2.0));
}

// The samples a strip takes at `point`: its `samples`, or, for "auto" (0), enough that
// no stratum subtends more than Delta(e) from it, n = l / (d Delta(e)) with d a lower
// bound on the distance to the strip: near points take more, far ones fewer; in
// [1, kMaxStripSamples].
inline int stripSampleCount(const StripLight& strip, const Vec3& point) {
    if (strip.samples > 0) return strip.samples;
    double distance = std::max(strip.path->distanceBound(point), 1e-30);
    double count =
        strip.path->length() / (distance * stripStratumAngle(strip.errorTarget));
    if (!(count < double(kMaxStripSamples))) return kMaxStripSamples;  // NaN too
    return std::max(1, int(std::ceil(count)));
}

// The k-th of a light's `count` samples at a point (the light interface; count from
// lightSampleCount): L and f_rad f_ang, the intensity it carries (I_i; a strip's
// I(s) l / n) and where its shadow ray ends (none: without end, a directional light).
struct IncidentLight {
    LightSample sample;
    Color intensity;
    std::optional<Vec3> end;
};

// Where a one-sample light's shadow rays end: its position; none for a directional
// light (infinitely far).
inline std::optional<Vec3> shadowEnd(const PointSource& light) { return light.position; }
inline std::optional<Vec3> shadowEnd(const DirectionalSource&) { return std::nullopt; }
inline std::optional<Vec3> shadowEnd(const SpotSource& light) { return light.position; }

// A one-sample light's count, 1; a light with a shape has an overload of its own.
template <typename Source>
inline int sampleCount(const Source&, const Vec3&) {
    static_assert(Source::kOneSample, "a light with a shape counts its own samples");
    return 1;
}

inline int sampleCount(const StripSource& light, const Vec3& point) {
    return stripSampleCount(*light.strip, point);
}

// What a light with a shape works out once at a shading point, before its samples
// (atPoint), which each incidentLight takes: the point, and for the kinds sampled on a
// lattice its shift there (latticeAt); a sphere adds its cone (SphereAtPoint). A strip's
// is the point alone: its offsets are hashed per sample.
inline Vec3 atPoint(const StripSource&, const Vec3& point) { return point; }

// A strip's sample k (stripSample): a point source there under the strip's attenuation.
template <bool>
[[gnu::always_inline]] inline IncidentLight incidentLight(const StripSource& light,
                                                          const Vec3& point, int k,
                                                          int count) {
    StripSample at = stripSample(*light.strip, k, count, point);
    return {sampleFrom<true>(at.position, light.strip->attenuation, point.x, point.y,
                             point.z),
            at.weight, at.position};
}

// Beyond the chapter: a quad light (light.h) is integrated over its area as the sum of
// `count` point sources. Sample k lies at (u, v) = ({k / n + s}, {k g / n + t}) of the
// parallelogram, a rank-1 lattice (g near n (1 - 1/phi), coprime to n: one sample in
// each of n equal strips along either edge) shifted by (s, t), hashed from the shading
// point's coordinates as a strip's offsets are. Each carries I (A / n) (N_e . w)^a_e,
// w the unit direction from it to the point.
inline uint32_t findLatticeGenerator(uint32_t count) {
    if (count <= 2) return 1;
    uint32_t g = std::max(1u, uint32_t(double(count) * 0.3819660112501051 + 0.5));
    while (std::gcd(g, count) != 1) ++g;
    return g;
}

// The generator, from a table of every count's up to kMaxStripSamples, found once.
inline uint32_t latticeGenerator(uint32_t count) {
    static const std::vector<uint16_t> generators = [] {
        std::vector<uint16_t> table(kMaxStripSamples + 1);
        for (uint32_t n = 0; n < table.size(); ++n)
            table[n] = uint16_t(findLatticeGenerator(n));
        return table;
    }();
    return count < generators.size() ? generators[count] : findLatticeGenerator(count);
}

// A shading point and the lattice's shift (s, t) there.
struct LatticeAtPoint {
    Vec3 point;
    glm::dvec2 shift;
};

inline LatticeAtPoint latticeAt(const Vec3& point) {
    return {point, {stripOffset(point, 0x51A7F00Du), stripOffset(point, 0x0DDBA11u)}};
}

// Sample k of `count` of the lattice shifted at.shift: (u, v) in [0, 1)^2.
[[gnu::always_inline]] inline glm::dvec2 latticePoint(int k, int count,
                                                      const LatticeAtPoint& at) {
    uint32_t n = uint32_t(count);
    double u = double(uint32_t(k)) / n + at.shift.x;
    // k g < 2^24 up to kMaxStripSamples: a 32-bit remainder, cheaper than a 64-bit one.
    uint32_t row = n <= uint32_t(kMaxStripSamples)
                       ? (uint32_t(k) * latticeGenerator(n)) % n
                       : uint32_t((uint64_t(uint32_t(k)) * latticeGenerator(n)) % n);
    double v = double(row) / n + at.shift.y;
    return {u - std::floor(u), v - std::floor(v)};
}

// An emitting surface's (N_e . w)^a_e for cosEmitted = N_e . w (0 behind it). a_e = 1,
// a Lambertian emitter and every light's default, is the cosine itself: exact, and
// without powUnit's arithmetic (a branch on the light's constant, always predicted).
[[gnu::always_inline]] inline float emitterFalloff(float cosEmitted, float exponent) {
    if (!(cosEmitted > 0.0f)) return 0.0f;
    float cosine = std::min(cosEmitted, 1.0f);
    return exponent == 1.0f ? cosine : powUnit(cosine, exponent);
}

// A point `at` of an emitting surface (a quad's, a disc's: `emitter`, with twoSided,
// exponent and attenuation) of intensity I and normal
// N_e = normal / normalLength, as one of `count` samples over its `area`, seen from
// `point`: a point source carrying I (A / n) (N_e . w)^a_e.
template <typename Emitter>
[[gnu::always_inline]] inline IncidentLight surfaceSample(
    const Emitter& emitter, const Color& intensity, const Vec3& at, const Vec3& normal,
    float normalLength, float area, int count, const Vec3& point) {
    LightSample sample =
        sampleFrom<true>(at, emitter.attenuation, point.x, point.y, point.z);
    // N_e . w, w = -L from the sample to the point.
    float cosEmitted = -(sample.toLightX * normal.x + sample.toLightY * normal.y +
                         sample.toLightZ * normal.z) /
                       std::max(normalLength, 1e-30f);
    if (emitter.twoSided) cosEmitted = std::fabs(cosEmitted);
    float emitted = emitterFalloff(cosEmitted, emitter.exponent);
    return {sample, intensity * (emitted * area / float(count)), at};
}

inline LatticeAtPoint atPoint(const QuadSource&, const Vec3& point) {
    return latticeAt(point);
}

// Sample k of `count` on the quad from the point.
template <bool>
[[gnu::always_inline]] inline IncidentLight incidentLight(const QuadSource& light,
                                                          const LatticeAtPoint& from,
                                                          int k, int count) {
    const QuadLight& quad = *light.quad;
    glm::dvec2 uv = latticePoint(k, count, from);
    Vec3 at = quad.corner + float(uv.x) * quad.edge1 + float(uv.y) * quad.edge2;
    return surfaceSample(quad, quad.intensity, at, light.normal, light.area, light.area,
                         count, from.point);
}

// A disc's (u, v) of the lattice mapped to the disc by Shirley and Chiu's concentric
// map, which keeps the strata's areas equal: sample k at center + R (a T + b B), T and B
// the disc's axes (discAxes). Its angle phi is pi/4 (b / a), or pi/2 - pi/4 (a / b),
// whose cosine and sine are the sine and cosine of pi/4 (a / b): sinCosSmall's range.
inline glm::dvec2 concentricDisc(glm::dvec2 uv) {
    double a = 2.0 * uv.x - 1.0, b = 2.0 * uv.y - 1.0;
    if (a == 0.0 && b == 0.0) return {0.0, 0.0};
    constexpr double kQuarterPi = 0.78539816339744831;
    bool alongA = std::abs(a) > std::abs(b);
    double r = alongA ? a : b;
    SinCos angle = sinCosSmall(kQuarterPi * ((alongA ? b : a) / r));
    return {r * (alongA ? angle.cos : angle.sin), r * (alongA ? angle.sin : angle.cos)};
}

inline LatticeAtPoint atPoint(const DiscSource&, const Vec3& point) {
    return latticeAt(point);
}

template <bool>
[[gnu::always_inline]] inline IncidentLight incidentLight(const DiscSource& light,
                                                          const LatticeAtPoint& from,
                                                          int k, int count) {
    const DiscLight& disc = *light.disc;
    const Vec3& point = from.point;
    glm::dvec2 ab = concentricDisc(latticePoint(k, count, from));
    Vec3 at = disc.center +
              disc.radius * (float(ab.x) * light.tangent + float(ab.y) * light.bitangent);
    float area = 3.14159265358979f * disc.radius * disc.radius;
    return surfaceSample(disc, disc.intensity, at, disc.normal, 1.0f, area, count, point);
}

// "auto" for a surface of `area` whose longest extent is `longest`, at least `distance`
// from the point: enough samples that a stratum subtends at most Delta(e)
// (stripStratumAngle, the strip's) from it, across and along, n = max(A / (d Delta)^2,
// longest / (d Delta)), in [1, kMaxStripSamples].
inline int surfaceSampleCount(double area, double longest, double distance,
                              float errorTarget) {
    double angle = std::max(distance, 1e-30) * stripStratumAngle(errorTarget);
    double count = std::max(area / (angle * angle), longest / angle);
    if (!(count < double(kMaxStripSamples))) return kMaxStripSamples;  // NaN too
    return std::max(1, int(std::ceil(count)));
}

inline int discSampleCount(const DiscLight& disc, const Vec3& point) {
    if (disc.samples > 0) return disc.samples;
    glm::dvec3 p(point), c(disc.center), n(disc.normal);
    double radius = disc.radius;
    double distance = std::max(std::abs(glm::dot(p - c, n)), glm::length(p - c) - radius);
    return surfaceSampleCount(3.14159265358979 * radius * radius, 2.0 * radius, distance,
                              disc.errorTarget);
}

inline int sampleCount(const DiscSource& light, const Vec3& point) {
    return discSampleCount(*light.disc, point);
}

// "auto" for a quad: enough samples that a stratum subtends at most Delta(e)
// (stripStratumAngle, the strip's) from the point, across and along: n = max(A /
// (d Delta)^2, longest side / (d Delta)), d a lower bound on the distance to the quad (to
// its plane, and to its bounding sphere); in [1, kMaxStripSamples]. Over
// tests/shading/quad_light_test.cpp's receivers the worst error is then 3 to 6 times
// below e (docs/area-lights.md); a larger angle, 0.14 (e / 0.1)^0.54, left it within
// 5% of e at e = 0.03 and 0.01: too close.
inline int quadSampleCount(const QuadLight& quad, const Vec3& point) {
    if (quad.samples > 0) return quad.samples;
    glm::dvec3 e1(quad.edge1), e2(quad.edge2), p(point), c(quad.corner);
    glm::dvec3 normal = glm::cross(e1, e2);
    double area = glm::length(normal);
    double radius = 0.5 * std::max(glm::length(e1 + e2), glm::length(e1 - e2));
    double toPlane = area > 0.0 ? std::abs(glm::dot(p - c, normal)) / area : 0.0;
    double toSphere = glm::length(p - (c + 0.5 * (e1 + e2))) - radius;
    return surfaceSampleCount(area, std::max(glm::length(e1), glm::length(e2)),
                              std::max(toPlane, toSphere), quad.errorTarget);
}

inline int sampleCount(const QuadSource& light, const Vec3& point) {
    return quadSampleCount(*light.quad, point);
}

// Beyond the chapter: a sphere light (light.h) is integrated over the cone of directions
// it fills from the point, of half-angle alpha (sin alpha = R / D, D the distance to its
// centre) and solid angle Omega = 2 pi (1 - cos alpha). Sample k is the direction w_k at
// (1 - cos theta, phi) = (u (1 - cos alpha), 2 pi v) about the axis to the centre, (u, v)
// the quad's lattice point; it meets the ball at the nearer crossing, t away. As dA =
// t^2 dw / (N_e . w), the sample carries I (N_e . w)^(a_e - 1) t^2 Omega / n: for a
// Lambertian emitter under f_rad = 1/d^2, I Omega / n. For a_e < 1 that weight grows
// without bound at the silhouette (N_e . w -> 0), so such a sphere is sampled by area
// over the cap the point sees instead, uniform in the cap's height (Archimedes), of
// area A = 2 pi R^2 (1 - R / D): each sample carries I (N_e . w)^a_e A / n, bounded. A
// point inside the ball is unlit.
struct SphereCone {
    glm::dvec3 axis;          // unit, towards the centre
    double distance;          // D > R
    double oneMinusCosAlpha;  // 1 - cos alpha, without cancellation for small alpha
};

// The cone the sphere fills from `point`; none inside it (D <= R).
inline std::optional<SphereCone> sphereCone(const SphereLight& sphere,
                                            const Vec3& point) {
    glm::dvec3 toCentre = glm::dvec3(sphere.center) - glm::dvec3(point);
    double distance = glm::length(toCentre), radius = sphere.radius;
    if (!(distance > radius)) return std::nullopt;
    double sine2 = (radius / distance) * (radius / distance);
    return SphereCone{toCentre / distance, distance,
                      sine2 / (1.0 + std::sqrt(std::max(0.0, 1.0 - sine2)))};
}

// The sphere at a shading point: the lattice's shift, its cone (none inside the ball)
// and the cone's axes (discAxes of its axis), once for all its samples there.
struct SphereAtPoint : LatticeAtPoint {
    std::optional<SphereCone> cone;
    glm::dvec3 tangent, bitangent;
};

inline SphereAtPoint atPoint(const SphereSource& light, const Vec3& point) {
    SphereAtPoint at{latticeAt(point), sphereCone(*light.sphere, point), {}, {}};
    if (at.cone) {
        Vec3 tangent, bitangent;
        discAxes(Vec3(at.cone->axis), tangent, bitangent);
        at.tangent = glm::dvec3(tangent);
        at.bitangent = glm::dvec3(bitangent);
    }
    return at;
}

template <bool>
[[gnu::always_inline]] inline IncidentLight incidentLight(const SphereSource& light,
                                                          const SphereAtPoint& from,
                                                          int k, int count) {
    const SphereLight& sphere = *light.sphere;
    const std::optional<SphereCone>& cone = from.cone;
    if (!cone) return {LightSample{0.0f, 0.0f, 0.0f, 0.0f}, Color(0.0f), sphere.center};
    constexpr double kPi = 3.14159265358979323846;
    const Vec3& point = from.point;
    glm::dvec2 uv = latticePoint(k, count, from);
    SinCos phi = sinCosOfTurns(uv.y);  // phi = 2 pi v
    glm::dvec3 around = phi.cos * from.tangent + phi.sin * from.bitangent;
    double radius = sphere.radius, distance = cone->distance;
    if (sphere.exponent < 1.0f) {  // by area over the visible cap
        double capHeight = (distance - radius) / distance;  // 1 - R / D
        double oneMinusZ = uv.x * capHeight;
        double sine = std::sqrt(std::max(0.0, oneMinusZ * (2.0 - oneMinusZ)));
        glm::dvec3 normal = -(1.0 - oneMinusZ) * cone->axis + sine * around;
        Vec3 at(glm::dvec3(sphere.center) + radius * normal);
        LightSample sample =
            sampleFrom<true>(at, sphere.attenuation, point.x, point.y, point.z);
        double cosEmitted = -(normal.x * sample.toLightX + normal.y * sample.toLightY +
                              normal.z * sample.toLightZ);
        double emitted = cosEmitted > 0.0 ? std::pow(std::min(cosEmitted, 1.0),
                                                     double(sphere.exponent))
                                          : 0.0;
        double area = 2.0 * kPi * radius * radius * capHeight;
        return {sample, sphere.intensity * float(emitted * area / count), at};
    }
    double oneMinusCos = uv.x * cone->oneMinusCosAlpha;
    double cosTheta = 1.0 - oneMinusCos;
    double sinTheta = std::sqrt(std::max(0.0, oneMinusCos * (2.0 - oneMinusCos)));
    glm::dvec3 direction = sinTheta * around + cosTheta * cone->axis;
    // The nearer root of t^2 - 2 D cos(theta) t + D^2 - R^2 = 0, as (D^2 - R^2) / the
    // farther's sum: no cancellation near the ball. N_e . w = sqrt(discriminant) / R.
    double root = std::sqrt(
        std::max(0.0, radius * radius - (distance * sinTheta) * (distance * sinTheta)));
    double t = (distance - radius) * (distance + radius) / (distance * cosTheta + root);
    Vec3 at(glm::dvec3(point) + t * direction);
    LightSample sample =
        sampleFrom<true>(at, sphere.attenuation, point.x, point.y, point.z);
    double emitted = sphere.exponent == 1.0f ? 1.0
                                             : std::pow(std::min(root / radius, 1.0),
                                                        double(sphere.exponent) - 1.0);
    double solidAngle = 2.0 * kPi * cone->oneMinusCosAlpha;
    return {sample, sphere.intensity * float(emitted * t * t * solidAngle / count), at};
}

// "auto": enough samples that a stratum of the cone subtends at most Delta(e)
// (stripStratumAngle, the strip's), across and along: n = max(Omega / Delta^2,
// 2 alpha / Delta), in [1, kMaxStripSamples]; 1 inside the ball.
inline int sphereSampleCount(const SphereLight& sphere, const Vec3& point) {
    if (sphere.samples > 0) return sphere.samples;
    std::optional<SphereCone> cone = sphereCone(sphere, point);
    if (!cone) return 1;
    double alpha = std::asin(std::min(1.0, double(sphere.radius) / cone->distance));
    double angle = stripStratumAngle(sphere.errorTarget);
    double solidAngle = 2.0 * 3.14159265358979323846 * cone->oneMinusCosAlpha;
    double count = std::max(solidAngle / (angle * angle), 2.0 * alpha / angle);
    if (!(count < double(kMaxStripSamples))) return kMaxStripSamples;  // NaN too
    return std::max(1, int(std::ceil(count)));
}

inline int sampleCount(const SphereSource& light, const Vec3& point) {
    return sphereSampleCount(*light.sphere, point);
}

// Beyond the chapter: a mesh light (light.h) is integrated over its triangles' area as
// the sum of `count` point sources. Sample k takes the quad's lattice point (u, v): u
// picks triangle i through the distribution of their power (scene/mesh_lights.h), with
// probability P_i, its share, and what is left of u, u', with v gives a point uniform
// over that triangle (barycentrics 1 - sqrt(u'), sqrt(u') (1 - v), sqrt(u') v). It
// carries I_i (N_e . w)^a_e A_i / (P_i n); the pick takes constant time, so a sample
// costs the same for any number of triangles. The triangles are the scene's own
// surfaces, which shadow rays meet, so the shadow ray ends just off the sampled one, on
// the point's side (offsetRayOrigin, by rayEpsilon, as a ray leaving it would start).
inline LatticeAtPoint atPoint(const MeshSource&, const Vec3& point) {
    return latticeAt(point);
}

template <bool>
[[gnu::always_inline]] inline IncidentLight incidentLight(const MeshSource& light,
                                                          const LatticeAtPoint& from,
                                                          int k, int count) {
    const MeshLight& mesh = *light.mesh;
    const EmittingTriangles& set = *mesh.triangles;
    const Vec3& point = from.point;
    glm::dvec2 uv = latticePoint(k, count, from);
    float u;
    uint32_t index = set.pick(uv.x, u);
    const EmittingTriangle& triangle = set.triangles[index];
    float root = std::sqrt(u), v = float(uv.y);
    Vec3 at = triangle.corner + (root * (1.0f - v)) * triangle.edge1 +
              (root * v) * triangle.edge2;
    LightSample sample =
        sampleFrom<true>(at, mesh.attenuation, point.x, point.y, point.z);
    Vec3 toPoint(-sample.toLightX, -sample.toLightY, -sample.toLightZ);
    float cosEmitted = glm::dot(toPoint, triangle.normal);  // N_e . w
    if (mesh.twoSided) cosEmitted = std::fabs(cosEmitted);
    float emitted = emitterFalloff(cosEmitted, mesh.exponent);
    return {sample,
            triangle.intensity * (emitted * triangle.areaOverChance / float(count)),
            offsetRayOrigin(at, triangle.normal, toPoint, rayEpsilon(at, point))};
}

// "auto" for a mesh light: as a surface of its total area whose extent is its bounds'
// diagonal, at the point's distance from those bounds (surfaceSampleCount).
inline int meshSampleCount(const MeshLight& mesh, const Vec3& point) {
    if (mesh.samples > 0) return mesh.samples;
    const EmittingTriangles& set = *mesh.triangles;
    glm::dvec3 lower(set.lower), upper(set.upper), p(point);
    double distance = glm::length(glm::max(glm::max(lower - p, p - upper), 0.0));
    return surfaceSampleCount(set.area, glm::length(upper - lower), distance,
                              mesh.errorTarget);
}

inline int sampleCount(const MeshSource& light, const Vec3& point) {
    return meshSampleCount(*light.mesh, point);
}

// Beyond the chapter: an environment light (light.h) of radiance L is integrated over the
// sphere of directions as `count` directional sources, sample k at the quad's lattice
// point (u, v) mapped to the sphere by area (Archimedes: y = 1 - 2u, phi = 2 pi v), each
// from 4 pi / n of solid angle. In the units of the other lights (I per unit area of a
// surface of radiance pi I) each carries I = (L / pi)(4 pi / n) = 4 L / n, and f = 1: a
// Lambert receiver open to the whole sky gets k_d L (the integral of N . w over the
// hemisphere is pi). Its shadow rays have no end. Directions below the receiver's
// horizon give nothing: the interface gives no normal to sample the hemisphere by.
inline LatticeAtPoint atPoint(const EnvironmentSource&, const Vec3& point) {
    return latticeAt(point);
}

template <bool>
[[gnu::always_inline]] inline IncidentLight incidentLight(const EnvironmentSource& light,
                                                          const LatticeAtPoint& from,
                                                          int k, int count) {
    glm::dvec2 uv = latticePoint(k, count, from);
    if (const EnvironmentMap* map = light.sky->map.get()) {
        // An image: the lattice point drawn through the map's tables, by power. The
        // sample stands for 1 / (density n) of solid angle: I = L / (pi density n).
        EnvironmentMap::Sample drawn = map->sample(uv.x, uv.y);
        LightSample sample{drawn.direction.x, drawn.direction.y, drawn.direction.z, 1.0f};
        if (!(drawn.density > 0.0)) return {sample, Color(0.0f), std::nullopt};
        constexpr double kPi = 3.14159265358979323846;
        return {sample, drawn.radiance * float(1.0 / (kPi * drawn.density * count)),
                std::nullopt};
    }
    double y = 1.0 - 2.0 * uv.x;
    double radius = std::sqrt(std::max(0.0, 1.0 - y * y));
    SinCos phi = sinCosOfTurns(uv.y);  // phi = 2 pi v
    LightSample sample{float(radius * phi.cos), float(y), float(radius * phi.sin), 1.0f};
    return {sample, light.sky->intensity * (4.0f / float(count)), std::nullopt};
}

// "auto": enough directions that each covers at most Delta(e)^2 of the hemisphere above
// a receiver (stripStratumAngle, the strip's), n = 4 pi / Delta^2 over the sphere, in
// [1, kMaxStripSamples]: the same at every point.
inline int environmentSampleCount(const EnvironmentLight& sky) {
    if (sky.samples > 0) return sky.samples;
    double angle = stripStratumAngle(sky.errorTarget);
    double count = 4.0 * 3.14159265358979323846 / (angle * angle);
    if (!(count < double(kMaxStripSamples))) return kMaxStripSamples;
    return std::max(1, int(std::ceil(count)));
}

inline int sampleCount(const EnvironmentSource& light, const Vec3&) {
    return environmentSampleCount(*light.sky);
}

// How many samples the light takes at `point`: 1 for the one-sample kinds.
inline int lightSampleCount(const Light& light, const Vec3& point) {
    int count = 1;
    forEachSource(light,
                  [&](const auto& source, auto) { count = sampleCount(source, point); });
    return count;
}

// I_i of a one-sample light (0 for a light with a shape, whose samples carry theirs).
inline Color oneSampleIntensity(const Light& light) {
    return std::visit(Overloaded{[](const PointLight& l) { return l.intensity; },
                                 [](const DirectionalLight& l) { return l.intensity; },
                                 [](const SpotLight& l) { return l.intensity; },
                                 [](const StripLight&) { return Color(0.0f); },
                                 [](const QuadLight&) { return Color(0.0f); },
                                 [](const DiscLight&) { return Color(0.0f); },
                                 [](const SphereLight&) { return Color(0.0f); },
                                 [](const MeshLight&) { return Color(0.0f); },
                                 [](const EnvironmentLight&) { return Color(0.0f); }},
                      light);
}

// Calls visit(k, incident) for each of the light's `count` samples at `point` (count
// from lightSampleCount), in order, its per-point work (atPoint) done once.
template <typename Visit>
void forEachSample(const Light& light, int count, const Vec3& point, Visit&& visit) {
    forEachSource(light, [&](const auto& source, auto attenuated) {
        constexpr bool kAttenuated = decltype(attenuated)::value;
        if constexpr (std::decay_t<decltype(source)>::kOneSample) {
            visit(0, IncidentLight{
                         sampleLight<kAttenuated>(source, point.x, point.y, point.z),
                         oneSampleIntensity(light), shadowEnd(source)});
        } else {
            auto at = atPoint(source, point);
            for (int k = 0; k < count; ++k)
                visit(k, incidentLight<kAttenuated>(source, at, k, count));
        }
    });
}

// The light's k-th of `count` samples at `point`, alone.
inline IncidentLight incidentLight(const Light& light, int k, int count,
                                   const Vec3& point) {
    IncidentLight incident{};
    forEachSource(light, [&](const auto& source, auto attenuated) {
        constexpr bool kAttenuated = decltype(attenuated)::value;
        if constexpr (std::decay_t<decltype(source)>::kOneSample) {
            incident = {sampleLight<kAttenuated>(source, point.x, point.y, point.z),
                        oneSampleIntensity(light), shadowEnd(source)};
        } else {
            incident =
                incidentLight<kAttenuated>(source, atPoint(source, point), k, count);
        }
    });
    return incident;
}

// Whether the light takes one sample at every point (point, directional and spot
// lights), rather than samples over a shape. A visit of constants, which inlines to a
// lookup: it is asked per packet.
inline bool hasOneSample(const Light& light) {
    return std::visit([](const auto& l) { return std::decay_t<decltype(l)>::kOneSample; },
                      light);
}

// The order in which both cores sum a scene's lights, and so the order of every
// visibility layout: the one-sample kinds first, then the lights with a shape, each in
// the scene's order. Fast Phong's interpolated light vectors are the first ones'.
inline std::vector<Light> lightsInEvaluationOrder(const std::vector<Light>& lights) {
    std::vector<Light> ordered;
    for (const Light& light : lights)
        if (hasOneSample(light)) ordered.push_back(light);
    for (const Light& light : lights)
        if (!hasOneSample(light)) ordered.push_back(light);
    return ordered;
}

// Whether the light's shadow rays are traced: its castShadows, else `shadows`
// (RenderSettings::shadows).
inline bool castsShadows(const Light& light, bool shadows) {
    return std::visit([&](const auto& l) { return l.castShadows.value_or(shadows); },
                      light);
}

}  // namespace illum
