#pragma once
// Affine transforms for placing objects: worldFromObject = T * Rz * Ry * Rx * S.

#include "engine/math/types.h"

namespace illum {

struct Transform {
    Vec3 translate{0.0f};
    Vec3 rotateDegrees{0.0f};  // about x, then y, then z, in degrees
    Vec3 scale{1.0f};
};

Mat4 worldFromObject(const Transform& transform);

inline Vec3 transformPoint(const Mat4& m, const Vec3& p) {
    return Vec3(m * Vec4(p, 1.0f));
}
inline Vec3 transformVector(const Mat4& m, const Vec3& v) {
    return Vec3(m * Vec4(v, 0.0f));
}
// Normals transform by the inverse transpose; pass normalFromObject = inverse transpose.
inline Vec3 transformNormal(const Mat3& normalFromObject, const Vec3& n) {
    return normalFromObject * n;
}

}  // namespace illum
