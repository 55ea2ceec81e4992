#pragma once
// Mesh lights (light.h's MeshLight): the triangles of objects whose material emits light,
// gathered from a scene's meshes and prepared for sampling in proportion to power.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/math/guide_table.h"
#include "engine/math/types.h"
#include "engine/scene/light.h"
#include "engine/scene/material.h"

namespace illum {

struct Scene;
struct RenderSettings;

// One emitting triangle: corner p0 and edges e1 = p1 - p0, e2 = p2 - p0 (its normal
// along e1 x e2), and I = emission / pi per unit area. `normal` (unit) and
// `areaOverChance` (A_i / P_i, P_i its chance of being picked) are set by
// emittingTriangles: a sample reads them instead of computing them (64 bytes, one cache
// line).
struct EmittingTriangle {
    Vec3 corner, edge1, edge2;
    Color intensity;
    Vec3 normal{0.0f};
    float areaOverChance = 0.0f;
};

// A mesh light's triangles in the order of a Morton curve through their centroids, and
// the cumulative distribution of their power, A_i (I_i's mean over r, g, b): u in [0, 1)
// picks triangle i where cumulative[i] <= u < cumulative[i + 1], so with probability
// its share of the power, and neighbouring u pick neighbouring triangles: the
// stratification of u survives the pick, which searches only between two entries of
// the guide table (math/guide_table.h): constant time, whatever the number of
// triangles.
struct EmittingTriangles {
    std::vector<EmittingTriangle> triangles;
    std::vector<double> cumulative;    // n + 1: 0, ..., 1
    std::vector<double> inverseShare;  // n: 1 / (cumulative[i + 1] - cumulative[i])
    std::vector<uint32_t> guide;       // n + 1: guideTable
    double area = 0.0;                 // their total area
    Vec3 lower{0.0f}, upper{0.0f};     // their bounds

    // The triangle u picks, and where u falls within its share, in [0, 1].
    uint32_t pick(double u, float& within) const {
        uint32_t i =
            uint32_t(findInterval(cumulative.data(), triangles.size(), guide.data(), u));
        within = std::clamp(float((u - cumulative[i]) * inverseShare[i]), 0.0f, 1.0f);
        return i;
    }
    // Triangle i's probability of being picked.
    double chance(uint32_t i) const { return cumulative[i + 1] - cumulative[i]; }
};

// The triangles in Morton order, with their distribution (none with zero area or zero
// emission).
EmittingTriangles emittingTriangles(std::vector<EmittingTriangle> triangles);

// Whether surfaces of `material` light the scene: its emitsLight, else
// `settings.emissiveLights`, and only with an emission above 0.
bool emitsLight(const Material& material, const RenderSettings& settings);

// Replaces the scene's mesh lights by one per mesh with emitting triangles (emitsLight),
// after its other lights, under the settings' light samples and error target. Every
// reader calls it once the meshes are read, and so does render.emissiveLights when set.
void syncMeshLights(Scene& scene);

}  // namespace illum
