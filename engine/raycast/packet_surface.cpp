#include "engine/raycast/detail/packet_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/vectorize.h"
#include "engine/render/sampling.h"

namespace illum {

ILLUM_VECTOR_CLONES void setPrimaryRays(const Camera& camera, int x0, int y0, int x1,
                                        int y1, int sample, int samplesPerAxis,
                                        RTCRayHit16& __restrict packet,
                                        int* __restrict valid) {
    const Vec3 origin = camera.filmOrigin(), right = camera.filmRight(),
               down = camera.filmDown();
    const Vec3 eye = camera.eye();
    const Stratum stratum(sample, samplesPerAxis);
    for (int i = 0; i < kShadingLanes; ++i) {
        int x = x0 + (i & 3), y = y0 + (i >> 2);
        valid[i] = x < x1 && y < y1 ? -1 : 0;
        Vec2 offset = stratifiedOffset(x, y, sample, stratum);
        float filmX = float(x) + offset.x, filmY = float(y) + offset.y;
        float dx = origin.x + filmX * right.x + filmY * down.x;
        float dy = origin.y + filmX * right.y + filmY * down.y;
        float dz = origin.z + filmX * right.z + filmY * down.z;
        float inverseLength = 1.0f / std::sqrt(dx * dx + dy * dy + dz * dz);
        packet.ray.org_x[i] = eye.x;
        packet.ray.org_y[i] = eye.y;
        packet.ray.org_z[i] = eye.z;
        packet.ray.dir_x[i] = dx * inverseLength;
        packet.ray.dir_y[i] = dy * inverseLength;
        packet.ray.dir_z[i] = dz * inverseLength;
        packet.ray.tnear[i] = 0.0f;
        packet.ray.tfar[i] = std::numeric_limits<float>::infinity();
        packet.ray.time[i] = 0.0f;
        packet.ray.mask[i] = ~0u;
        packet.ray.id[i] = unsigned(i);
        packet.ray.flags[i] = 0;
        packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    }
}

ILLUM_VECTOR_CLONES void setShadingPoints(const RTCRayHit16& __restrict packet,
                                          const PacketCorners& __restrict corners,
                                          ShadingLanes& __restrict lanes) {
    constexpr float kTiny = 1e-30f;
    for (int i = 0; i < kShadingLanes; ++i) {
        bool active = corners.active[i] != 0;
        float dx = packet.ray.dir_x[i], dy = packet.ray.dir_y[i],
              dz = packet.ray.dir_z[i];
        float t = active ? packet.ray.tfar[i] : 0.0f;
        lanes.positionX[i] = packet.ray.org_x[i] + t * dx;
        lanes.positionY[i] = packet.ray.org_y[i] + t * dy;
        lanes.positionZ[i] = packet.ray.org_z[i] + t * dz;
        lanes.toViewerX[i] = -dx;
        lanes.toViewerY[i] = -dy;
        lanes.toViewerZ[i] = -dz;

        // The face normal, towards the ray's origin.
        float gx = active ? packet.hit.Ng_x[i] : 0.0f;
        float gy = active ? packet.hit.Ng_y[i] : 0.0f;
        float gz = active ? packet.hit.Ng_z[i] : 0.0f;
        float faceLength = std::sqrt(gx * gx + gy * gy + gz * gz);
        float faceScale = (gx * dx + gy * dy + gz * dz > 0.0f ? -1.0f : 1.0f) /
                          std::max(faceLength, kTiny);
        gx *= faceScale;
        gy *= faceScale;
        gz *= faceScale;

        // Lecture 07 §IX.C: the normal interpolated across the triangle.
        float u = corners.u[i], v = corners.v[i], w = 1.0f - u - v;
        const auto& n = corners.normal;
        float nx = w * n[0][i] + u * n[3][i] + v * n[6][i];
        float ny = w * n[1][i] + u * n[4][i] + v * n[7][i];
        float nz = w * n[2][i] + u * n[5][i] + v * n[8][i];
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
}

}  // namespace illum
