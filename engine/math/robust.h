#pragma once
// The one place secondary-ray origins move: off the surface, to the side the new ray
// leaves towards, by an epsilon proportional to the hit's coordinates (their float
// rounding error grows with them), so that a scene scaled or moved renders the same.
// Positions are camera-relative (Scene::worldOrigin), which keeps them small.

#include <algorithm>
#include <cmath>

#include "engine/math/types.h"

namespace illum {

// About 64 float ulps of the largest coordinate: above the error of an Embree hit point
// (a few ulps of the ray origin and of t * direction), well below any feature size.
inline constexpr float kRelativeOffset = 1.0f / 131072.0f;  // 2^-17

inline float rayEpsilon(const Vec3& point, const Vec3& rayOrigin) {
    float magnitude = std::max({std::abs(point.x), std::abs(point.y), std::abs(point.z),
                                std::abs(rayOrigin.x), std::abs(rayOrigin.y),
                                std::abs(rayOrigin.z)});
    return kRelativeOffset * std::max(magnitude, 1e-30f);
}

// `point` moved along the unit geometric normal to the side of `direction`, by
// rayEpsilon; the new ray then starts at t = 0.
inline Vec3 offsetRayOrigin(const Vec3& point, const Vec3& geometricNormal,
                            const Vec3& direction, float epsilon) {
    float side = glm::dot(geometricNormal, direction) >= 0.0f ? 1.0f : -1.0f;
    return point + (side * epsilon) * geometricNormal;
}

}  // namespace illum
