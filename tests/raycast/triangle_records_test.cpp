#include "engine/raycast/triangle_records.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace illum {
namespace {

TEST(TriangleRecords, MortonOrderIsAPermutationAndRecordsCopyTheTriangles) {
    TriangleMesh mesh = tessellateSphere(Vec3(1, 2, 3), 2.0f, 24, 0);
    for (size_t i = 0; i < mesh.materialIds.size(); ++i)
        mesh.materialIds[i] = uint32_t(i % 5);
    std::vector<uint32_t> order = mortonOrder(mesh);
    ASSERT_EQ(order.size(), mesh.triangleCount());
    std::vector<uint32_t> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (size_t i = 0; i < sorted.size(); ++i) EXPECT_EQ(sorted[i], i);

    ShadingMesh shading = makeShadingMesh(mesh, order);
    EXPECT_EQ(sizeof(TriangleRecord), 64u);
    for (size_t i = 0; i < order.size(); ++i) {
        const TriangleRecord& record = shading.records[i];
        EXPECT_EQ(record.vertices, mesh.triangles[order[i]]);
        EXPECT_EQ(record.materialId, mesh.materialIds[order[i]]);
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(record.normals[c], mesh.normals[record.vertices[c]]);
    }
}

}  // namespace
}  // namespace illum
