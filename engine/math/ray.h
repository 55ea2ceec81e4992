#pragma once
// A ray origin + t * direction for t in [tMin, tMax]; direction need not be unit length.

#include <limits>

#include "engine/math/types.h"

namespace illum {

struct Ray {
    Vec3 origin{0.0f};
    Vec3 direction{0.0f, 0.0f, -1.0f};
    float tMin = 0.0f;
    float tMax = std::numeric_limits<float>::infinity();

    Vec3 at(float t) const { return origin + t * direction; }
};

}  // namespace illum
