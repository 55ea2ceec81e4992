#include "engine/scene/mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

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

TEST(MakeCheckerboard, CellsAlternateFromTheMinusXMinusZCorner) {
    const Vec2 size(4.0f, 3.0f);
    const int nx = 5, nz = 4;
    TriangleMesh mesh = makeCheckerboard(size, glm::ivec2(nx, nz), 7, 9);
    ASSERT_EQ(mesh.triangleCount(), size_t(2 * nx * nz));
    ASSERT_EQ(mesh.positions.size(), size_t(4 * nx * nz));  // no vertex shared by cells
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    ASSERT_EQ(mesh.materialIds.size(), mesh.triangles.size());
    const Vec2 cellSize = size / Vec2(nx, nz);
    double area = 0.0;
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        const glm::uvec3& triangle = mesh.triangles[t];
        const int cell = int(t / 2), i = cell % nx, k = cell / nx;
        EXPECT_EQ(mesh.materialIds[t], (i + k) % 2 == 0 ? 7u : 9u)
            << "cell " << i << ", " << k;
        for (int corner = 0; corner < 3; ++corner) {
            EXPECT_GE(triangle[corner], uint32_t(4 * cell));
            EXPECT_LT(triangle[corner], uint32_t(4 * cell + 4));
        }
        // The triangle lies in cell (i, k), counted from the -x, -z corner.
        Vec3 centroid = faceCentroid(mesh, triangle);
        EXPECT_GT(centroid.x, -0.5f * size.x + float(i) * cellSize.x);
        EXPECT_LT(centroid.x, -0.5f * size.x + float(i + 1) * cellSize.x);
        EXPECT_GT(centroid.z, -0.5f * size.y + float(k) * cellSize.y);
        EXPECT_LT(centroid.z, -0.5f * size.y + float(k + 1) * cellSize.y);
        // Counter-clockwise seen from +y.
        Vec3 cross = faceCross(mesh, triangle);
        EXPECT_NEAR(glm::dot(glm::normalize(cross), Vec3(0, 1, 0)), 1.0f, 1e-6f);
        area += 0.5 * glm::length(cross);
    }
    EXPECT_NEAR(area, double(size.x * size.y), 1e-5);
    for (const Vec3& n : mesh.normals) EXPECT_EQ(n, Vec3(0, 1, 0));
    Vec3 lowest(1e30f), highest(-1e30f);
    for (const Vec3& p : mesh.positions) {
        lowest = glm::min(lowest, p);
        highest = glm::max(highest, p);
    }
    EXPECT_EQ(lowest, Vec3(-2.0f, 0.0f, -1.5f));  // bounds = size, centred
    EXPECT_EQ(highest, Vec3(2.0f, 0.0f, 1.5f));
}

TEST(MakeCheckerboard, OneCellIsTheQuad) {
    const Vec2 size(3.0f, 0.5f);
    TriangleMesh board = makeCheckerboard(size, glm::ivec2(1, 1), 4, 5);
    TriangleMesh quad = makeQuad(size, 4);
    EXPECT_EQ(board.positions, quad.positions);
    EXPECT_EQ(board.normals, quad.normals);
    EXPECT_EQ(board.triangles, quad.triangles);
    EXPECT_EQ(board.materialIds, quad.materialIds);
}

