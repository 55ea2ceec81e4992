#pragma once
// Per-triangle shading data laid out for the ray-cast path: one 64-byte record per
// triangle (its vertex indices, material, vertex normals, id and whether it is a thin
// sheet), in the order Embree sees
// the triangles. That order sorts the triangles along a Morton curve of their centroids,
// so that neighbouring rays read neighbouring records: a hit costs one cache line instead
// of five scattered loads.

#include <cstdint>
#include <vector>

#include "engine/core/huge_pages.h"
#include "engine/math/types.h"
#include "engine/scene/mesh.h"

namespace illum {

struct alignas(64) TriangleRecord {
    glm::uvec3 vertices;  // into the mesh's positions and normals
    uint32_t materialId;
    Vec3 normals[3];      // unit vertex normals, copied from the mesh
    uint32_t triangleId;  // RenderResult::primitiveIds numbering: first id + mesh index
    uint32_t thinSheet;   // 1: a transparent thin sheet (mesh.h's thinSheetTriangles)
};
static_assert(sizeof(TriangleRecord) == 64, "one cache line per triangle");

// A triangle's corners' coordinates in its mesh's first UV set: what a textured hit's
// (u, v) is interpolated from, read in one place instead of three scattered vertices.
struct TriangleUvs {
    Vec2 corners[3];
};

struct ShadingMesh {
    const TriangleMesh* mesh = nullptr;
    // Indexed by Embree's primID; 22 MB for the conference room, hence huge pages.
    std::vector<TriangleRecord, HugePageAllocator<TriangleRecord>> records;
    // The same order's UV set 0 (setTriangleUvs): 24 bytes per triangle, only for a
    // mesh with a textured material; else empty.
    std::vector<TriangleUvs> uvs;
};

// `shading`'s uvs from its mesh's UV set 0 (none if the mesh has none).
void setTriangleUvs(ShadingMesh& shading);

// A triangle's corner p0 and edges p1 - p0, p2 - p0: what its hits are recomputed from
// (raycast/detail/trace.h's recomputeHit), read in one place instead of three scattered
// vertices. 36 bytes per triangle, 12 MB for the conference room.
struct TriangleEdges {
    Vec3 p0, e1, e2;
};
static_assert(sizeof(TriangleEdges) == 9 * sizeof(float));
using EdgeArray = std::vector<TriangleEdges, HugePageAllocator<TriangleEdges>>;

// Appends `shading`'s triangles' edges to `edges`, in the order of its records.
void appendTriangleEdges(const ShadingMesh& shading, EdgeArray& edges);

// The mesh's triangle indices sorted by the Morton code of their centroids.
std::vector<uint32_t> mortonOrder(const TriangleMesh& mesh);

// Records in `order`; triangle i of the mesh gets id firstTriangleId + i, and is a thin
// sheet where thinSheets[i] is 1 (empty: none is).
ShadingMesh makeShadingMesh(const TriangleMesh& mesh, const std::vector<uint32_t>& order,
                            uint32_t firstTriangleId = 0,
                            const std::vector<uint8_t>& thinSheets = {});

}  // namespace illum
