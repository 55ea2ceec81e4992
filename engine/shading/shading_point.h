#pragma once
// What the shading core needs to know about a surface point, from either rendering path.
// No Embree or rasterizer types: both paths fill this and call the same shade().

#include "engine/math/types.h"
#include "engine/scene/material.h"

namespace illum {

struct ShadingPoint {
    Vec3 position{0.0f};              // world space
    Vec3 normal{0.0f, 0.0f, 1.0f};    // N: unit shading normal, on the viewer's side
    Vec3 toViewer{0.0f, 0.0f, 1.0f};  // V: unit, from the point towards the eye
    const Material* material = nullptr;
};

}  // namespace illum
