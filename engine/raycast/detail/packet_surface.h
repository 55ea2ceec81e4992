#pragma once
// Private to raycast/*.cpp: filling 16-ray packets, and turning their per-point hits
// into ShadingLanes, each with one vectorized pass over the packet's own arrays.

#include <cstdint>

#include "engine/raycast/detail/packets.h"
#include "engine/raycast/triangle_records.h"
#include "engine/render/sampling.h"
#include "engine/scene/camera.h"
#include "engine/scene/mesh.h"
#include "engine/shading/phong_lanes.h"
#include "engine/texture/surface_terms.h"

namespace illum {

struct HitGeometry;  // detail/trace.h

// What each lane's hit contributes besides the packet: its three corner normals (the
// same normal thrice for a sphere), barycentrics and material.
struct alignas(64) PacketCorners {
    float normal[9][kShadingLanes];  // corner c, axis a at [3 c + a]
    float u[kShadingLanes], v[kShadingLanes];
    uint32_t materialId[kShadingLanes];
    int active[kShadingLanes];

    void setTriangle(int lane, const PrimaryPacket& packet,
                     const TriangleRecord& record) {
        for (int corner = 0; corner < 3; ++corner) {
            for (int axis = 0; axis < 3; ++axis) {
                normal[3 * corner + axis][lane] = record.normals[corner][axis];
            }
        }
        u[lane] = packet.hits.u[lane];
        v[lane] = packet.hits.v[lane];
        materialId[lane] = record.materialId;
        active[lane] = 1;
    }

    // A sphere's face normal is the outward radius (trace.h): the exact normal,
    // unnormalized.
    void setSphere(int lane, const PrimaryPacket& packet, const AnalyticSphere& sphere) {
        const HitLanes& hits = packet.hits;
        for (int corner = 0; corner < 3; ++corner) {
            normal[3 * corner + 0][lane] = hits.geometricNormalX[lane];
            normal[3 * corner + 1][lane] = hits.geometricNormalY[lane];
            normal[3 * corner + 2][lane] = hits.geometricNormalZ[lane];
        }
        u[lane] = v[lane] = 0.0f;
        materialId[lane] = sphere.materialId;
        active[lane] = 1;
    }
};

// Primary rays for the 4x4 pixel block at (x0, y0), sample `sample` of `grid` (as
// stratifiedOffset), one vectorized pass; valid[lane] is -1 for pixels inside
// [x0, x1) x [y0, y1), else 0.
void setPrimaryRays(const Camera& camera, int x0, int y0, int x1, int y1, int sample,
                    SampleGrid grid, PrimaryPacket& packet, int* valid);

// Position, N and V of every active lane: N interpolated from the corners and
// normalized, turned to the side of the face the ray comes from (the face normal where
// the interpolated one vanishes); V = -direction. Inactive lanes get harmless values.
void setShadingPoints(const PrimaryPacket& packet, const PacketCorners& corners,
                      ShadingLanes& lanes);

// For a packet whose valid lanes all miss or hit the one triangle mesh `geometry`: each
// hit's record read straight from `records` by its primID and its point set as
// setShadingPoints sets it, in one vectorized pass without PacketCorners.
// materialIds[lane] gets the hit's material (the misses that of `standIn`, a primID hit
// in the packet), active[lane] 1 for the hits, else 0.
void setMeshShadingPoints(const PrimaryPacket& packet, const int* valid,
                          uint32_t geometry, uint32_t standIn,
                          const TriangleRecord* records, ShadingLanes& lanes,
                          uint32_t* materialIds, int* active);

// A packet's triangle corners for its lanes' UVs: edges e1, e2 (axis a at [a]) and one
// set's corner UVs (corner c's u, v at [2 c], [2 c + 1]).
struct alignas(64) PacketUvCorners {
    float e1[3][kShadingLanes], e2[3][kShadingLanes];
    float uv[6][kShadingLanes];
};

// The UV sets of each lane of `lanes` (bit l: lane l), each a primary ray's hit on a
// triangle mesh (`meshes` by geometry id), as surfaceUvAt gives them, the same values:
// the footprints and each UV set's Jacobian in vectorized passes over the packet, the
// triangles' edges read from `geometry` (as their hits were recomputed).
// uv.count becomes the most sets a lane's mesh has; other lanes read 0. Without
// `footprints` (no lookup of the lanes filters over one) the change per pixel is 0.
void setPacketSurfaceUvs(const PrimaryPacket& packet, uint16_t lanes,
                         const ShadingMesh* meshes, const HitGeometry& geometry,
                         bool footprints, const Vec3& filmForward, const Vec3& filmRight,
                         const Vec3& filmDown, SurfaceUvLanes& uv);

}  // namespace illum
