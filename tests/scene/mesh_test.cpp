#include "engine/scene/mesh.h"

#include <gtest/gtest.h>

#include <cmath>

namespace illum {
namespace {

// Twice the triangle's area along its right-hand-rule normal.
Vec3 faceCross(const TriangleMesh& mesh, const glm::uvec3& t) {
    return glm::cross(mesh.positions[t.y] - mesh.positions[t.x],
                      mesh.positions[t.z] - mesh.positions[t.x]);
}

Vec3 faceCentroid(const TriangleMesh& mesh, const glm::uvec3& t) {
    return (mesh.positions[t.x] + mesh.positions[t.y] + mesh.positions[t.z]) / 3.0f;
}

void expectConsistentSizes(const TriangleMesh& mesh, uint32_t materialId) {
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    ASSERT_EQ(mesh.materialIds.size(), mesh.triangles.size());
    for (uint32_t id : mesh.materialIds) EXPECT_EQ(id, materialId);
    for (const glm::uvec3& t : mesh.triangles) {
        for (int corner = 0; corner < 3; ++corner)
            EXPECT_LT(t[corner], mesh.positions.size());
    }
}

// Every triangle of a convex mesh around `center` winds counter-clockwise seen from
// outside: its right-hand normal points away from the center.
void expectOutwardWinding(const TriangleMesh& mesh, Vec3 center) {
    for (const glm::uvec3& t : mesh.triangles) {
        Vec3 normal = faceCross(mesh, t);
        ASSERT_GT(glm::length(normal), 0.0f) << "degenerate triangle";
        EXPECT_GT(glm::dot(normal, faceCentroid(mesh, t) - center), 0.0f);
    }
}

void expectUnitNormals(const TriangleMesh& mesh) {
    for (const Vec3& n : mesh.normals) {
        ASSERT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
    }
}

TEST(TessellateSphere, VerticesLieOnTheRadiusWithOutwardUnitNormals) {
    const Vec3 center(1.0f, -2.0f, 3.0f);
    const float radius = 2.5f;
    for (int segments : {3, 4, 7, 32}) {
        TriangleMesh mesh = tessellateSphere(center, radius, segments, 5);
        expectConsistentSizes(mesh, 5);
        expectUnitNormals(mesh);
        for (size_t i = 0; i < mesh.positions.size(); ++i) {
            Vec3 offset = mesh.positions[i] - center;
            EXPECT_NEAR(glm::length(offset), radius, 1e-5f);
            EXPECT_GT(glm::dot(mesh.normals[i], offset / radius), 0.9999f);
        }
        expectOutwardWinding(mesh, center);
    }
}

TEST(TessellateSphere, HasOneVertexPerPoleAndTheExpectedCounts) {
    const int segments = 16, rings = 8;
    TriangleMesh mesh = tessellateSphere(Vec3(0.0f), 1.0f, segments, 0);
    EXPECT_EQ(mesh.positions.size(), size_t(2 + (rings - 1) * segments));
    EXPECT_EQ(mesh.triangleCount(), size_t(2 * segments * (rings - 1)));
    int poles = 0;
    for (const Vec3& n : mesh.normals) poles += std::abs(n.y) > 0.99999f ? 1 : 0;
    EXPECT_EQ(poles, 2);
}

TEST(TessellateSphere, AreaApproachesTheSphere) {
    TriangleMesh mesh = tessellateSphere(Vec3(0.0f), 1.0f, 256, 0);
    double area = 0.0;
    for (const glm::uvec3& t : mesh.triangles)
        area += 0.5 * glm::length(faceCross(mesh, t));
    EXPECT_NEAR(area, 4.0 * kPi, 4.0 * kPi * 1e-3);
}

TEST(MakeQuad, LiesInTheXzPlaneFacingUp) {
    TriangleMesh mesh = makeQuad(Vec2(4.0f, 2.0f), 3);
    expectConsistentSizes(mesh, 3);
    ASSERT_EQ(mesh.triangleCount(), 2u);
    for (const Vec3& p : mesh.positions) {
        EXPECT_FLOAT_EQ(p.y, 0.0f);
        EXPECT_FLOAT_EQ(std::abs(p.x), 2.0f);
        EXPECT_FLOAT_EQ(std::abs(p.z), 1.0f);
    }
    for (const Vec3& n : mesh.normals) EXPECT_EQ(n, Vec3(0, 1, 0));
    for (const glm::uvec3& t : mesh.triangles) {
        EXPECT_NEAR(glm::dot(glm::normalize(faceCross(mesh, t)), Vec3(0, 1, 0)), 1.0f,
                    1e-6f);
        EXPECT_FLOAT_EQ(glm::length(faceCross(mesh, t)), 8.0f);  // half of 4 x 2, doubled
    }
}

TEST(MakeBox, HasFlatOutwardFaces) {
    const Vec3 size(2.0f, 4.0f, 6.0f);
    TriangleMesh mesh = makeBox(size, 7);
    expectConsistentSizes(mesh, 7);
    EXPECT_EQ(mesh.positions.size(), 24u);  // 4 separate vertices per face
    EXPECT_EQ(mesh.triangleCount(), 12u);
    expectUnitNormals(mesh);
    expectOutwardWinding(mesh, Vec3(0.0f));
    for (const glm::uvec3& t : mesh.triangles) {
        Vec3 faceNormal = glm::normalize(faceCross(mesh, t));
        for (int corner = 0; corner < 3; ++corner) {
            EXPECT_NEAR(glm::dot(mesh.normals[t[corner]], faceNormal), 1.0f, 1e-6f);
        }
    }
    for (const Vec3& p : mesh.positions) EXPECT_EQ(glm::abs(p), 0.5f * size);
}

TEST(ComputeVertexNormals, AveragesTheFacesAroundAVertex) {
    // Two equal right triangles, normals +x and +y, share the edge 0-2.
    TriangleMesh mesh;
    mesh.positions = {Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 0, 0)};
    mesh.triangles = {glm::uvec3(0, 1, 2), glm::uvec3(0, 2, 3)};  // normals +x and +y
    mesh.materialIds = {0, 0};
    computeVertexNormals(mesh);
    ASSERT_EQ(mesh.normals.size(), 4u);
    EXPECT_NEAR(glm::distance(mesh.normals[0], glm::normalize(Vec3(1, 1, 0))), 0.0f,
                1e-6f);
    EXPECT_NEAR(glm::distance(mesh.normals[2], glm::normalize(Vec3(1, 1, 0))), 0.0f,
                1e-6f);
    EXPECT_NEAR(glm::distance(mesh.normals[1], Vec3(1, 0, 0)), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::distance(mesh.normals[3], Vec3(0, 1, 0)), 0.0f, 1e-6f);
}

TEST(ComputeVertexNormals, WeightsByArea) {
    // A big triangle with normal +z and a small one with normal +x share vertex 0.
    TriangleMesh mesh;
    mesh.positions = {Vec3(0, 0, 0), Vec3(3, 0, 0), Vec3(0, 3, 0), Vec3(0, 1, 0),
                      Vec3(0, 0, 1)};
    mesh.triangles = {glm::uvec3(0, 1, 2), glm::uvec3(0, 3, 4)};
    computeVertexNormals(mesh);
    EXPECT_NEAR(glm::distance(mesh.normals[0], glm::normalize(Vec3(1, 0, 9))), 0.0f,
                1e-6f);
}

TEST(ComputeVertexNormals, RecoversTheSphereNormals) {
    TriangleMesh mesh = tessellateSphere(Vec3(0.0f), 1.0f, 64, 0);
    TriangleMesh recomputed = mesh;
    computeVertexNormals(recomputed);
    for (size_t i = 0; i < mesh.normals.size(); ++i) {
        EXPECT_GT(glm::dot(mesh.normals[i], recomputed.normals[i]), 0.999f);
    }
}

TEST(ComputeVertexNormals, DegenerateAndUnusedVerticesGetPlusZ) {
    TriangleMesh mesh;
    mesh.positions = {Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2), Vec3(5, 5, 5)};
    mesh.triangles = {glm::uvec3(0, 1, 2)};  // collinear: zero area
    computeVertexNormals(mesh);
    ASSERT_EQ(mesh.normals.size(), 4u);
    for (const Vec3& n : mesh.normals) EXPECT_EQ(n, Vec3(0, 0, 1));
}

}  // namespace
}  // namespace illum
