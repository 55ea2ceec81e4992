#include "engine/scene/mesh.h"

#include <algorithm>
#include <cmath>

namespace illum {
namespace {

// Triangles (a, b, c) are wound counter-clockwise seen from outside:
// cross(b - a, c - a) points along the outward normal.
void addTriangle(TriangleMesh& mesh, uint32_t a, uint32_t b, uint32_t c,
                 uint32_t materialId) {
    mesh.triangles.emplace_back(a, b, c);
    mesh.materialIds.push_back(materialId);
}

uint32_t addVertex(TriangleMesh& mesh, Vec3 position, Vec3 normal) {
    mesh.positions.push_back(position);
    mesh.normals.push_back(normal);
    return uint32_t(mesh.positions.size() - 1);
}

// Unit direction at polar angle theta from +y and azimuth phi; d/dphi x d/dtheta is
// outward, so "east" then "south" is counter-clockwise seen from outside.
Vec3 sphereDirection(float theta, float phi) {
    return {std::sin(theta) * std::cos(phi), std::cos(theta),
            std::sin(theta) * std::sin(phi)};
}

// One face of a box: corners center +- u +- v with u x v along the outward normal.
void addBoxFace(TriangleMesh& mesh, Vec3 center, Vec3 u, Vec3 v, uint32_t materialId) {
    Vec3 normal = glm::normalize(glm::cross(u, v));
    uint32_t first = addVertex(mesh, center - u - v, normal);
    addVertex(mesh, center + u - v, normal);
    addVertex(mesh, center + u + v, normal);
    addVertex(mesh, center - u + v, normal);
    addTriangle(mesh, first, first + 1, first + 2, materialId);
    addTriangle(mesh, first, first + 2, first + 3, materialId);
}

}  // namespace

// A UV sphere with one vertex at each pole (no degenerate triangles, no NaN normals) and
// `rings - 1` rings of `segments` vertices between them.
TriangleMesh tessellateSphere(Vec3 center, float radius, int segments,
                              uint32_t materialId) {
    segments = std::max(segments, 3);
    const int rings = std::max(segments / 2, 2);
    const uint32_t around = uint32_t(segments);
    TriangleMesh mesh;
    mesh.name = "sphere";
    addVertex(mesh, center + Vec3(0, radius, 0), Vec3(0, 1, 0));  // north pole, index 0
    for (int ring = 1; ring < rings; ++ring) {
        float theta = kPi * float(ring) / float(rings);
        for (int s = 0; s < segments; ++s) {
            Vec3 direction =
                sphereDirection(theta, 2.0f * kPi * float(s) / float(segments));
            addVertex(mesh, center + radius * direction, direction);
        }
    }
    const uint32_t south = addVertex(mesh, center - Vec3(0, radius, 0), Vec3(0, -1, 0));
    auto ringVertex = [around](int ring, uint32_t s) {
        return 1 + uint32_t(ring - 1) * around + s % around;
    };
    for (uint32_t s = 0; s < around; ++s) {
        addTriangle(mesh, 0, ringVertex(1, s + 1), ringVertex(1, s), materialId);
        for (int ring = 1; ring + 1 < rings; ++ring) {
            uint32_t upper = ringVertex(ring, s), upperEast = ringVertex(ring, s + 1);
            uint32_t lower = ringVertex(ring + 1, s),
                     lowerEast = ringVertex(ring + 1, s + 1);
            addTriangle(mesh, upper, upperEast, lower, materialId);
            addTriangle(mesh, upperEast, lowerEast, lower, materialId);
        }
        addTriangle(mesh, south, ringVertex(rings - 1, s), ringVertex(rings - 1, s + 1),
                    materialId);
    }
    return mesh;
}

TriangleMesh makeQuad(Vec2 size, uint32_t materialId) {
    TriangleMesh mesh;
    mesh.name = "quad";
    // u = +z, v = +x: u x v = +y.
    addBoxFace(mesh, Vec3(0.0f), Vec3(0, 0, 0.5f * size.y), Vec3(0.5f * size.x, 0, 0),
               materialId);
    return mesh;
}

TriangleMesh makeBox(Vec3 size, uint32_t materialId) {
    TriangleMesh mesh;
    mesh.name = "box";
    const Vec3 half = 0.5f * size;
    const Vec3 x(half.x, 0, 0), y(0, half.y, 0), z(0, 0, half.z);
    addBoxFace(mesh, x, y, z, materialId);   // +x: y x z = +x
    addBoxFace(mesh, -x, z, y, materialId);  // -x: z x y = -x
    addBoxFace(mesh, y, z, x, materialId);   // +y: z x x = +y
    addBoxFace(mesh, -y, x, z, materialId);  // -y: x x z = -y
    addBoxFace(mesh, z, x, y, materialId);   // +z: x x y = +z
    addBoxFace(mesh, -z, y, x, materialId);  // -z: y x x = -z
    return mesh;
}

TriangleMesh makeCheckerboard(Vec2 size, glm::ivec2 divisions, uint32_t materialA,
                              uint32_t materialB) {
    TriangleMesh mesh;
    mesh.name = "checkerboard";
    const int nx = std::max(divisions.x, 1), nz = std::max(divisions.y, 1);
    // Cell edge j of n; neighbours compute their shared edge identically, so no cracks.
    auto edge = [](float side, int j, int n) {
        return float(double(side) * (double(j) / double(n) - 0.5));
    };
    const Vec3 up(0, 1, 0);
    const size_t cells = size_t(nx) * size_t(nz);
    mesh.positions.reserve(4 * cells);
    mesh.normals.reserve(4 * cells);
    mesh.triangles.reserve(2 * cells);
    mesh.materialIds.reserve(2 * cells);
    for (int k = 0; k < nz; ++k) {
        const float z0 = edge(size.y, k, nz), z1 = edge(size.y, k + 1, nz);
        for (int i = 0; i < nx; ++i) {
            const float x0 = edge(size.x, i, nx), x1 = edge(size.x, i + 1, nx);
            const uint32_t material = (i + k) % 2 == 0 ? materialA : materialB;
            // (x0, z0) -> (x0, z1) -> (x1, z1): counter-clockwise seen from +y.
            uint32_t first = addVertex(mesh, Vec3(x0, 0, z0), up);
            addVertex(mesh, Vec3(x0, 0, z1), up);
            addVertex(mesh, Vec3(x1, 0, z1), up);
            addVertex(mesh, Vec3(x1, 0, z0), up);
            addTriangle(mesh, first, first + 1, first + 2, material);
            addTriangle(mesh, first, first + 2, first + 3, material);
        }
    }
    return mesh;
}

void computeVertexNormals(TriangleMesh& mesh) {
    std::vector<glm::dvec3> sums(mesh.positions.size(), glm::dvec3(0.0));
    for (const glm::uvec3& triangle : mesh.triangles) {
        glm::dvec3 a(mesh.positions[triangle.x]);
        glm::dvec3 b(mesh.positions[triangle.y]);
        glm::dvec3 c(mesh.positions[triangle.z]);
        glm::dvec3 areaWeighted = glm::cross(b - a, c - a);  // length = 2 * area
        for (int corner = 0; corner < 3; ++corner) sums[triangle[corner]] += areaWeighted;
    }
    mesh.normals.resize(mesh.positions.size());
    for (size_t i = 0; i < sums.size(); ++i) {
        double length = glm::length(sums[i]);
        bool usable = std::isfinite(length) && length > 0.0;
        mesh.normals[i] = usable ? Vec3(sums[i] / length) : Vec3(0, 0, 1);
    }
}

}  // namespace illum
