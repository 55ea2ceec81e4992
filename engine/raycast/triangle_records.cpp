#include "engine/raycast/triangle_records.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <limits>

#include "engine/math/morton.h"

namespace illum {

std::vector<uint32_t> mortonOrder(const TriangleMesh& mesh) {
    Vec3 lower(std::numeric_limits<float>::max()),
        upper(-std::numeric_limits<float>::max());
    for (const Vec3& p : mesh.positions) {
        lower = glm::min(lower, p);
        upper = glm::max(upper, p);
    }
    Vec3 extent = glm::max(upper - lower, Vec3(1e-30f));
    // (code << 32 | index): unique keys, so any sort gives the same order.
    std::vector<uint64_t> keyed(mesh.triangles.size());
    tbb::parallel_for(size_t(0), keyed.size(), [&](size_t i) {
        const glm::uvec3& t = mesh.triangles[i];
        Vec3 centroid =
            (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0f;
        keyed[i] = uint64_t(mortonCode(centroid, lower, extent)) << 32 | uint64_t(i);
    });
    tbb::parallel_sort(keyed.begin(), keyed.end());
    std::vector<uint32_t> order(keyed.size());
    for (size_t i = 0; i < keyed.size(); ++i) order[i] = uint32_t(keyed[i]);
    return order;
}

ShadingMesh makeShadingMesh(const TriangleMesh& mesh, const std::vector<uint32_t>& order,
                            uint32_t firstTriangleId,
                            const std::vector<uint8_t>& thinSheets) {
    ShadingMesh shading{&mesh, {}};
    shading.records.resize(order.size());
    tbb::parallel_for(size_t(0), order.size(), [&](size_t i) {
        const glm::uvec3& t = mesh.triangles[order[i]];
        shading.records[i] =
            TriangleRecord{t,
                           mesh.materialIds[order[i]],
                           {mesh.normals[t[0]], mesh.normals[t[1]], mesh.normals[t[2]]},
                           firstTriangleId + order[i],
                           thinSheets.empty() ? 0u : thinSheets[order[i]]};
    });
    return shading;
}

void setTriangleUvs(ShadingMesh& shading) {
    const TriangleMesh& mesh = *shading.mesh;
    if (mesh.uvSets.empty() || mesh.uvSets[0].empty()) return;
    const std::vector<Vec2>& set = mesh.uvSets[0];
    shading.uvs.resize(shading.records.size());
    tbb::parallel_for(size_t(0), shading.records.size(), [&](size_t i) {
        const glm::uvec3& t = shading.records[i].vertices;
        shading.uvs[i] = TriangleUvs{{set[t[0]], set[t[1]], set[t[2]]}};
    });
}

void appendTriangleEdges(const ShadingMesh& shading, EdgeArray& edges) {
    size_t first = edges.size();
    edges.resize(first + shading.records.size());
    const std::vector<Vec3>& positions = shading.mesh->positions;
    tbb::parallel_for(size_t(0), shading.records.size(), [&](size_t i) {
        const glm::uvec3& t = shading.records[i].vertices;
        const Vec3& p0 = positions[t[0]];
        edges[first + i] = TriangleEdges{p0, positions[t[1]] - p0, positions[t[2]] - p0};
    });
}

}  // namespace illum
