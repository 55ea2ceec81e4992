#pragma once
// Lecture 07 §II: point, directional (infinitely distant) and spot lights.
// Directions are unit vectors in world space; intensities are linear RGB.

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "engine/core/overloaded.h"
#include "engine/math/sin_cos.h"
#include "engine/math/types.h"
#include "engine/scene/strip_path.h"
#include "engine/scene/texture.h"

namespace illum {

// Lecture 07 §II.D: f_rad(d) = 1 / (a0 + a1 d + a2 d^2); a0, a1, a2 >= 0, not all zero.
struct Attenuation {
    float a0 = 1.0f;
    float a1 = 0.0f;
    float a2 = 0.0f;

    bool isNone() const { return a0 == 1.0f && a1 == 0.0f && a2 == 0.0f; }
};

// castShadows: whether the light's shadow rays are traced; unset follows
// RenderSettings::shadows.
struct PointLight {
    Color intensity{1.0f};  // I_i
    Vec3 position{0.0f};
    Attenuation attenuation;
    std::optional<bool> castShadows;
    static constexpr bool kOneSample = true;  // one sample at every point (lights.h)
};

struct DirectionalLight {
    Color intensity{1.0f};              // I_i
    Vec3 direction{0.0f, -1.0f, 0.0f};  // unit, the way the light travels
    std::optional<bool> castShadows;
    static constexpr bool kOneSample = true;  // one sample at every point (lights.h)
};

// Lecture 07 §II.E-F: lit where V_obj . V_light = cos(alpha) >= cos(theta_e),
// scaled by (V_obj . V_light)^a_e.
struct SpotLight {
    Color intensity{1.0f};  // I_i
    Vec3 position{0.0f};
    Vec3 axis{0.0f, -1.0f, 0.0f};  // V_light, unit, the way the light points
    float cosCutoff = 0.0f;  // cos(theta_e), theta_e in [0, 180] degrees in the file
    float angularExponent = 0.0f;  // a_e >= 0
    Attenuation attenuation;
    std::optional<bool> castShadows;
    static constexpr bool kOneSample = true;  // one sample at every point (lights.h)
};

// Beyond the chapter's three kinds, §II.A's open question: a strip (neon) light, a tube
// of `radius` along the path through `points` (scene/strip_path.h), emitting
// `intensity` per unit length equally in all directions from its length. Radial
// attenuation applies to the distance from each point of the strip.
inline constexpr int kMaxStripSamples = 4096;  // a strip light's samples per point

struct StripLight {
    std::vector<Vec3> points;  // at least 2, not all equal
    StripCurve curve = StripCurve::Polyline;
    float radius = 0.005f;                      // > 0
    std::vector<Color> intensity{Color(1.0f)};  // one, or one per point
    Attenuation attenuation;
    int samples = 16;           // per shading point, stratified by arc length; 0: auto
    float errorTarget = 0.01f;  // for samples 0 (auto), in (0, 1)
    std::optional<bool> castShadows;
    static constexpr bool kOneSample = false;  // sampled over its shape (lights.h)
    // Prepared from points, curve and intensity (makeStripPath): shared, immutable.
    std::shared_ptr<const StripPath> path;
};

// The strip's path, prepared for sampling.
inline std::shared_ptr<const StripPath> makeStripPath(const StripLight& strip) {
    return std::make_shared<const StripPath>(strip.points, strip.curve, strip.intensity);
}

// What every emitting surface (a quad, a disc, a sphere) has alike.
struct SurfaceEmission {
    Color intensity{1.0f};  // per unit area along the emitter's normal
    Attenuation attenuation{0.0f, 0.0f, 1.0f};
    float exponent = 1.0f;      // a_e >= 0, on the emitter's normal
    int samples = 16;           // per shading point, stratified over the surface; 0: auto
    float errorTarget = 0.01f;  // for samples 0 (auto), in (0, 1)
    std::optional<bool> castShadows;
    static constexpr bool kOneSample = false;  // sampled over its shape (lights.h)
};

// Beyond the chapter, a light with a shape (§II.A: "position, color, direction,
// shape"): a parallelogram from `corner` along `edge1` and `edge2`, emitting on the side
// of edge1 x edge2 (both sides when `twoSided`). Each point of it is a source of
// `intensity` per unit area along its normal N_e, scaled by (N_e . w)^exponent in
// direction w: exponent 1 is a Lambertian emitter, of radiance `intensity`. A Lambert
// receiver gets k_d (integral of I (N_e . w)^a_e f_rad(d) (N . L) dA)
// (docs/area-lights.md). Radial attenuation applies to each point's distance; by default
// the inverse square.
struct QuadLight : SurfaceEmission {
    Vec3 corner{0.0f};
    Vec3 edge1{1.0f, 0.0f, 0.0f}, edge2{0.0f, 0.0f, 1.0f};  // edge1 x edge2 != 0
    bool twoSided = false;
};

// A disc light: the disc of `radius` about `center` in the plane of unit `normal`,
// emitting on the side of `normal` (both when `twoSided`), as a quad light does.
struct DiscLight : SurfaceEmission {
    Vec3 center{0.0f};
    Vec3 normal{0.0f, -1.0f, 0.0f};  // unit
    float radius = 0.5f;             // > 0
    bool twoSided = false;
};

// A disc's axes T and B (T x B = N), from its unit normal.
inline void discAxes(const Vec3& normal, Vec3& tangent, Vec3& bitangent) {
    Vec3 other =
        std::fabs(normal.x) < 0.9f ? Vec3(1.0f, 0.0f, 0.0f) : Vec3(0.0f, 1.0f, 0.0f);
    tangent = glm::normalize(glm::cross(normal, other));
    bitangent = glm::cross(normal, tangent);
}

// What camera rays see of a disc light, and what glTF export writes of it: a fan of
// kDiscFaceSegments triangles about its centre, whose outer vertices lie on the circle
// (the polygon's area is within 0.04% of the disc's). Rim point k of the fan, counter-
// clockwise about the normal from T (discAxes).
inline constexpr int kDiscFaceSegments = 128;
inline Vec3 discRimPoint(const DiscLight& disc, const Vec3& tangent,
                         const Vec3& bitangent, int k) {
    SinCos angle = sinCosOfTurns(double(k) / kDiscFaceSegments);
    return disc.center +
           disc.radius * (float(angle.cos) * tangent + float(angle.sin) * bitangent);
}

// A sphere light: the ball of `radius` about `center`, each point of its surface emitting
// along its outward normal as a quad's does (no back side: a point inside is unlit).
// Sampled over the solid angle it subtends (shading/lights.h).
struct SphereLight : SurfaceEmission {
    Vec3 center{0.0f};
    float radius = 0.5f;  // > 0
};

// A mesh light's triangles, prepared for sampling by power (scene/mesh_lights.h):
// shared, immutable.
struct EmittingTriangles;

// A mesh light: the triangles of one object whose material emits light
// (Material::emitsLight, render.emissiveLights), each point a Lambertian emitter of the
// radiance its material's emission gives, I = emission / pi per unit area, on both
// sides, as Blender's emission shader. Made from the meshes, never read from the file's
// lights (scene/mesh_lights.h's syncMeshLights); sampled by area in proportion to
// power (shading/lights.h).
struct MeshLight {
    std::string object;  // the emitting object's name, for messages
    Attenuation attenuation{0.0f, 0.0f, 1.0f};
    float exponent = 1.0f;      // a_e on each triangle's normal: Lambertian
    int samples = 16;           // per shading point, over all its triangles; 0: auto
    float errorTarget = 0.01f;  // for samples 0 (auto), in (0, 1)
    std::optional<bool> castShadows;
    bool twoSided = true;
    static constexpr bool kOneSample = false;  // sampled over its shape (lights.h)
    std::shared_ptr<const EmittingTriangles> triangles;
};

// An environment light: a sky of constant radiance `intensity` all around, infinitely
// far (no radial attenuation). Rays that miss everything see it (Scene::background
// becomes it); it lights each point from every direction its shadow rays find open,
// sampled over the sphere of directions (shading/lights.h): the visibility-weighted
// form of the ambient term. A Lambert receiver open to the whole sky reflects k_d times
// its radiance.
//
// With an `image` the radiance along w is `intensity` times the image at w's
// equirectangular (s, t) (scene/environment_map.h): it is lit and seen through a grid
// of `resolution` x resolution / 2 cells made from the image at render time
// (texture/environment_bake.h), sampled in proportion to each cell's power.
struct EnvironmentMap;
inline constexpr int kMaxEnvironmentResolution = 8192;

struct EnvironmentLight {
    Color intensity{1.0f};      // radiance, as seen; with an image, its factor
    int samples = 16;           // per shading point, stratified over directions; 0: auto
    float errorTarget = 0.01f;  // for samples 0 (auto), in (0, 1)
    std::optional<bool> castShadows;
    std::optional<TextureBinding> image;  // the sky's picture, equirectangular
    int resolution = 1024;                // cells around, 16..kMaxEnvironmentResolution
    std::shared_ptr<const EnvironmentMap> map;  // the image's grid, once baked
    static constexpr bool kOneSample = false;   // sampled over its shape (lights.h)
};

// Every kind of light, in one list (Scene::lights). A kind added here does not compile
// until shading/lights.h's forEachSource, and so both cores and the shadows, handle it.
using Light = std::variant<PointLight, DirectionalLight, SpotLight, StripLight, QuadLight,
                           DiscLight, SphereLight, MeshLight, EnvironmentLight>;

// Sets a light with a shape's samples per point (0: auto) and its error target for
// auto, where given; a one-sample light has neither. One case per kind.
inline void setShapeSampling(Light& light, std::optional<int> samples,
                             std::optional<float> errorTarget) {
    auto set = [&](auto& shaped) {
        if (samples) shaped.samples = *samples;
        if (errorTarget) shaped.errorTarget = *errorTarget;
    };
    std::visit(Overloaded{[](PointLight&) {}, [](DirectionalLight&) {}, [](SpotLight&) {},
                          [&](StripLight& strip) { set(strip); },
                          [&](QuadLight& quad) { set(quad); },
                          [&](DiscLight& disc) { set(disc); },
                          [&](SphereLight& sphere) { set(sphere); },
                          [&](MeshLight& mesh) { set(mesh); },
                          [&](EnvironmentLight& sky) { set(sky); }},
               light);
}

// The light's kind as the scene file names it ("point", "strip", ...), for messages.
inline const char* lightKindName(const Light& light) {
    return std::visit(Overloaded{[](const PointLight&) { return "point"; },
                                 [](const DirectionalLight&) { return "directional"; },
                                 [](const SpotLight&) { return "spot"; },
                                 [](const StripLight&) { return "strip"; },
                                 [](const QuadLight&) { return "quad"; },
                                 [](const DiscLight&) { return "disc"; },
                                 [](const SphereLight&) { return "sphere"; },
                                 [](const MeshLight&) { return "mesh"; },
                                 [](const EnvironmentLight&) { return "environment"; }},
                      light);
}

// Whether camera rays see the light (a strip's tube, a quad's face, a sphere's ball) as
// geometry of its own; a mesh light is seen as its object's surfaces, an environment as
// the background. One case per kind.
inline bool isVisibleLight(const Light& light) {
    return std::visit(Overloaded{[](const PointLight&) { return false; },
                                 [](const DirectionalLight&) { return false; },
                                 [](const SpotLight&) { return false; },
                                 [](const StripLight&) { return true; },
                                 [](const QuadLight&) { return true; },
                                 [](const DiscLight&) { return true; },
                                 [](const SphereLight&) { return true; },
                                 [](const MeshLight&) { return false; },
                                 [](const EnvironmentLight&) { return false; }},
                      light);
}

// The lights that camera rays see, in their order: the emitters Embree is given
// (raycast/embree_scene.cpp), geometry by geometry.
inline std::vector<const Light*> visibleLightsOf(const std::vector<Light>& lights) {
    std::vector<const Light*> seen;
    for (const Light& light : lights)
        if (isVisibleLight(light)) seen.push_back(&light);
    return seen;
}

// The strip lights among `lights`, in their order.
inline std::vector<const StripLight*> stripLightsOf(const std::vector<Light>& lights) {
    std::vector<const StripLight*> strips;
    for (const Light& light : lights)
        if (const auto* strip = std::get_if<StripLight>(&light)) strips.push_back(strip);
    return strips;
}

}  // namespace illum
