#pragma once
// The one place secondary-ray origins move: off the surface, to the side the new ray
// leaves towards, by an epsilon proportional to the hit's coordinates (their float
// rounding error grows with them), so that a scene scaled or moved renders the same.
// Positions are camera-relative (Scene::worldOrigin), which keeps them small.

#include <algorithm>
#include <cmath>

#include "engine/math/ray.h"
#include "engine/math/types.h"

namespace illum {

// About 64 float ulps of the largest coordinate: above the error of an Embree hit point
// (a few ulps of the ray origin and of t * direction), well below any feature size.
inline constexpr float kRelativeOffset = 1.0f / 131072.0f;  // 2^-17

// A left fold of std::max, as std::max({...}) takes it, written out so that a loop of
// spawnRay() calls vectorizes (setShadowRays()).
inline float rayEpsilon(const Vec3& point, const Vec3& rayOrigin) {
    using std::abs, std::max;
    float magnitude =
        max(max(max(max(max(abs(point.x), abs(point.y)), abs(point.z)), abs(rayOrigin.x)),
                abs(rayOrigin.y)),
            abs(rayOrigin.z));
    return kRelativeOffset * max(magnitude, 1e-30f);
}

// Below this |cos| between the new direction and the normal, a ray grazes the surface:
// offsetRayOrigin then stops moving along the ray (it would move far) and tops the
// clearance up along the normal.
inline constexpr float kGrazingCosine = 0.25f;

// `point` moved off the surface to the side of `direction` until it clears the surface
// by `epsilon` along the unit geometric normal; the new ray then starts at t = 0. The
// move is along `direction` itself, so the new ray lies on the line through the hit
// point: a mirror or refracted ray keeps the exact geometry of its bounce (a moved
// origin along the normal would shrink sin(theta) inside a sphere by epsilon / radius at
// every bounce, and let rays just past the critical angle escape). Only for directions
// within acos(kGrazingCosine) of the tangent plane does part of the move go along the
// normal.
inline Vec3 offsetRayOrigin(const Vec3& point, const Vec3& geometricNormal,
                            const Vec3& direction, float epsilon) {
    float cosine = glm::dot(geometricNormal, direction);
    float along = std::abs(cosine);
    Vec3 alongRay = point + (epsilon / along) * direction;
    float side = cosine >= 0.0f ? 1.0f : -1.0f;
    float normalPart = epsilon * (1.0f - along / kGrazingCosine);
    Vec3 grazing = point + (epsilon / kGrazingCosine) * direction +
                   (side * normalPart) * geometricNormal;
    // Both made, and chosen per component: it vectorizes.
    bool steep = along >= kGrazingCosine;
    return Vec3(steep ? alongRay.x : grazing.x, steep ? alongRay.y : grazing.y,
                steep ? alongRay.z : grazing.z);
}

// The one place a secondary ray is made: from a hit `point` on a surface with unit
// geometric normal `geometricNormal`, reached by a ray from `previousOrigin`, a ray along
// unit `direction` that starts off the surface (offsetRayOrigin, by rayEpsilon).
inline Ray spawnRay(const Vec3& point, const Vec3& geometricNormal, const Vec3& direction,
                    const Vec3& previousOrigin) {
    float epsilon = rayEpsilon(point, previousOrigin);
    return Ray{offsetRayOrigin(point, geometricNormal, direction, epsilon), direction};
}

}  // namespace illum
