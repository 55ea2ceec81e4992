#include "engine/raycast/detail/packet_surface.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "engine/core/vectorize.h"
#include "engine/raycast/detail/trace.h"
#include "engine/render/sampling.h"
#include "engine/shading/surface_methods.h"

namespace illum {

namespace {

ILLUM_VECTOR_BODY void primaryRays(const Camera& camera, int x0, int y0, int x1, int y1,
                                   int sample, SampleGrid grid,
                                   PrimaryPacket& __restrict packet,
                                   int* __restrict valid) {
    RayLanes& rays = packet.rays;
    const Vec3 origin = camera.filmOrigin(), right = camera.filmRight(),
               down = camera.filmDown();
    const Vec3 eye = camera.eye();
    const Stratum stratum(sample, grid);
    for (int i = 0; i < kShadingLanes; ++i) {
        int x = x0 + (i & 3), y = y0 + (i >> 2);
        valid[i] = x < x1 && y < y1 ? -1 : 0;
        Vec2 offset = stratifiedOffset(x, y, sample, stratum);
        float filmX = float(x) + offset.x, filmY = float(y) + offset.y;
        float dx = origin.x + filmX * right.x + filmY * down.x;
        float dy = origin.y + filmX * right.y + filmY * down.y;
        float dz = origin.z + filmX * right.z + filmY * down.z;
        float inverseLength = 1.0f / std::sqrt(dx * dx + dy * dy + dz * dz);
        rays.originX[i] = eye.x;
        rays.originY[i] = eye.y;
        rays.originZ[i] = eye.z;
        rays.directionX[i] = dx * inverseLength;
        rays.directionY[i] = dy * inverseLength;
        rays.directionZ[i] = dz * inverseLength;
        rays.tMax[i] = std::numeric_limits<float>::infinity();
    }
}

// Lane i's position, N and V from the packet, its barycentrics and corner normals (c, a
// at n[3 c + a]); inactive lanes get harmless values. Inline, for the vectorized loops.
inline void setShadingPoint(const PrimaryPacket& packet, int i, bool active, float u,
                            float v, const float (&n)[9], ShadingLanes& lanes) {
    constexpr float kTiny = 1e-30f;
    const RayLanes& rays = packet.rays;
    const HitLanes& hits = packet.hits;
    float dx = rays.directionX[i], dy = rays.directionY[i], dz = rays.directionZ[i];
    float t = active ? hits.t[i] : 0.0f;
    lanes.positionX[i] = rays.originX[i] + t * dx;
    lanes.positionY[i] = rays.originY[i] + t * dy;
    lanes.positionZ[i] = rays.originZ[i] + t * dz;
    lanes.toViewerX[i] = -dx;
    lanes.toViewerY[i] = -dy;
    lanes.toViewerZ[i] = -dz;

    // The face normal, towards the ray's origin.
    float gx = active ? hits.geometricNormalX[i] : 0.0f;
    float gy = active ? hits.geometricNormalY[i] : 0.0f;
    float gz = active ? hits.geometricNormalZ[i] : 0.0f;
    float faceLength = std::sqrt(gx * gx + gy * gy + gz * gz);
    float faceScale =
        (gx * dx + gy * dy + gz * dz > 0.0f ? -1.0f : 1.0f) / std::max(faceLength, kTiny);
    gx *= faceScale;
    gy *= faceScale;
    gz *= faceScale;

    // Lecture 07 §IX.C: the normal interpolated across the triangle.
    float w = 1.0f - u - v;
    float nx = w * n[0] + u * n[3] + v * n[6];
    float ny = w * n[1] + u * n[4] + v * n[7];
    float nz = w * n[2] + u * n[5] + v * n[8];
    float length = std::sqrt(nx * nx + ny * ny + nz * nz);
    bool usable = length > kTiny;
    float scale = 1.0f / std::max(length, kTiny);
    nx = usable ? nx * scale : gx;
    ny = usable ? ny * scale : gy;
    nz = usable ? nz * scale : gz;
    float side = nx * gx + ny * gy + nz * gz < 0.0f ? -1.0f : 1.0f;
    lanes.normalX[i] = active ? side * nx : 0.0f;
    lanes.normalY[i] = active ? side * ny : 0.0f;
    lanes.normalZ[i] = active ? side * nz : 0.0f;
}

ILLUM_VECTOR_BODY void shadingPoints(const PrimaryPacket& __restrict packet,
                                     const PacketCorners& __restrict corners,
                                     ShadingLanes& __restrict lanes) {
    for (int i = 0; i < kShadingLanes; ++i) {
        const float n[9] = {
            corners.normal[0][i], corners.normal[1][i], corners.normal[2][i],
            corners.normal[3][i], corners.normal[4][i], corners.normal[5][i],
            corners.normal[6][i], corners.normal[7][i], corners.normal[8][i]};
        setShadingPoint(packet, i, corners.active[i] != 0, corners.u[i], corners.v[i], n,
                        lanes);
    }
}

ILLUM_VECTOR_BODY void meshShadingPoints(const PrimaryPacket& __restrict packet,
                                         const int* __restrict valid, uint32_t geometry,
                                         uint32_t standIn,
                                         const TriangleRecord* __restrict records,
                                         ShadingLanes& __restrict lanes,
                                         uint32_t* __restrict materialIds,
                                         int* __restrict active) {
    // Misses read the stand-in's record, in cache already and of a hit's material; apart
    // from the main loop, so that its record loads stay unmasked.
    alignas(64) uint32_t index[kShadingLanes];
    for (int i = 0; i < kShadingLanes; ++i) {
        active[i] =
            (valid[i] != 0) & (packet.hits.geometryId[i] == geometry);  // no branch
        index[i] = active[i] ? packet.hits.primitiveId[i] : standIn;
    }
    for (int i = 0; i < kShadingLanes; ++i) {
        bool hit = active[i] != 0;
        const TriangleRecord& record = records[index[i]];
        const float n[9] = {
            record.normals[0].x, record.normals[0].y, record.normals[0].z,
            record.normals[1].x, record.normals[1].y, record.normals[1].z,
            record.normals[2].x, record.normals[2].y, record.normals[2].z};
        setShadingPoint(packet, i, hit, hit ? packet.hits.u[i] : 0.0f,
                        hit ? packet.hits.v[i] : 0.0f, n, lanes);
        materialIds[i] = record.materialId;
    }
}

// Each lane's barycentric change per pixel (barycentricChange) for its primary ray's
// footprint on its triangle (surfaceUvAt's: the ray differential, at the hit's
// distance, in the plane of its face normal).
ILLUM_VECTOR_BODY void packetBarycentricChange(const PrimaryPacket& __restrict packet,
                                               const PacketUvCorners& __restrict corners,
                                               const Vec3& filmForward,
                                               const Vec3& filmRight,
                                               const Vec3& filmDown,
                                               float* __restrict change) {
    const RayLanes& rays = packet.rays;
    const HitLanes& hits = packet.hits;
    for (int i = 0; i < kShadingLanes; ++i) {
        Vec3 direction(rays.directionX[i], rays.directionY[i], rays.directionZ[i]);
        PixelSpread spread = primarySpread(direction, filmForward, filmRight, filmDown);
        Vec3 face(hits.geometricNormalX[i], hits.geometricNormalY[i],
                  hits.geometricNormalZ[i]);
        Vec3 normal = normalizeOr(face, -direction);
        float distance = 0.0f + hits.t[i];  // a primary ray has travelled nothing before
        Vec3 dPdx = footprintOffset(spread.x, direction, distance, normal);
        Vec3 dPdy = footprintOffset(spread.y, direction, distance, normal);
        Vec3 e1(corners.e1[0][i], corners.e1[1][i], corners.e1[2][i]);
        Vec3 e2(corners.e2[0][i], corners.e2[1][i], corners.e2[2][i]);
        Vec2 wx, wy;
        barycentricChange(e1, e2, dPdx, dPdy, wx, wy);
        change[0 * kShadingLanes + i] = wx.x;
        change[1 * kShadingLanes + i] = wx.y;
        change[2 * kShadingLanes + i] = wy.x;
        change[3 * kShadingLanes + i] = wy.y;
    }
}

// Each lane's UV set from its corners' UVs (uvSetAt), into `out`; lanes whose inSet is
// 0 read 0 (a SurfaceUv's sets past its mesh's). Without `Footprints` the barycentric
// change is 0 at every lane, `change` unread.
template <bool Footprints>
ILLUM_VECTOR_BODY void packetUvSet(const PrimaryPacket& __restrict packet,
                                   const PacketUvCorners& __restrict corners,
                                   const float* __restrict change,
                                   const int* __restrict inSet,
                                   UvSetLanes& __restrict out) {
    for (int i = 0; i < kShadingLanes; ++i) {
        Vec3 e1(corners.e1[0][i], corners.e1[1][i], corners.e1[2][i]);
        Vec3 e2(corners.e2[0][i], corners.e2[1][i], corners.e2[2][i]);
        Vec2 uv0(corners.uv[0][i], corners.uv[1][i]),
            uv1(corners.uv[2][i], corners.uv[3][i]),
            uv2(corners.uv[4][i], corners.uv[5][i]);
        Vec2 wx(0.0f), wy(0.0f);
        if constexpr (Footprints) {
            wx = Vec2(change[0 * kShadingLanes + i], change[1 * kShadingLanes + i]);
            wy = Vec2(change[2 * kShadingLanes + i], change[3 * kShadingLanes + i]);
        }
        Vec2 uv, perPixelX, perPixelY;
        Vec3 dPdu, dPdv;
        uvSetAt(uv0, uv1, uv2, packet.hits.u[i], packet.hits.v[i], e1, e2, wx, wy, uv,
                perPixelX, perPixelY, dPdu, dPdv);
        const bool in = inSet[i] != 0;
        auto kept = [in](float value) { return in ? value : 0.0f; };
        out.u[i] = kept(uv.x), out.v[i] = kept(uv.y);
        out.perPixelX[0][i] = kept(perPixelX.x), out.perPixelX[1][i] = kept(perPixelX.y);
        out.perPixelY[0][i] = kept(perPixelY.x), out.perPixelY[1][i] = kept(perPixelY.y);
        for (int a = 0; a < 3; ++a)
            out.dPdu[a][i] = kept(dPdu[a]), out.dPdv[a][i] = kept(dPdv[a]);
    }
}

// Set 0 of a packet whose lanes `lanes` all hit one mesh with ShadingMesh::uvs, in one
// pass: each lane's edges (from the records its hit was recomputed from) and UVs read
// by its primID (once for every lane when the lanes share a triangle, as most do;
// other lanes read the first lane's), with `Footprints` the barycentric change
// (packetBarycentricChange), then packetUvSet (0 outside `lanes`). `corners` and
// `change` are kept for the mesh's other sets.
template <bool Footprints>
ILLUM_VECTOR_BODY void soleMeshUvSet(
    const PrimaryPacket& __restrict packet, uint16_t lanes,
    const TriangleEdges* __restrict edges, const TriangleUvs* __restrict uvs,
    const Vec3& filmForward, const Vec3& filmRight, const Vec3& filmDown,
    PacketUvCorners& __restrict corners, float* __restrict change,
    UvSetLanes& __restrict out) {
    const uint32_t* primitive = packet.hits.primitiveId;
    const uint32_t first = primitive[std::countr_zero(lanes)];
    alignas(64) int active[kShadingLanes];
    int otherTriangles = 0;
    for (int i = 0; i < kShadingLanes; ++i) {
        active[i] = lanes >> i & 1;
        otherTriangles |= active[i] & int(primitive[i] != first);
    }
    auto setCorners = [&](int i, uint32_t p) {  // lane i from triangle p's records
        const TriangleEdges& e = edges[p];
        const TriangleUvs& t = uvs[p];
        for (int a = 0; a < 3; ++a)
            corners.e1[a][i] = e.e1[a], corners.e2[a][i] = e.e2[a];
        for (int c = 0; c < 3; ++c) {
            corners.uv[2 * c][i] = t.corners[c].x;
            corners.uv[2 * c + 1][i] = t.corners[c].y;
        }
    };
    if (!otherTriangles) {  // one triangle: a loop GCC turns into broadcasts
        for (int i = 0; i < kShadingLanes; ++i) setCorners(i, first);
    } else {
        for (int i = 0; i < kShadingLanes; ++i)
            setCorners(i, active[i] ? primitive[i] : first);
    }
    if constexpr (Footprints)
        packetBarycentricChange(packet, corners, filmForward, filmRight, filmDown,
                                change);
    packetUvSet<Footprints>(packet, corners, change, active, out);
}

// Set `out` from `corners`, with or without footprints (packetUvSet).
void uvSetLanes(const PrimaryPacket& packet, const PacketUvCorners& corners,
                const float* change, bool footprints, const int* inSet, UvSetLanes& out) {
    if (footprints)
        vectorized<&packetUvSet<true>>(packet, corners, change, inSet, out);
    else
        vectorized<&packetUvSet<false>>(packet, corners, change, inSet, out);
}

}  // namespace

void setPrimaryRays(const Camera& camera, int x0, int y0, int x1, int y1, int sample,
                    SampleGrid grid, PrimaryPacket& packet, int* valid) {
    vectorized<&primaryRays>(camera, x0, y0, x1, y1, sample, grid, packet, valid);
}

void setShadingPoints(const PrimaryPacket& packet, const PacketCorners& corners,
                      ShadingLanes& lanes) {
    vectorized<&shadingPoints>(packet, corners, lanes);
}

void setMeshShadingPoints(const PrimaryPacket& packet, const int* valid,
                          uint32_t geometry, uint32_t standIn,
                          const TriangleRecord* records, ShadingLanes& lanes,
                          uint32_t* materialIds, int* active) {
    vectorized<&meshShadingPoints>(packet, valid, geometry, standIn, records, lanes,
                                   materialIds, active);
}

void setPacketSurfaceUvs(const PrimaryPacket& packet, uint16_t lanes,
                         const ShadingMesh* meshes, const HitGeometry& geometry,
                         bool footprints, const Vec3& filmForward, const Vec3& filmRight,
                         const Vec3& filmDown, SurfaceUvLanes& uv) {
    PacketUvCorners corners;
    alignas(64) float change[4 * kShadingLanes];  // read only with footprints
    const ShadingMesh* shadingOf[kShadingLanes];
    const TriangleMesh* mesh[kShadingLanes];
    const glm::uvec3* vertices[kShadingLanes];
    int sets = 0, firstSet = 0;
    // The common packet: every lane on one textured mesh with its UV set 0 in records.
    const uint32_t first = packet.hits.geometryId[std::countr_zero(lanes)];
    bool sole = !meshes[first].uvs.empty();
    for (int lane = 0; lane < kShadingLanes; ++lane)  // without branches
        sole &= !(lanes >> lane & 1) | (packet.hits.geometryId[lane] == first);
    if (sole) {
        const ShadingMesh& shading = meshes[first];
        const TriangleEdges* edges = geometry.edges + geometry.firstEdges[first];
        if (footprints)
            vectorized<&soleMeshUvSet<true>>(packet, lanes, edges, shading.uvs.data(),
                                             filmForward, filmRight, filmDown, corners,
                                             change, uv.sets[0]);
        else
            vectorized<&soleMeshUvSet<false>>(packet, lanes, edges, shading.uvs.data(),
                                              filmForward, filmRight, filmDown, corners,
                                              change, uv.sets[0]);
        sets = std::min(int(shading.mesh->uvSets.size()), kMaxUvSets);
        firstSet = 1;
        if (sets > 1) {  // the other sets are read through the lanes' vertices
            const uint32_t stand = packet.hits.primitiveId[std::countr_zero(lanes)];
            for (int lane = 0; lane < kShadingLanes; ++lane) {
                shadingOf[lane] = &shading;
                mesh[lane] = shading.mesh;
                vertices[lane] =
                    &shading
                         .records[lanes >> lane & 1 ? packet.hits.primitiveId[lane]
                                                    : stand]
                         .vertices;
            }
        }
    } else {
        for (int lane = 0; lane < kShadingLanes; ++lane) {
            if (!(lanes >> lane & 1)) {  // zero edges and UVs
                for (int a = 0; a < 3; ++a)
                    corners.e1[a][lane] = corners.e2[a][lane] = 0.0f;
                for (float(&row)[kShadingLanes] : corners.uv) row[lane] = 0.0f;
                continue;
            }
            const uint32_t id = packet.hits.geometryId[lane];
            const uint32_t primitive = packet.hits.primitiveId[lane];
            const ShadingMesh& shading = meshes[id];
            shadingOf[lane] = &shading;
            mesh[lane] = shading.mesh;
            vertices[lane] = &shading.records[primitive].vertices;
            // The edges the hit was recomputed from: p1 - p0 and p2 - p0, one record.
            const TriangleEdges& edges =
                geometry.edges[geometry.firstEdges[id] + primitive];
            for (int a = 0; a < 3; ++a)
                corners.e1[a][lane] = edges.e1[a], corners.e2[a][lane] = edges.e2[a];
            sets = std::max(sets, std::min(int(mesh[lane]->uvSets.size()), kMaxUvSets));
        }
        if (footprints)
            vectorized<&packetBarycentricChange>(packet, corners, filmForward, filmRight,
                                                 filmDown, change);
    }
    uv.count = sets;
    for (int k = firstSet; k < sets; ++k) {
        alignas(64) int inSet[kShadingLanes];  // the lanes whose mesh has set k
        for (int lane = 0; lane < kShadingLanes; ++lane) {
            inSet[lane] = 0;
            if (!(lanes >> lane & 1)) continue;
            const auto& laneSets = mesh[lane]->uvSets;
            if (size_t(k) >= laneSets.size() || laneSets[size_t(k)].empty()) {
                for (float(&row)[kShadingLanes] : corners.uv) row[lane] = 0.0f;
                continue;
            }
            const std::vector<TriangleUvs>& uvs = shadingOf[lane]->uvs;
            if (k == 0 && !uvs.empty()) {  // set 0 in one record
                const TriangleUvs& triangle = uvs[packet.hits.primitiveId[lane]];
                for (int c = 0; c < 3; ++c) {
                    corners.uv[2 * c][lane] = triangle.corners[c].x;
                    corners.uv[2 * c + 1][lane] = triangle.corners[c].y;
                }
            } else {
                const std::vector<Vec2>& set = laneSets[size_t(k)];
                for (int c = 0; c < 3; ++c) {
                    const Vec2& corner = set[(*vertices[lane])[c]];
                    corners.uv[2 * c][lane] = corner.x;
                    corners.uv[2 * c + 1][lane] = corner.y;
                }
            }
            inSet[lane] = 1;
        }
        uvSetLanes(packet, corners, change, footprints, inSet, uv.sets[k]);
    }
}

}  // namespace illum
