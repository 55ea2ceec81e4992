#include "engine/scene/mesh_lights.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "engine/math/morton.h"
#include "engine/scene/scene.h"

namespace illum {

namespace {

constexpr float kOneOverPi = 0.318309886183790672f;

double areaOf(const EmittingTriangle& triangle) {
    return 0.5 * glm::length(
                     glm::cross(glm::dvec3(triangle.edge1), glm::dvec3(triangle.edge2)));
}

double powerOf(const EmittingTriangle& triangle) {
    const Color& i = triangle.intensity;
    return areaOf(triangle) * (double(i.r) + double(i.g) + double(i.b)) / 3.0;
}

}  // namespace

EmittingTriangles emittingTriangles(std::vector<EmittingTriangle> triangles) {
    EmittingTriangles out;
    std::erase_if(triangles, [](const EmittingTriangle& t) {
        double power = powerOf(t);
        return !(power > 0.0) || !std::isfinite(power);
    });
    size_t n = triangles.size();
    if (n == 0) return out;
    out.lower = out.upper = triangles[0].corner;
    for (const EmittingTriangle& t : triangles) {
        for (Vec3 p : {t.corner, t.corner + t.edge1, t.corner + t.edge2}) {
            out.lower = glm::min(out.lower, p);
            out.upper = glm::max(out.upper, p);
        }
    }
    std::vector<std::pair<uint32_t, uint32_t>> order(n);          // (code, index)
    Vec3 extent = glm::max(out.upper - out.lower, Vec3(1e-30f));  // a flat mesh: 0 across
    for (size_t i = 0; i < n; ++i) {
        const EmittingTriangle& t = triangles[i];
        Vec3 centroid = t.corner + (t.edge1 + t.edge2) / 3.0f;
        order[i] = {mortonCode(centroid, out.lower, extent), uint32_t(i)};
    }
    std::sort(order.begin(), order.end());  // by code, then index: deterministic
    out.triangles.reserve(n);
    for (const auto& [code, index] : order) out.triangles.push_back(triangles[index]);

    std::vector<double> power(n);
    double total = 0.0;
    for (size_t i = 0; i < n; ++i) {
        power[i] = powerOf(out.triangles[i]);
        total += power[i];
        out.area += areaOf(out.triangles[i]);
    }
    out.cumulative.resize(n + 1);
    double sum = 0.0;
    for (size_t i = 0; i < n; ++i) {
        out.cumulative[i] = sum / total;
        sum += power[i];
    }
    out.cumulative[n] = 1.0;
    out.inverseShare.resize(n);
    for (size_t t = 0; t < n; ++t) {
        out.inverseShare[t] = 1.0 / out.chance(uint32_t(t));
        EmittingTriangle& triangle = out.triangles[t];
        glm::dvec3 normal =
            glm::cross(glm::dvec3(triangle.edge1), glm::dvec3(triangle.edge2));
        triangle.normal = Vec3(glm::normalize(normal));
        triangle.areaOverChance = float(areaOf(triangle) / out.chance(uint32_t(t)));
    }
    out.guide = guideTable(out.cumulative.data(), n);
    return out;
}

bool emitsLight(const Material& material, const RenderSettings& settings) {
    float largest =
        std::max({material.emission.r, material.emission.g, material.emission.b});
    return largest > 0.0f && material.emitsLight.value_or(settings.emissiveLights);
}

void syncMeshLights(Scene& scene) {
    std::erase_if(scene.lights, [](const Light& light) {
        return std::holds_alternative<MeshLight>(light);
    });
    std::vector<uint8_t> emitting(scene.materials.size());
    for (size_t m = 0; m < scene.materials.size(); ++m)
        emitting[m] = emitsLight(scene.materials[m], scene.settings);
    for (const TriangleMesh& mesh : scene.meshes) {
        std::vector<EmittingTriangle> triangles;
        for (size_t t = 0; t < mesh.triangles.size(); ++t) {
            uint32_t materialId = mesh.materialIds[t];
            if (materialId >= emitting.size() || !emitting[materialId]) continue;
            const glm::uvec3& index = mesh.triangles[t];
            Vec3 p0 = mesh.positions[index.x];
            triangles.push_back({p0, mesh.positions[index.y] - p0,
                                 mesh.positions[index.z] - p0,
                                 scene.materials[materialId].emission * kOneOverPi});
        }
        if (triangles.empty()) continue;
        auto prepared = std::make_shared<const EmittingTriangles>(
            emittingTriangles(std::move(triangles)));
        if (prepared->triangles.empty()) continue;
        MeshLight light;
        light.object = mesh.name;
        light.triangles = std::move(prepared);
        Light added = light;
        setShapeSampling(added, scene.settings.lightSamples,
                         scene.settings.lightErrorTarget);
        scene.lights.push_back(std::move(added));
    }
}

}  // namespace illum
