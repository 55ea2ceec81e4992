#pragma once
// Morton codes: points ordered along a Z-order curve, so that points near in the order
// are near in space. The BVH's triangle records (raycast/triangle_records.cpp) and a
// mesh light's triangles (scene/mesh_lights.cpp, whose lattice samples then stay
// stratified in space) are sorted by them.

#include <cstdint>

#include "engine/math/types.h"

namespace illum {

// Spreads the low 10 bits of v so that two zero bits separate each.
inline uint32_t spreadBits(uint32_t v) {
    v &= 0x3ff;
    v = (v | (v << 16)) & 0x030000ff;
    v = (v | (v << 8)) & 0x0300f00f;
    v = (v | (v << 4)) & 0x030c30c3;
    v = (v | (v << 2)) & 0x09249249;
    return v;
}

// The 30-bit Morton code of `p` in the box from `lower` of `extent` (each component
// > 0): 10 bits per axis, x's the lowest; points outside are clamped to the box.
inline uint32_t mortonCode(const Vec3& p, const Vec3& lower, const Vec3& extent) {
    Vec3 cell = glm::clamp((p - lower) / extent, 0.0f, 1.0f) * 1023.0f;
    return spreadBits(uint32_t(cell.x)) | spreadBits(uint32_t(cell.y)) << 1 |
           spreadBits(uint32_t(cell.z)) << 2;
}

}  // namespace illum