TEST(MakeCheckerboard, NeighbouringCellsShareTheirEdgesExactly) {
    TriangleMesh mesh = makeCheckerboard(Vec2(0.7f, 1.3f), glm::ivec2(7, 3), 0, 1);
    // Every corner of every cell is also a corner of each cell touching it: the set of
    // distinct x (and z) values is exactly nx + 1 (nz + 1), so there are no cracks.
    std::vector<float> xs, zs;
    for (const Vec3& p : mesh.positions) {
        if (std::find(xs.begin(), xs.end(), p.x) == xs.end()) xs.push_back(p.x);
        if (std::find(zs.begin(), zs.end(), p.z) == zs.end()) zs.push_back(p.z);
    }
    EXPECT_EQ(xs.size(), 8u);
    EXPECT_EQ(zs.size(), 4u);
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

// A mesh that is all one value of closedSurfaces().
bool allClosed(const TriangleMesh& mesh) {
    std::vector<uint8_t> closed = closedSurfaces(mesh);
    return std::all_of(closed.begin(), closed.end(), [](uint8_t c) { return c == 1; });
}
bool allOpen(const TriangleMesh& mesh) {
    std::vector<uint8_t> closed = closedSurfaces(mesh);
    return std::all_of(closed.begin(), closed.end(), [](uint8_t c) { return c == 0; });
}

// Two meshes as one, as an OBJ file with several objects is.
TriangleMesh merged(TriangleMesh a, const TriangleMesh& b) {
    uint32_t offset = uint32_t(a.positions.size());
    a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
    a.normals.insert(a.normals.end(), b.normals.begin(), b.normals.end());
    for (glm::uvec3 t : b.triangles) a.triangles.push_back(t + glm::uvec3(offset));
    a.materialIds.insert(a.materialIds.end(), b.materialIds.begin(), b.materialIds.end());
    return a;
}

TEST(ClosedSurfaces, BoxesAndSpheresAreClosedQuadsAndCheckerboardsOpen) {
    // The box's faces have vertices of their own (split normals): matched by position.
    EXPECT_TRUE(allClosed(makeBox(Vec3(1, 2, 3), 0)));
    EXPECT_TRUE(allClosed(tessellateSphere(Vec3(0.0f), 1.0f, 24, 0)));
    EXPECT_TRUE(allOpen(makeQuad(Vec2(1, 1), 0)));
    EXPECT_TRUE(allOpen(makeCheckerboard(Vec2(2, 2), glm::ivec2(4, 3), 0, 1)));
}

TEST(ClosedSurfaces, AFlippedFaceOrAMissingFaceOpensTheBox) {
    TriangleMesh flipped = makeBox(Vec3(1.0f), 0);
    std::swap(flipped.triangles[0].y, flipped.triangles[0].z);  // inconsistent winding
    EXPECT_TRUE(allOpen(flipped));
    TriangleMesh holed = makeBox(Vec3(1.0f), 0);
    holed.triangles.pop_back();
    holed.materialIds.pop_back();
    EXPECT_TRUE(allOpen(holed));
}

TEST(ClosedSurfaces, DecidesPerConnectedSurface) {
    TriangleMesh box = makeBox(Vec3(1.0f), 0), quad = makeQuad(Vec2(4, 4), 1);
    for (Vec3& p : quad.positions) p.y -= 2.0f;  // apart from the box
    TriangleMesh both = merged(box, quad);
    std::vector<uint8_t> closed = closedSurfaces(both);
    for (size_t t = 0; t < both.triangles.size(); ++t) {
        EXPECT_EQ(closed[t], t < box.triangles.size() ? 1 : 0) << "triangle " << t;
    }
}

TEST(ClosedSurfaces, ADoubleSidedSheetOrAFinIsNotClosed) {
    // A quad and its reverse use each edge once each way, but enclose nothing: a sheet
    // modelled with two sides, which must not become a medium of no thickness.
    TriangleMesh sheet = makeQuad(Vec2(1, 1), 0);
    TriangleMesh back = sheet;
    for (glm::uvec3& t : back.triangles) std::swap(t.y, t.z);
    EXPECT_TRUE(allOpen(merged(sheet, back)));
    // Three faces on one edge.
    EXPECT_TRUE(allOpen(merged(merged(sheet, back), sheet)));
    // A box squashed to a tenth of a millimetre per metre still has an inside.
    EXPECT_TRUE(allClosed(makeBox(Vec3(1.0f, 1e-4f, 1.0f), 0)));
}

}  // namespace
}  // namespace illum
