#include "engine/raycast/triangle_records.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace illum {

namespace {

// Spreads the low 10 bits of v so that two zero bits separate each.
uint32_t spreadBits(uint32_t v) {
    v &= 0x3ff;
    v = (v | (v << 16)) & 0x030000ff;
    v = (v | (v << 8)) & 0x0300f00f;
    v = (v | (v << 4)) & 0x030c30c3;
    v = (v | (v << 2)) & 0x09249249;
    return v;
}

}  // namespace

std::vector<uint32_t> mortonOrder(const TriangleMesh& mesh) {
    Vec3 lower(std::numeric_limits<float>::max()), upper(-std::numeric_limits<float>::max());
    for (const Vec3& p : mesh.positions) {
        lower = glm::min(lower, p);
        upper = glm::max(upper, p);
    }
    Vec3 extent = glm::max(upper - lower, Vec3(1e-30f));
    std::vector<std::pair<uint32_t, uint32_t>> keyed(mesh.triangles.size());
    for (size_t i = 0; i < mesh.triangles.size(); ++i) {
        const glm::uvec3& t = mesh.triangles[i];
        Vec3 centroid = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0f;
        Vec3 cell = glm::clamp((centroid - lower) / extent, 0.0f, 1.0f) * 1023.0f;
        uint32_t code = spreadBits(uint32_t(cell.x)) | spreadBits(uint32_t(cell.y)) << 1 |
                        spreadBits(uint32_t(cell.z)) << 2;
        keyed[i] = {code, uint32_t(i)};
    }
    std::sort(keyed.begin(), keyed.end());  // ties by index: deterministic
    std::vector<uint32_t> order(keyed.size());
    for (size_t i = 0; i < keyed.size(); ++i) order[i] = keyed[i].second;
    return order;
}

ShadingMesh makeShadingMesh(const TriangleMesh& mesh, const std::vector<uint32_t>& order) {
    ShadingMesh shading{&mesh, std::vector<TriangleRecord>(order.size())};
    for (size_t i = 0; i < order.size(); ++i) {
        const glm::uvec3& t = mesh.triangles[order[i]];
        shading.records[i] = TriangleRecord{
            t, mesh.materialIds[order[i]],
            {mesh.normals[t[0]], mesh.normals[t[1]], mesh.normals[t[2]]}};
    }
    return shading;
}

}  // namespace illum
